#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/invariants.h"
#include "stitch/projection.h"
#include "remesh/remesh.h"
#include "stitch/stitch.h"
#include "stitch/normal_fit.h"
#include "stitch/unfold.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace srmesh;

namespace
{
// Every directed edge of the strip; each side edge must appear exactly once, reversed for a.
void check_strip(const std::vector<int>& a, const std::vector<int>& b)
{
  const std::vector<Face> faces = qr_strip(a, b);
  ASSERT_EQ(faces.size(), a.size() - 1 + b.size() - 1);
  std::map<std::pair<int, int>, int> directed;
  for (const Face& f : faces)
  {
    EXPECT_TRUE(f[0] != f[1] && f[1] != f[2] && f[0] != f[2]);
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ f[k], f[(k + 1) % 3] }];
    }
  }
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
  {
    EXPECT_EQ(directed[std::make_pair(a[i + 1], a[i])], 1) << "a edge " << i << " used backwards once";
    EXPECT_EQ(directed[std::make_pair(a[i], a[i + 1])], 0);
  }
  for (std::size_t j = 0; j + 1 < b.size(); ++j)
  {
    EXPECT_EQ(directed[std::make_pair(b[j], b[j + 1])], 1) << "b edge " << j << " used forwards once";
  }
  // Interior edges are used once in each direction (a consistently oriented disk).
  for (const auto& kv : directed)
  {
    EXPECT_LE(kv.second, 1);
  }
}

std::vector<int> range(int begin, int n)
{
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i)
  {
    v[i] = begin + i;
  }
  return v;
}

double mean_quality(const TriMesh& m)
{
  double sum = 0;
  for (const Face& f : m.faces)
  {
    const Vec3 &a = m.points[f[0]], &b = m.points[f[1]], &c = m.points[f[2]];
    const double la = (b - c).norm(), lb = (a - c).norm(), lc = (a - b).norm();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double inradius = 2 * area / (la + lb + lc);
    sum += 6.0 / std::sqrt(3.0) * inradius / std::max({ la, lb, lc });
  }
  return sum / m.faces.size();
}
} // namespace

TEST(QRStrip, PaperExampleSixAndFive)
{
  // Figure 8-c: L1 = 6 vertices, L2 = 5 vertices -> Q = 1, R = 1.
  check_strip(range(0, 6), range(10, 5));
}

TEST(QRStrip, EqualLengthsMakeALadder)
{
  const std::vector<Face> faces = qr_strip(range(0, 4), range(10, 4));
  EXPECT_EQ(faces.size(), 6u);
  check_strip(range(0, 4), range(10, 4));
}

TEST(QRStrip, AllLengthCombinations)
{
  for (int l1 = 1; l1 <= 9; ++l1)
  {
    for (int l2 = 1; l2 <= 9; ++l2)
    {
      if (l1 == 1 && l2 == 1)
      {
        continue;
      }
      SCOPED_TRACE(std::to_string(l1) + " x " + std::to_string(l2));
      check_strip(range(0, l1), range(100, l2));
    }
  }
}

TEST(QRStrip, DirectFacesShareTheirHead)
{
  // L1 = 7, L2 = 3: Q = 2, R = 1; the first short vertex heads Q = 2 direct faces.
  const std::vector<Face> faces = qr_strip(range(0, 7), range(10, 3));
  EXPECT_EQ(faces[0][2], 10);
  EXPECT_EQ(faces[1][2], 10);
}

TEST(Relax, ImprovesJitteredSphereAndStaysOnIt)
{
  const TriMesh sphere = test::icosphere(5, 1.0); // the surface
  TriMesh m = test::icosphere(3, 1.0);            // the mesh to relax, jittered
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (Vec3& p : m.points)
  {
    p = (p + Vec3(noise(rng), noise(rng), noise(rng))).normalized();
  }
  const double before = mean_quality(m);
  const SurfaceProjector projector(sphere);
  RelaxOptions options;
  options.iterations = 10;
  relax_on_surface(m, projector, options);
  const double after = mean_quality(m);
  EXPECT_GT(after, before + 0.02);
  EXPECT_GT(after, 0.9);
  for (const Vec3& p : m.points)
  {
    EXPECT_NEAR(p.norm(), 1.0, 2e-3) << "vertices stay on the (polyhedral) sphere";
  }
}

TEST(Relax, BoundaryVerticesSlideAlongTheBoundary)
{
  const TriMesh plane = test::grid(20, 20);
  TriMesh m = test::grid(5, 5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const Topology topo(m);
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    if (!topo.is_boundary_vertex(v))
    {
      m.points[v] += Vec3(u(rng), u(rng), 0);
    }
  }
  const SurfaceProjector projector(plane);
  relax_on_surface(m, projector);
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    if (topo.is_boundary_vertex(v))
    {
      const double d = std::min({ p.x(), p.y(), 1 - p.x(), 1 - p.y() });
      EXPECT_NEAR(d, 0.0, 1e-12) << "boundary vertex " << v << " left the boundary";
    }
  }
}

TEST(Relax, RejectsBadParameters)
{
  TriMesh m = test::grid(2, 2);
  const SurfaceProjector projector(m);
  RelaxOptions o;
  o.step = 0;
  EXPECT_THROW(relax_on_surface(m, projector, o), InvalidParameter);
  o.step = 0.5;
  o.iterations = -1;
  EXPECT_THROW(relax_on_surface(m, projector, o), InvalidParameter);
}

TEST(Snap, PullsAVertexOntoAMissedTip)
{
  // The input: a plane with one tall thin spike; the mesh: the same plane without it.
  TriMesh input = test::grid(8, 8);
  const int centre = 4 * 9 + 4;
  input.points[centre].z() = 0.5;
  TriMesh mesh = test::grid(8, 8);
  SnapOptions options;
  options.threshold = 0.01;
  options.min_angle = 5.0;
  const SnapResult r = snap_to_missed_points(mesh, input, options);
  EXPECT_GE(r.snapped, 1);
  EXPECT_NEAR(r.max_distance_before, 0.5, 1e-12);
  EXPECT_LT(r.max_distance_after, 1e-12) << "the tip is now a vertex of the mesh";
}

TEST(Snap, KeepsTrianglesAboveTheAngleBound)
{
  TriMesh input = test::grid(8, 8);
  input.points[4 * 9 + 4].z() = 0.5;
  TriMesh mesh = test::grid(8, 8);
  SnapOptions options;
  options.threshold = 0.01;
  options.min_angle = 40.0; // a snap onto the spike would make steep, thin triangles
  const SnapResult r = snap_to_missed_points(mesh, input, options);
  EXPECT_EQ(r.snapped, 0);
  EXPECT_GE(r.rejected, 1);
}

TEST(Flip, ImprovesASliverPair)
{
  // Two triangles sharing a long diagonal of a thin rhombus: flipping it to the short one
  // raises the smallest angle.
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 0.2, 0 }, { 1, -0.2, 0 }, { 1, 1, 0 }, { 1, -1, 0 },
    { -1, 0, 0 }, { 3, 0, 0 } };
  m.faces = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 2, 4 }, { 2, 1, 4 }, { 3, 0, 5 }, { 1, 3, 5 },
    { 6, 0, 4 }, { 6, 5, 0 }, { 1, 7, 4 }, { 7, 1, 5 } };
  FlipOptions o;
  o.max_min_angle = 30;
  EXPECT_EQ(flip_bad_edges(m, o), 1);
  const Topology t(m);
  EXPECT_GE(t.find_edge(2, 3), 0) << "the short diagonal replaced the long one";
  EXPECT_LT(t.find_edge(0, 1), 0);
  EXPECT_TRUE(t.is_consistently_oriented(m));
}

TEST(Prediction, LoopVertexCounts)
{
  // Icosahedron: 12 vertices, 30 edges, 20 faces -> 42 after one Loop level, 162 after two.
  const TriMesh ico = test::icosahedron();
  EXPECT_EQ(predicted_refined_vertices(ico, 0), 12);
  EXPECT_EQ(predicted_refined_vertices(ico, 1), 42);
  EXPECT_EQ(predicted_refined_vertices(ico, 2), 162);
  // A hexagonal fan alone: 7 vertices -> 19 -> 61; two separate fans count twice.
  EXPECT_EQ(predicted_unshared_vertices({ 6 }, 1), 19);
  EXPECT_EQ(predicted_unshared_vertices({ 6, 6 }, 2), 122);
  EXPECT_EQ(initial_sites_for_target(1200, 1), 100);
}

TEST(Repair, MovesAnInteriorSliverVertexBack)
{
  // A 6 x 6 grid (all triangles 45-45-90) with interior vertex (3, 3) pushed almost onto its
  // neighbour (4, 3): its triangles become needles and caps under 10 degrees.
  const TriMesh input = test::grid(6, 6);
  TriMesh m = input;
  const int v = 3 * 7 + 3;
  m.points[v] = Vec3(3.85 / 6, 3.05 / 6, 0.0);
  ASSERT_LT(test::min_angle(m), 10.0);
  const std::vector<Face> faces = m.faces;
  const SurfaceProjector surface(input);
  const RepairResult r = repair_bad_triangles(m, surface);
  EXPECT_GE(r.bad_before, 4);
  EXPECT_EQ(r.bad_after, 0);
  EXPECT_GE(test::min_angle(m), 30.0);
  EXPECT_NEAR(r.min_angle_after, test::min_angle(m), 1e-9);
  EXPECT_EQ(r.flips, 0) << "vertex moves alone repair this; no flip may cost regularity";
  EXPECT_EQ(m.faces, faces);
  for (const Vec3& p : m.points)
  {
    EXPECT_NEAR(p.z(), 0.0, 1e-12) << "vertices stay on the input plane";
  }
}

TEST(Repair, BoundaryVertexSlidesAlongTheBoundary)
{
  // Boundary vertex (3, 0) moved along the boundary next to (4, 0): its triangles degenerate.
  // It may only slide along y = 0 (the input boundary).
  const TriMesh input = test::grid(6, 6);
  TriMesh m = input;
  m.points[3] = Vec3(3.9 / 6, 0.0, 0.0);
  ASSERT_LT(test::min_angle(m), 10.0);
  const SurfaceProjector surface(input);
  const RepairResult r = repair_bad_triangles(m, surface);
  EXPECT_EQ(r.bad_after, 0);
  EXPECT_GE(test::min_angle(m), 30.0);
  EXPECT_NEAR(m.points[3].y(), 0.0, 1e-12);
  EXPECT_NEAR(m.points[3].z(), 0.0, 1e-12);
  EXPECT_LT(m.points[3].x(), 3.6 / 6);
}

TEST(Repair, FixedVerticesStayAndBadParametersThrow)
{
  const TriMesh input = test::grid(6, 6);
  TriMesh m = input;
  const int v = 3 * 7 + 3;
  m.points[v] = Vec3(3.85 / 6, 3.05 / 6, 0.0);
  const SurfaceProjector surface(input);
  RepairOptions o;
  o.fixed.assign(m.points.size(), 0);
  o.fixed[v] = 1;
  o.flips = false;
  const Vec3 p = m.points[v];
  const RepairResult r = repair_bad_triangles(m, surface, o);
  EXPECT_EQ(m.points[v], p);
  EXPECT_GT(r.min_angle_after, r.min_angle_before) << "the neighbours still move";
  o.fixed.resize(3);
  EXPECT_THROW(repair_bad_triangles(m, surface, o), InvalidParameter);
  RepairOptions bad_angle;
  bad_angle.target_angle = 70;
  EXPECT_THROW(repair_bad_triangles(m, surface, bad_angle), InvalidParameter);
}

TEST(Repair, CurvedSurfaceVerticesStayOnTheSurface)
{
  // Icosphere (642 vertices) with one vertex dragged along the surface next to a neighbour;
  // after the repair every moved vertex lies on the input sphere mesh and no triangle is bad.
  const TriMesh input = test::icosphere(3);
  TriMesh m = input;
  const Topology topo(m);
  const int v = 100;
  const int w = *topo.neighbors_begin(v);
  const SurfaceProjector surface(input);
  m.points[v] = surface.onto_surface(m.points[w] + 0.1 * (m.points[v] - m.points[w])).point;
  ASSERT_LT(test::min_angle(m), 15.0);
  const RepairResult r = repair_bad_triangles(m, surface);
  EXPECT_GT(r.moves, 0);
  EXPECT_GE(r.min_angle_after, 30.0);
  const ClosestPointQuery q(input);
  for (const Vec3& p : m.points)
  {
    EXPECT_LT(std::sqrt(q.closest(p).distance2), 1e-9);
  }
}

TEST(Flip, ValencePenaltyKeepsRegularVertices)
{
  // Regular grid (interior valence 6); vertex (3, 2) pushed next to the diagonal (2,2)-(3,3)
  // makes a cap whose flip raises the angle but turns four valence-6 vertices into 5, 5, 7, 7.
  auto make = [] {
    TriMesh m = test::grid(6, 6);
    m.points[2 * 7 + 3] = Vec3(2.6 / 6, 2.45 / 6, 0.0);
    return m;
  };
  TriMesh free_flip = make();
  FlipOptions o;
  o.max_min_angle = 30;
  EXPECT_GE(flip_bad_edges(free_flip, o), 1);
  EXPECT_GE(Topology(free_flip).find_edge(2 * 7 + 3, 3 * 7 + 2), 0);
  TriMesh kept = make();
  o.valence_penalty = 100;
  EXPECT_EQ(flip_bad_edges(kept, o), 0);
  EXPECT_EQ(kept.faces, make().faces);
}

TEST(Degenerate, CentroidIsProjectedOntoTheSurface)
{
  // A vertex of an icosphere placed on the midpoint of the opposite edge of one of its
  // triangles: a zero-area triangle. Without a surface the fix leaves the vertex at the flat
  // centroid of its neighbours (inside the sphere); with it, back on the input surface.
  const TriMesh input = test::icosphere(2);
  auto make = [&] {
    TriMesh m = input;
    const Face f = m.faces[0];
    m.points[f[0]] = 0.5 * (m.points[f[1]] + m.points[f[2]]);
    return m;
  };
  const int v = input.faces[0][0];
  TriMesh flat = make();
  EXPECT_GE(fix_degenerate_triangles(flat), 1);
  const ClosestPointQuery q(input);
  EXPECT_GT(std::sqrt(q.closest(flat.points[v]).distance2), 1e-3);
  TriMesh on = make();
  const SurfaceProjector surface(input);
  EXPECT_GE(fix_degenerate_triangles(on, &surface), 1);
  EXPECT_LT(std::sqrt(q.closest(on.points[v]).distance2), 1e-9);
  const Face& f = on.faces[0];
  EXPECT_GT((on.points[f[1]] - on.points[f[0]]).cross(on.points[f[2]] - on.points[f[0]]).norm(), 1e-6);
}

TEST(FarEdges, EdgeAcrossAGrooveIsReplaced)
{
  // Input: a grid with a V groove along x = 0.5 (depth 0.3, walls from x = 0.1 and x = 0.9
  // with slope 0.75). Output: two triangles whose
  // shared edge (0.1, 0.5) - (0.9, 0.5) bridges the groove; the other diagonal runs along
  // the groove bottom. The flip (or a split onto the groove) must bring the edges closer.
  TriMesh input = test::grid(8, 8);
  for (Vec3& p : input.points)
  {
    p.z() = -0.3 * std::max(0.0, 1.0 - std::abs(p.x() - 0.5) / 0.4);
  }
  // Two more triangles give the ends of the bridging edge valence 4 (boundary), so it may
  // lose an edge.
  TriMesh m;
  m.points = { { 0.1, 0.5, 0.0 }, { 0.9, 0.5, 0.0 }, { 0.5, 0.1, -0.3 }, { 0.5, 0.9, -0.3 },
    { 0.05, 0.05, 0.0 }, { 0.95, 0.95, 0.0 } };
  m.faces = { { 0, 1, 3 }, { 1, 0, 2 }, { 2, 0, 4 }, { 3, 1, 5 } };
  const SurfaceProjector surface(input);
  auto edge_error = [&](int a, int b) {
    double e = 0;
    for (double s : { 0.25, 0.5, 0.75 })
    {
      const Vec3 x = m.points[a] + s * (m.points[b] - m.points[a]);
      e = std::max(e, (surface.onto_surface(x).point - x).norm());
    }
    return e;
  };
  ASSERT_GT(edge_error(0, 1), 0.1);
  ASSERT_LT(edge_error(2, 3), 1e-9);
  std::vector<int> data = { 7, 9, 11, 13 };
  FarEdgeOptions o;
  const FarEdgeResult r = flip_far_edges(m, surface, o, &data);
  EXPECT_EQ(r.flips, 1);
  EXPECT_EQ(r.splits, 0);
  EXPECT_EQ(data.size(), m.faces.size());
  const Topology t(m);
  EXPECT_LT(t.find_edge(0, 1), 0) << "the bridging edge is gone";
  EXPECT_GE(t.find_edge(2, 3), 0) << "the edge along the groove bottom replaced it";
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.is_consistently_oriented(m));
  EXPECT_EQ(t.euler_characteristic(), 1);
  // Disabled: nothing changes.
  TriMesh same = m;
  FarEdgeOptions off;
  off.threshold = 0;
  EXPECT_EQ(flip_far_edges(same, surface, off).flips, 0);
  EXPECT_EQ(same.faces, m.faces);
}

TEST(Snap, PartialMoveTowardsASteepSpike)
{
  // A spike of height 2 over a 1/8 grid: snapping a vertex onto its tip would stand its
  // triangles almost on edge (turn bound), so the nearest vertex moves only part of the way;
  // with partial moves disabled nothing moves.
  TriMesh input = test::grid(8, 8);
  input.points[4 * 9 + 4].z() = 2.0;
  SnapOptions options;
  options.threshold = 0.01;
  options.min_angle = 5.0;
  options.partial_threshold = 0.0;
  TriMesh full = test::grid(8, 8);
  const SnapResult none = snap_to_missed_points(full, input, options);
  EXPECT_EQ(none.snapped, 0);
  options.partial_threshold = 0.01;
  TriMesh part = test::grid(8, 8);
  const SnapResult r = snap_to_missed_points(part, input, options);
  EXPECT_GE(r.partial, 1);
  EXPECT_GE(r.snapped, r.partial);
  EXPECT_GT(part.points[4 * 9 + 4].z(), 0.5);
  EXPECT_LT(part.points[4 * 9 + 4].z(), 2.0);
  EXPECT_LT(r.max_distance_after, 0.75 * r.max_distance_before);
}

TEST(Repair, FixedRadiusLetsAPinnedVertexShiftALittle)
{
  // The sliver vertex of the interior test is pinned (as a snapped vertex would be), and its
  // neighbours too, so only it could repair its triangles: with fixed_radius 0 it stays, with
  // 0.2 it shifts at most a fifth of its mean edge and the smallest angle rises.
  const TriMesh input = test::grid(6, 6);
  TriMesh m = input;
  const int v = 3 * 7 + 3;
  m.points[v] = Vec3(3.7 / 6, 3.1 / 6, 0.02);
  const SurfaceProjector surface(input);
  RepairOptions o;
  o.flips = false;
  o.floor_angle = 0;
  o.fixed.assign(m.points.size(), 1);
  TriMesh stay = m;
  repair_bad_triangles(stay, surface, o);
  EXPECT_EQ(stay.points, m.points);
  const Topology topo(m);
  double mean_edge = 0;
  for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
  {
    mean_edge += (m.points[*w] - m.points[v]).norm();
  }
  mean_edge /= topo.valence(v);
  o.fixed_radius = 0.2;
  const RepairResult r = repair_bad_triangles(m, surface, o);
  EXPECT_GT(r.moves, 0);
  EXPECT_GT(r.min_angle_after, r.min_angle_before + 1.0);
  EXPECT_LE((m.points[v] - stay.points[v]).norm(), 0.2 * mean_edge + 1e-12);
  EXPECT_NEAR(m.points[v].z(), 0.02, 1e-12) << "moved in the tangent plane, not projected";
}

// The last vertex moves never make a sliver the mesh does not have: also not when a
// vertex's ring is folded (a triangle facing against the surface), where any unfolding
// position used to win, down to 3.7 degrees on the horse.
TEST(OptimizeBadTriangles, NeverMakesASliverItDoesNotHave)
{
  const TriMesh sphere = test::icosphere(4);
  const SurfaceProjector projector(sphere);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  int folded_cases = 0;
  for (int trial = 0; trial < 100; ++trial)
  {
    TriMesh m = test::icosphere(2);
    const double h = 2.0 * std::sin(0.5 * 1.1071487) / 4.0; // about the level-2 edge length
    for (Vec3& p : m.points)
    {
      p = projector.onto_surface(p + 0.8 * h * Vec3(noise(rng), noise(rng), noise(rng))).point;
    }
    double before = 180;
    int folded = 0;
    for (const Face& f : m.faces)
    {
      const Vec3 &a = m.points[f[0]], &b = m.points[f[1]], &c = m.points[f[2]];
      before = std::min(before, triangle_min_angle(a, b, c));
      folded += (b - a).cross(c - a).dot((a + b + c) / 3.0) <= 0;
    }
    folded_cases += folded > 0;
    optimize_bad_triangles(m, projector, OptimizeOptions{ 30.0, 4 });
    double after = 180;
    for (const Face& f : m.faces)
    {
      after = std::min(after, triangle_min_angle(m.points[f[0]], m.points[f[1]], m.points[f[2]]));
    }
    EXPECT_GE(after, std::min(before, 10.0) - 1e-9) << "trial " << trial;
  }
  EXPECT_GT(folded_cases, 0) << "the noise folds some triangles";
}

// A vertex almost on a boundary edge, and an ear (a boundary vertex with one triangle, almost
// on the segment between its neighbours): both slivers go, the topology stays.
namespace
{
// A flat annulus, hole radius 1, outer radius 3: `na` vertices per ring, `nr` rings.
TriMesh annulus(int na, int nr)
{
  TriMesh m;
  for (int j = 0; j < nr; ++j)
  {
    const double r = 1.0 + 2.0 * j / (nr - 1);
    for (int i = 0; i < na; ++i)
    {
      const double a = 2.0 * 3.14159265358979323846 * i / na;
      m.points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
  }
  for (int j = 0; j + 1 < nr; ++j)
  {
    for (int i = 0; i < na; ++i)
    {
      const int a = j * na + i, b = j * na + (i + 1) % na;
      const int c = a + na, d = b + na;
      m.faces.push_back({ a, b, d });
      m.faces.push_back({ a, d, c });
    }
  }
  return m;
}
} // namespace

TEST(SplitFarBoundaryEdges, ChordsAcrossARoundHoleAreSplitOnTheInputRim)
{
  // The input's hole rim has 96 vertices; the coarse copy's 10 chords cut 0.049 into the
  // hole (1 - cos 18 deg), 0.58% of the diagonal (8.5), over the 0.4% threshold.
  const TriMesh input = annulus(96, 9);
  const SurfaceProjector projector(input);
  TriMesh m = annulus(10, 5);
  std::vector<int> data(m.faces.size(), 7);
  const Topology before(m);
  // The coarse copy's diagonals make 11-degree halves at the hole: the angle floor is 5 here.
  const int splits = split_far_boundary_edges(m, projector, HoleChordOptions{ 0.004, 5.0, 2 }, &data);
  EXPECT_GE(splits, 10);
  const Topology after(m);
  EXPECT_TRUE(after.is_manifold());
  EXPECT_TRUE(after.is_consistently_oriented(m));
  EXPECT_EQ(after.euler_characteristic(), before.euler_characteristic());
  EXPECT_EQ(after.boundary_loops().size(), 2u);
  EXPECT_EQ(data.size(), m.faces.size());
  // Every hole-rim edge now runs within the threshold of the rim; new vertices are on it.
  const double tau = 0.004 * bounding_box_diagonal(input.points);
  for (int e = 0; e < after.num_edges(); ++e)
  {
    const auto& ev = after.edge_vertices(e);
    const Vec3 mid = 0.5 * (m.points[ev[0]] + m.points[ev[1]]);
    if (after.is_boundary_edge(e) && mid.norm() < 2.0)
    {
      EXPECT_LT(1.0 - mid.norm(), tau) << "edge " << ev[0] << "-" << ev[1];
    }
  }
  for (int v = annulus(10, 5).num_vertices(); v < m.num_vertices(); ++v)
  {
    EXPECT_TRUE(std::abs(m.points[v].norm() - 1.0) < 1e-9 || std::abs(m.points[v].norm() - 3.0) < 1e-9)
      << "new vertex " << v << " off the input's rims";
  }
  // An apex already on the rim: the triangle over the chord covers part of the hole and goes.
  const TriMesh fan = annulus(96, 2);
  // Rim vertices 0, 1, 2 with faces (0,1,97),(0,97,96),(1,2,98),(1,98,97): replace the rim
  // edges 0-1 and 1-2 by the chord 0-2 with vertex 1 inside (not on the boundary).
  TriMesh cut = fan;
  cut.faces.push_back({ 2, 1, 0 }); // fills the notch: 1 becomes interior, 0-2 a chord
  const Topology cb(cut);
  ASSERT_TRUE(cb.is_manifold());
  ASSERT_FALSE(cb.is_boundary_vertex(1));
  const SurfaceProjector fine(fan); // holds a reference to the mesh
  EXPECT_EQ(split_far_boundary_edges(cut, fine, HoleChordOptions{ 1e-5, 12.0, 2 }, nullptr), 1);
  const Topology ca(cut);
  EXPECT_TRUE(ca.is_boundary_vertex(1));
  EXPECT_EQ(ca.euler_characteristic(), cb.euler_characteristic());
  EXPECT_EQ(cut.num_faces(), fan.num_faces());
  // Nothing to do on the input itself, or on a closed surface.
  TriMesh same = input;
  EXPECT_EQ(split_far_boundary_edges(same, projector), 0);
  TriMesh sphere = test::icosphere(2);
  EXPECT_EQ(split_far_boundary_edges(sphere, SurfaceProjector(test::icosphere(3))), 0);
}

TEST(SplitFarBoundaryEdges, ATriangleOverTheHoleGoesWithItsApexOntoTheRim)
{
  // The chord A-B is a diameter of the input's unit hole; its triangle's apex C sits inside the
  // hole near the top of the rim, so the triangle covers the upper half of the hole, and the
  // output's hole is the lower half (A-B-D). Neither arc's farthest rim vertex is C: the
  // triangle goes and C moves onto the rim.
  const TriMesh input = annulus(96, 9);
  const SurfaceProjector projector(input);
  TriMesh m;
  m.points = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, 0.95, 0 }, { 0, -1, 0 }, { -3, -3, 0 },
    { 3, -3, 0 }, { 3, 3, 0 }, { -3, 3, 0 } };
  enum { A, B, C, D, E, F, G, H };
  m.faces = { { A, B, C }, { C, B, G }, { C, G, H }, { C, H, A }, { D, F, B }, { B, F, G },
    { E, F, D }, { E, D, A }, { E, A, H } };
  const Topology before(m);
  ASSERT_TRUE(before.is_manifold());
  ASSERT_FALSE(before.is_boundary_vertex(C));
  EXPECT_GE(split_far_boundary_edges(m, projector), 1);
  const Topology after(m);
  EXPECT_TRUE(after.is_manifold());
  EXPECT_TRUE(after.is_consistently_oriented(m));
  EXPECT_EQ(after.euler_characteristic(), before.euler_characteristic());
  EXPECT_EQ(after.boundary_loops().size(), 2u);
  EXPECT_TRUE(after.is_boundary_vertex(C));
  EXPECT_NEAR(m.points[C].norm(), 1.0, 1.0 - std::cos(M_PI / 96));
  for (const Face& f : m.faces)
  {
    EXPECT_FALSE(std::count(f.begin(), f.end(), A) && std::count(f.begin(), f.end(), B) &&
      std::count(f.begin(), f.end(), C));
  }
}

namespace
{
// An open cylinder of radius 1 along z from 0 to `height`: `na` vertices per ring, `nr` rings;
// with `staggered` every ring turns by half a step and the first ring above the rim is at 0.3.
TriMesh open_cylinder(int na, int nr, double height, bool staggered)
{
  TriMesh m;
  for (int j = 0; j < nr; ++j)
  {
    for (int i = 0; i < na; ++i)
    {
      const double a = 2.0 * M_PI * (i + (staggered ? 0.5 * j : 0.0)) / na;
      const double z = !staggered ? height * j / (nr - 1)
        : j == 0                  ? 0.0
                                  : 0.3 + (height - 0.3) * (j - 1) / (nr - 2);
      m.points.emplace_back(std::cos(a), std::sin(a), z);
    }
  }
  for (int j = 0; j + 1 < nr; ++j)
  {
    for (int i = 0; i < na; ++i)
    {
      const int a = j * na + i, b = j * na + (i + 1) % na, c = a + na, d = b + na;
      if (staggered)
      {
        m.faces.push_back({ a, b, c });
        m.faces.push_back({ b, d, c });
      }
      else
      {
        m.faces.push_back({ a, b, d });
        m.faces.push_back({ a, d, c });
      }
    }
  }
  return m;
}
} // namespace

TEST(SplitFarBoundaryEdges, ACurvedRimIsNotAHole)
{
  // A 12-sided cylinder on a fine one: its rim edges are chords 0.034 inside the rim circles
  // (over the 0.4% threshold) and its rim triangles' centroids lie under the curved surface, not
  // over a hole. The edges are split on the rim; no triangle goes and no vertex moves.
  const TriMesh input = open_cylinder(384, 200, 2.0, false);
  const SurfaceProjector projector(input);
  TriMesh m = open_cylinder(12, 6, 2.0, true);
  const TriMesh before = m;
  const int splits = split_far_boundary_edges(m, projector);
  EXPECT_EQ(splits, 24);
  EXPECT_EQ(m.num_faces(), before.num_faces() + splits);
  for (int v = 0; v < before.num_vertices(); ++v)
  {
    EXPECT_EQ(m.points[v], before.points[v]) << "vertex " << v;
  }
}

TEST(AbsorbBoundaryApexes, FlatTrianglesOverTheBoundaryGo)
{
  const TriMesh plane = test::grid(4, 4, 4.0, 4.0);
  const SurfaceProjector projector(plane);
  TriMesh m = plane;
  auto id = [](int i, int j) { return j * 5 + i; };
  m.points[id(2, 1)] = Vec3(1.5, 0.05, 0.0); // apex of (1,0) (2,0) at 168.6 degrees
  m.points.emplace_back(3.5, -0.03, 0.0);   // ear over (3,0) (4,0), 176.6 degrees
  m.faces.push_back({ id(4, 0), id(3, 0), 25 });
  std::vector<int> data(m.faces.size());
  for (std::size_t f = 0; f < data.size(); ++f)
  {
    data[f] = static_cast<int>(f);
  }
  const Topology before(m);
  ASSERT_TRUE(before.is_manifold());
  EXPECT_EQ(absorb_boundary_apexes(m, projector, BoundaryApexOptions{ 150.0 }, &data), 2);
  const Topology after(m);
  EXPECT_TRUE(after.is_manifold());
  EXPECT_TRUE(after.is_consistently_oriented(m));
  EXPECT_EQ(after.euler_characteristic(), before.euler_characteristic());
  EXPECT_EQ(after.boundary_loops().size(), 1u);
  EXPECT_EQ(m.num_vertices(), 25);
  EXPECT_EQ(m.num_faces(), 31);
  ASSERT_EQ(data.size(), m.faces.size());
  EXPECT_EQ(data.back(), 31) << "face data follows the kept faces";
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    EXPECT_TRUE(after.is_used(v));
  }
  // The apex is on the boundary now, and no triangle is flat.
  EXPECT_NEAR(m.points[id(2, 1)].y(), 0.0, 1e-12);
  for (const Face& f : m.faces)
  {
    EXPECT_GT(triangle_min_angle(m.points[f[0]], m.points[f[1]], m.points[f[2]]), 10.0);
  }
  // Nothing to do on a clean grid, or on a closed surface.
  TriMesh clean = plane;
  EXPECT_EQ(absorb_boundary_apexes(clean, projector), 0);
  TriMesh sphere = test::icosphere(2);
  EXPECT_EQ(absorb_boundary_apexes(sphere, SurfaceProjector(test::icosphere(3))), 0);
}

TEST(AbsorbBoundaryApexes, AnApexStaysWhenTheRimWouldFlattenItsOtherTriangle)
{
  // Apex c = (1.5, 0.05) over the boundary edge a b at 168.6 degrees, and a second triangle
  // (g, a, c) over the boundary edge g a: on the rim c would be on the line of g and a, and
  // (g, a, c) flat (a small hole's rim left the dragon's result with such a triangle).
  const TriMesh plane = test::grid(12, 4, 3.0, 1.0);
  const SurfaceProjector projector(plane);
  TriMesh m;
  m.points = { Vec3(0.5, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(1.5, 0.05, 0),
    Vec3(1.5, 1, 0) }; // g a b c t
  m.faces = { { 1, 2, 3 }, { 0, 1, 3 }, { 0, 3, 4 }, { 3, 2, 4 } };
  const TriMesh before = m;
  EXPECT_EQ(absorb_boundary_apexes(m, projector), 0);
  EXPECT_EQ(m.faces, before.faces);
  EXPECT_EQ(m.points, before.points);
}

// The invariant check names the pass and the first invariant broken.
TEST(StitchInvariants, BrokenMeshesFailWithTheExactMessage)
{
  const TriMesh sphere = test::icosphere(2);
  const MeshInvariants closed = measure_invariants(sphere);
  EXPECT_EQ(closed.euler_characteristic, 2);
  EXPECT_EQ(closed.boundary_loops, 0);
  EXPECT_EQ(invariant_violation(sphere, closed), "");
  EXPECT_NO_THROW(check_invariants(sphere, closed, "flip_bad_edges"));
  auto message = [](const TriMesh& m, const MeshInvariants& expected) {
    try
    {
      check_invariants(m, expected, "flip_bad_edges");
    }
    catch (const ProcessingError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TriMesh holed = sphere; // one face fewer: a hole
  holed.faces.pop_back();
  EXPECT_EQ(message(holed, closed),
    "invariants broken after flip_bad_edges: Euler characteristic 1, expected 2");
  EXPECT_EQ(message(holed, MeshInvariants{ 1, 0 }),
    "invariants broken after flip_bad_edges: 1 boundary loops, expected 0");
  TriMesh turned = sphere; // one face turned over
  std::swap(turned.faces[0][1], turned.faces[0][2]);
  EXPECT_EQ(message(turned, closed),
    "invariants broken after flip_bad_edges: not consistently oriented");
  TriMesh fin = sphere; // a third face on an edge (whose two ends become non-manifold too)
  const Face& f = sphere.faces[0];
  fin.points.push_back(Vec3(2, 2, 2));
  fin.faces.push_back({ f[0], f[1], static_cast<int>(fin.points.size()) - 1 });
  EXPECT_EQ(message(fin, closed),
    "invariants broken after flip_bad_edges: not manifold (1 non-manifold edges, 2 non-manifold "
    "vertices)");
}

// Every pass of the finish is recorded, and with check_invariants on checked.
TEST(StitchInvariants, FinishRecordsAndChecksEveryPass)
{
  const TriMesh sphere = test::icosphere(4);
  FinishResult r;
  r.mesh = test::icosphere(2);
  r.face_segment.assign(r.mesh.faces.size(), 0);
  FinishOptions options;
  options.check_invariants = true;
  finish_plain(r, SurfaceProjector(sphere), options);
  ASSERT_FALSE(r.passes.empty());
  EXPECT_EQ(r.passes.front().name, "relax_on_surface");
  EXPECT_EQ(r.passes.back().name, "fix_degenerate_triangles");
  EXPECT_EQ(r.invariant_checks, static_cast<int>(r.passes.size()));
  for (const PassReport& pass : r.passes)
  {
    EXPECT_EQ(pass.folded, 0) << pass.name; // a sphere finished on a sphere folds nothing
  }
}

// Counting folded triangles after each pass is measurement only: the same mesh without it, and
// -1 in every report.
TEST(StitchInvariants, FoldedCountsDoNotChangeTheFinish)
{
  const TriMesh sphere = test::icosphere(4);
  const SurfaceProjector projector(sphere);
  TriMesh turned = test::icosphere(2);
  for (int f = 0; f < 5; ++f)
  {
    std::swap(turned.faces[f][1], turned.faces[f][2]);
  }
  EXPECT_EQ(count_folded_against(turned, projector), 5);
  EXPECT_EQ(count_folded_against(test::icosphere(2), projector), 0);

  FinishResult counted, plain;
  counted.mesh = plain.mesh = test::icosphere(2);
  counted.face_segment.assign(counted.mesh.faces.size(), 0);
  plain.face_segment = counted.face_segment;
  FinishOptions with, without;
  with.count_folded = true;
  finish_plain(counted, projector, with);
  finish_plain(plain, projector, without);
  EXPECT_EQ(counted.mesh.points, plain.mesh.points);
  EXPECT_EQ(counted.mesh.faces, plain.mesh.faces);
  ASSERT_EQ(counted.passes.size(), plain.passes.size());
  for (std::size_t i = 0; i < plain.passes.size(); ++i)
  {
    EXPECT_EQ(counted.passes[i].folded, 0) << counted.passes[i].name;
    EXPECT_EQ(plain.passes[i].folded, -1) << plain.passes[i].name;
  }
}

namespace
{
// A plate of thickness `t` over [0, 1]^2 given by its two faces: the top at z = t facing up,
// the bottom at z = 0 facing down (the rim is left open; closest points never reach it here).
TriMesh thin_plate(double t)
{
  TriMesh top = test::grid(10, 10), bottom = test::grid(10, 10);
  for (Vec3& p : top.points)
  {
    p.z() = t;
  }
  TriMesh plate = top;
  const int base = plate.num_vertices();
  plate.points.insert(plate.points.end(), bottom.points.begin(), bottom.points.end());
  for (const Face& f : bottom.faces)
  {
    plate.faces.push_back({ f[0] + base, f[2] + base, f[1] + base });
  }
  return plate;
}

// An upward-facing sheet over [0.3, 0.7]^2 whose rim lies on the plate's top and whose inner
// vertices sank to z = depth, nearer the bottom: its triangles fold against the plate.
TriMesh sunk_sheet(double t, double depth)
{
  TriMesh sheet = test::grid(6, 6, 0.4, 0.4);
  for (int j = 0; j <= 6; ++j)
  {
    for (int i = 0; i <= 6; ++i)
    {
      Vec3& p = sheet.points[j * 7 + i];
      p += Vec3(0.3, 0.3, 0.0);
      p.z() = (i == 0 || j == 0 || i == 6 || j == 6) ? t : depth;
    }
  }
  return sheet;
}
} // namespace

TEST(Unfold, ASheetSunkIntoAThinPlateGoesBackToTheSideItFaces)
{
  const double t = 0.01;
  const TriMesh input = thin_plate(t);
  const SurfaceProjector plate(input);
  TriMesh sheet = sunk_sheet(t, 0.2 * t);
  const int folded = count_folded_against(sheet, plate);
  ASSERT_GT(folded, 0);
  const UnfoldResult r = unfold_against_input(sheet, plate);
  EXPECT_EQ(r.folded_before, folded);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(count_folded_against(sheet, plate), 0);
  EXPECT_EQ(r.moves, 25); // the 5 x 5 inner vertices; the rim is boundary and stays
  for (const Vec3& p : sheet.points)
  {
    EXPECT_NEAR(p.z(), t, 1e-12);
  }
}

TEST(FlipFoldedEdges, APleatIsFlippedFlatAndAFlatGridStays)
{
  // On a plane, (a, b, c) and (b, a, d) with d inside (a, b, c): the second triangle is folded
  // over the first. Flipping a b to c d gives two triangles facing up (smallest angle 26.6
  // degrees) without moving a vertex; the flat grid has nothing to flip.
  const TriMesh plane = test::grid(12, 10, 3.0, 2.5);
  const SurfaceProjector projector(plane);
  TriMesh m;
  const Vec3 o(1, 1, 0);
  m.points = { o + Vec3(0, 0, 0), o + Vec3(1, 0, 0), o + Vec3(0.5, 1, 0), o + Vec3(0.5, 0.3, 0),
    o + Vec3(-0.5, -0.8, 0), o + Vec3(1.5, -0.8, 0), o + Vec3(-0.6, 0.8, 0),
    o + Vec3(1.6, 0.8, 0) }; // a b c d e h l r
  m.faces = { { 0, 1, 2 }, { 1, 0, 3 }, { 6, 0, 2 }, { 4, 0, 6 }, { 1, 7, 2 }, { 5, 7, 1 } };
  const ClosestPointQuery query(plane);
  ASSERT_EQ(count_folded(folded_triangles(m, query)), 1);
  const TriMesh before = m;
  EXPECT_EQ(flip_folded_edges(m, projector), 1);
  EXPECT_EQ(count_folded(folded_triangles(m, query)), 0);
  EXPECT_EQ(m.points, before.points);
  // The pair is (a, d, c), (d, b, c) now, in some rotation.
  auto sorted = [](Face t) { std::sort(t.begin(), t.end()); return t; };
  EXPECT_EQ(sorted(m.faces[0]), (Face{ 0, 2, 3 }));
  EXPECT_EQ(sorted(m.faces[1]), (Face{ 1, 2, 3 }));
  EXPECT_GT(test::min_angle(m), 26.0);
  // Held ends: the edge stays.
  TriMesh held = before;
  const std::vector<char> fixed(held.num_vertices(), 1);
  EXPECT_EQ(flip_folded_edges(held, projector, &fixed), 0);
  TriMesh flat = test::grid(4, 4);
  EXPECT_EQ(flip_folded_edges(flat, projector), 0);
  EXPECT_EQ(flat.faces, test::grid(4, 4).faces);
}

TEST(Unfold, FixedVerticesAndAFoldFreeMeshStay)
{
  const double t = 0.01;
  const TriMesh input = thin_plate(t);
  const SurfaceProjector plate(input);
  TriMesh sheet = sunk_sheet(t, 0.2 * t);
  const TriMesh before = sheet;
  const std::vector<char> all(sheet.num_vertices(), 1);
  const UnfoldResult held = unfold_against_input(sheet, plate, &all);
  EXPECT_EQ(held.moves, 0);
  EXPECT_EQ(held.folded_after, held.folded_before);
  EXPECT_EQ(sheet.points, before.points);

  TriMesh flat = sunk_sheet(t, t); // on the top already
  const TriMesh flat_before = flat;
  const UnfoldResult none = unfold_against_input(flat, plate);
  EXPECT_EQ(none.folded_before, 0);
  EXPECT_EQ(none.moves, 0);
  EXPECT_EQ(flat.points, flat_before.points);
}

TEST(Unfold, AVertexPushedPastItsNeighbourGoesBackToTheCentroidOfItsRing)
{
  // On a flat grid an interior vertex pushed a tenth of an edge past its neighbour (and a little
  // aside) turns two of its triangles over. Its own projection is where it is, so the second
  // move applies: the centroid of its ring, which is its grid position.
  const TriMesh plane = test::grid(6, 6);
  const SurfaceProjector projector(plane);
  TriMesh moved = plane;
  const int v = 3 * 7 + 3;
  const double h = 1.0 / 6.0;
  moved.points[v] += Vec3(1.1 * h, 0.05 * h, 0.0);
  ASSERT_EQ(count_folded_against(moved, projector), 2);
  const UnfoldResult r = unfold_against_input(moved, projector);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_EQ(r.moves, 1);
  EXPECT_NEAR((moved.points[v] - plane.points[v]).norm(), 0.0, 1e-12);
}

namespace
{
// The largest distance from the vertices of `from` to the surface of `to`.
double largest_distance(const TriMesh& from, const TriMesh& to)
{
  const ClosestPointQuery query(to);
  double d2 = 0;
  for (const Vec3& p : from.points)
  {
    d2 = std::max(d2, query.closest(p).distance2);
  }
  return std::sqrt(d2);
}

// A grid over [0,1]^2 raised to the dome z = 0.2 sin(pi x) sin(pi y).
TriMesh dome(int n)
{
  TriMesh m = test::grid(n, n);
  for (Vec3& p : m.points)
  {
    p.z() = 0.2 * std::sin(M_PI * p.x()) * std::sin(M_PI * p.y());
  }
  return m;
}
} // namespace

TEST(NormalFit, AnIcosahedronOnASphereMovesOutAlongItsRays)
{
  // The icosahedron inscribed in the unit sphere cuts under it by 1 - 0.795 = 0.205 at its face
  // centres. Moving its vertices out along their normals (its rays, by symmetry) to balance the
  // two squared distances leaves every vertex on its ray at one radius, above the sphere, and
  // the largest distance from the sphere to it lower.
  const TriMesh sphere = test::icosphere(4);
  const SurfaceProjector projector(sphere);
  TriMesh ico = test::icosphere(0);
  const TriMesh before = ico;
  const double miss_before = largest_distance(sphere, ico);
  ASSERT_NEAR(miss_before, 0.205, 0.01);
  NormalFitOptions o;
  o.rounds = 10;
  const NormalFitResult r = fit_along_normals(ico, projector, nullptr, o);
  EXPECT_GE(r.moves, 12);
  EXPECT_EQ(r.refused, 0);
  const double radius = ico.points[0].norm();
  for (int v = 0; v < ico.num_vertices(); ++v)
  {
    EXPECT_NEAR(ico.points[v].norm(), radius, 1e-6);
    EXPECT_NEAR((ico.points[v].normalized() - before.points[v].normalized()).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(radius, 1.05);
  EXPECT_LT(radius, 1.15);
  // The sphere's farthest points from it are over its face centres (at 0.795 of its radius).
  EXPECT_NEAR(largest_distance(sphere, ico), 1.0 - 0.7947 * radius, 0.01);
  EXPECT_LT(largest_distance(sphere, ico), 0.7 * miss_before);
  EXPECT_LT(largest_distance(ico, sphere), 0.15);
}

TEST(NormalFit, BoundaryFixedAndFlatVerticesStay)
{
  // A coarse grid on a dome: its chords run under the dome, so its inner vertices rise (or stay,
  // where the offset is under min_move) and its rim (boundary) stays.
  const TriMesh input = dome(24);
  const SurfaceProjector projector(input);
  TriMesh coarse = dome(4);
  const TriMesh before = coarse;
  const NormalFitResult r = fit_along_normals(coarse, projector);
  EXPECT_GT(r.moves, 0);
  const Topology topo(coarse);
  for (int v = 0; v < coarse.num_vertices(); ++v)
  {
    if (topo.is_boundary_vertex(v))
    {
      EXPECT_EQ(coarse.points[v], before.points[v]);
    }
    else
    {
      EXPECT_GE(coarse.points[v].z(), before.points[v].z());
    }
  }
  const int centre = 2 * 5 + 2;
  EXPECT_GT(coarse.points[centre].z() - before.points[centre].z(), 0.005);
  EXPECT_LT(largest_distance(input, coarse), largest_distance(input, before));

  TriMesh held = before;
  const std::vector<char> all(held.num_vertices(), 1);
  EXPECT_EQ(fit_along_normals(held, projector, &all).moves, 0);
  EXPECT_EQ(held.points, before.points);

  const TriMesh plane = test::grid(12, 12);
  TriMesh flat = test::grid(4, 4);
  const TriMesh flat_before = flat;
  EXPECT_EQ(fit_along_normals(flat, SurfaceProjector(plane)).moves, 0);
  EXPECT_EQ(flat.points, flat_before.points);

  NormalFitOptions bad;
  bad.rounds = -1;
  try
  {
    fit_along_normals(flat, SurfaceProjector(plane), nullptr, bad);
    FAIL() << "no exception";
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "normal fit rounds must be >= 0");
  }
}
