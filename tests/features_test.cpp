// Feature-preserving stitching (stitch/feature_*.h, stitch/finish.h) on procedural meshes with
// known creases.
#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/bad_regions.h"
#include "stitch/feature_relax.h"
#include "stitch/projection.h"
#include "stitch/stitch.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <tuple>

using namespace srmesh;

namespace
{

// Axis-aligned box [-a, a] x [-b, b] x [-c, c], every side an n x n grid of quads split into
// triangles, welded, oriented outwards.
TriMesh box(int n, double a = 1.0, double b = 1.0, double c = 1.0)
{
  TriMesh m;
  std::map<std::tuple<long, long, long>, int> index;
  auto vertex = [&](const Vec3& p) {
    const auto key = std::make_tuple(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
      std::lround(p.z() * 1e6));
    auto it = index.find(key);
    if (it != index.end())
    {
      return it->second;
    }
    m.points.push_back(p);
    return index[key] = static_cast<int>(m.points.size()) - 1;
  };
  const Vec3 half(a, b, c);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { -1, 1 })
    {
      // u, v span the side with u x v pointing along sign * axis.
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      std::vector<std::vector<int>> id(n + 1, std::vector<int>(n + 1));
      for (int i = 0; i <= n; ++i)
      {
        for (int j = 0; j <= n; ++j)
        {
          Vec3 p;
          p[axis] = sign * half[axis];
          p[ua] = half[ua] * (2.0 * i / n - 1.0);
          p[va] = half[va] * (2.0 * j / n - 1.0);
          id[i][j] = vertex(p);
        }
      }
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          const int p00 = id[i][j], p10 = id[i + 1][j], p01 = id[i][j + 1], p11 = id[i + 1][j + 1];
          if (sign > 0)
          {
            m.faces.push_back({ p00, p10, p11 });
            m.faces.push_back({ p00, p11, p01 });
          }
          else
          {
            m.faces.push_back({ p00, p11, p10 });
            m.faces.push_back({ p00, p01, p11 });
          }
        }
      }
    }
  }
  return m;
}

// An icosphere pushed radially onto the box: on the box, but its edges ignore the creases.
TriMesh sphere_on_box(int levels, const Vec3& half)
{
  TriMesh m = test::icosphere(levels, 1.0);
  for (Vec3& p : m.points)
  {
    const Vec3 q = p.cwiseQuotient(half);
    p = p / q.cwiseAbs().maxCoeff();
  }
  return m;
}

// Largest distance from the input's vertices to `mesh` (one side of the Hausdorff distance,
// the side that sees cut creases).
double max_distance_from(const TriMesh& input, const TriMesh& mesh)
{
  const ClosestPointQuery q(mesh);
  double d = 0;
  for (const Vec3& p : input.points)
  {
    d = std::max(d, std::sqrt(q.closest(p).distance2));
  }
  return d;
}

} // namespace

TEST(FeatureLines, BoxHasTwelveCreasesAndSixSides)
{
  const int n = 6;
  const TriMesh b = box(n);
  const FeatureLines lines = detect_features(b, 45.0);
  EXPECT_EQ(lines.num_feature_edges, 12 * n);
  EXPECT_EQ(lines.chains.size(), 12u);
  EXPECT_EQ(lines.num_regions, 6);
  int corners = 0;
  for (char c : lines.corner)
  {
    corners += c;
  }
  EXPECT_EQ(corners, 8);
  for (const auto& chain : lines.chains)
  {
    EXPECT_EQ(chain.size(), static_cast<std::size_t>(n + 1));
    EXPECT_TRUE(lines.corner[chain.front()] && lines.corner[chain.back()]);
  }
}

TEST(FeatureLines, SmoothSphereHasNone)
{
  const FeatureLines lines = detect_features(test::icosphere(3), 45.0);
  EXPECT_EQ(lines.num_feature_edges, 0);
  EXPECT_TRUE(lines.chains.empty());
  EXPECT_EQ(lines.num_regions, 1);
}

TEST(FeatureLines, ThresholdDecides)
{
  // A box's creases are 90 degrees: none above 95.
  EXPECT_EQ(detect_features(box(4), 95.0).num_feature_edges, 0);
  EXPECT_THROW(detect_features(box(4), 0.0), InvalidParameter);
  EXPECT_THROW(detect_features(box(4), 180.0), InvalidParameter);
}

TEST(FeatureLines, ClosedLoopIsSplitIntoThreeChains)
{
  // A cylinder-like prism: the rim of a cube side cut by a fold along a closed line. Use a
  // torus made of 4 x 4 quads: every edge between the square tube's sides is a closed crease.
  const TriMesh t = test::torus(16, 4, 3.0, 1.0);
  const FeatureLines lines = detect_features(t, 45.0);
  // 4 closed creases around the tube (the minor circle has 4 segments: 90-degree folds), each
  // split into 3 open chains at arc-length thirds.
  EXPECT_EQ(lines.chains.size(), 12u);
  for (const auto& chain : lines.chains)
  {
    EXPECT_GE(chain.size(), 2u);
    EXPECT_TRUE(lines.corner[chain.front()] && lines.corner[chain.back()]);
  }
}

// The remedy on a box: an unaligned mesh on the box is constrained and relaxed; the box's
// creases and corners must be reproduced (Hausdorff small), and far better than by the
// ordinary relaxation.
TEST(FeatureConstraints, ReproduceTheCreasesOfABox)
{
  const Vec3 half(1.0, 0.7, 0.5);
  const TriMesh input = box(16, half.x(), half.y(), half.z());
  const double diag = bounding_box_diagonal(input.points);
  const SurfaceProjector projector(input);

  TriMesh plain = sphere_on_box(3, half);
  for (Vec3& p : plain.points)
  {
    p = projector.onto_surface(p).point;
  }
  TriMesh feat = plain;
  RelaxOptions ro;
  relax_on_surface(plain, projector, ro);
  const double plain_error = max_distance_from(input, plain);

  const FeatureLines lines = detect_features(input, 45.0);
  const FeatureProjector fp(input, lines);
  FeatureConstraints fc = constrain_to_features(feat, fp);
  EXPECT_EQ(fc.chains_found, 12);
  EXPECT_EQ(fc.chains_skipped, 0);
  relax_with_features(feat, projector, fp, fc, RelaxOptions{ 10, 0.5 });
  absorb_flat_apexes(feat, fp, fc);
  relax_with_features(feat, projector, fp, fc, RelaxOptions{ 5, 0.5 });
  flip_with_features(feat, fc);
  optimize_with_features(feat, projector, fp, fc, OptimizeOptions{ 30.0, 8 });
  const double feat_error = max_distance_from(input, feat);

  EXPECT_GT(plain_error, 0.02 * diag) << "the ordinary relaxation cuts the box's corners";
  EXPECT_LT(feat_error, 0.004 * diag) << "the feature lines are followed";
  // Every corner of the box is an output vertex, exactly.
  int corners = 0;
  for (int v = 0; v < feat.num_vertices(); ++v)
  {
    if (fc.kind[v] == FeatureConstraints::Corner)
    {
      ++corners;
      EXPECT_NEAR(feat.points[v].cwiseAbs().cwiseQuotient(half).minCoeff(), 1.0, 1e-12);
    }
  }
  EXPECT_EQ(corners, 8);
  // Line vertices lie on two sides of the box at once (on an edge line).
  for (int v = 0; v < feat.num_vertices(); ++v)
  {
    if (fc.kind[v] == FeatureConstraints::OnLine)
    {
      const Vec3 q = feat.points[v].cwiseAbs().cwiseQuotient(half);
      int on = 0;
      for (int k = 0; k < 3; ++k)
      {
        on += std::abs(q[k] - 1.0) < 1e-9;
      }
      EXPECT_EQ(on, 2) << "vertex " << v;
    }
  }
  // Shapes: no sliver, still a closed manifold with the same connectivity size.
  EXPECT_GT(test::min_angle(feat), 15.0);
  const Topology topo(feat);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_EQ(topo.euler_characteristic(), 2);
  EXPECT_EQ(feat.faces.size(), plain.faces.size());
}

TEST(FeatureConstraints, EdgesAlongTheLinesAreNeverFlipped)
{
  const Vec3 half(1.0, 1.0, 1.0);
  const TriMesh input = box(12);
  const SurfaceProjector projector(input);
  TriMesh m = sphere_on_box(3, half);
  for (Vec3& p : m.points)
  {
    p = projector.onto_surface(p).point;
  }
  const FeatureLines lines = detect_features(input, 45.0);
  const FeatureProjector fp(input, lines);
  FeatureConstraints fc = constrain_to_features(m, fp);
  ASSERT_FALSE(fc.line_edges.empty());
  flip_with_features(m, fc, FlipOptions{ 60.0, 0.0, 5 }); // flip whatever can be flipped
  const Topology topo(m);
  for (const auto& e : fc.line_edges)
  {
    EXPECT_GE(topo.find_edge(e[0], e[1]), 0) << "line edge " << e[0] << "-" << e[1];
  }
}

TEST(FeatureConstraints, FinishDeclinesSmoothInput)
{
  const TriMesh sphere = test::icosphere(4);
  TriMesh out = test::icosphere(2);
  const SurfaceProjector projector(sphere);
  StitchOptions options;
  StitchResult result;
  result.mesh = out;
  EXPECT_FALSE(finish_with_features(result, sphere, projector, options));
  EXPECT_EQ(result.mesh.points, out.points);
  options.features.enabled = false;
  EXPECT_FALSE(finish_with_features(result, box(4), SurfaceProjector(box(4)), options));
}

TEST(FeatureSelection, ScoreOfAKnownMesh)
{
  const TriMesh b = box(4);
  const FinishScore s = score_finish(b, b);
  EXPECT_NEAR(s.max_distance_pct, 0.0, 1e-12);
  EXPECT_NEAR(s.min_angle, 45.0, 1e-9);       // right isosceles triangles
  EXPECT_NEAR(s.pct_under_30, 0.0, 1e-12);
  const double q = (6.0 / std::sqrt(3.0)) * (1.0 / (2.0 + std::sqrt(2.0))) / std::sqrt(2.0);
  EXPECT_NEAR(s.mean_quality, q, 1e-9);
  EXPECT_GE(s.failures, 1); // Qavg 0.72 < 0.85
}

TEST(FeatureSelection, Rules)
{
  FinishScore feat, plain;
  feat.mean_quality = plain.mean_quality = 0.86;
  feat.max_distance_pct = plain.max_distance_pct = 1.0;
  feat.failures = 1;
  plain.failures = 2;
  EXPECT_TRUE(prefer_features(feat, plain)) << "fewer targets missed";
  feat.failures = 3;
  EXPECT_FALSE(prefer_features(feat, plain));
  feat.failures = plain.failures;
  feat.mean_quality = 0.80;
  feat.max_distance_pct = 0.7;
  EXPECT_TRUE(prefer_features(feat, plain)) << "tie: distance 30 % smaller";
  feat.mean_quality = 0.90;
  feat.max_distance_pct = 1.15;
  EXPECT_FALSE(prefer_features(feat, plain)) << "tie: distance 15 % larger";
  feat.max_distance_pct = 1.05;
  EXPECT_TRUE(prefer_features(feat, plain)) << "tie, close distances: better quality";
  feat.mean_quality = 0.85;
  EXPECT_FALSE(prefer_features(feat, plain));
}

namespace
{

double mean_quality(const TriMesh& m)
{
  double q = 0;
  for (const Face& f : m.faces)
  {
    q += triangle_quality(m.points[f[0]], m.points[f[1]], m.points[f[2]]);
  }
  return q / std::max<std::size_t>(1, m.faces.size());
}

// Mean quality of the triangles with a line or corner vertex.
double mean_quality_at_lines(const TriMesh& m, const FeatureConstraints& fc)
{
  double q = 0;
  int n = 0;
  for (const Face& f : m.faces)
  {
    if (fc.kind[f[0]] || fc.kind[f[1]] || fc.kind[f[2]])
    {
      q += triangle_quality(m.points[f[0]], m.points[f[1]], m.points[f[2]]);
      ++n;
    }
  }
  return q / std::max(1, n);
}

// A sphere pushed onto the box, projected, constrained to the creases and relaxed: the
// state the band remeshing starts from in the stitcher.
struct ConstrainedBox
{
  Vec3 half{ 1.0, 0.7, 0.25 };
  TriMesh input = box(16, half.x(), half.y(), half.z());
  SurfaceProjector projector{ input };
  FeatureLines lines = detect_features(input, 45.0);
  FeatureProjector fp{ input, lines };
  TriMesh mesh;
  FeatureConstraints fc;

  ConstrainedBox()
  {
    mesh = sphere_on_box(3, half);
    for (Vec3& p : mesh.points)
    {
      p = projector.onto_surface(p).point;
    }
    fc = constrain_to_features(mesh, fp);
    relax_with_features(mesh, projector, fp, fc, RelaxOptions{ 10, 0.5 });
  }

  // Number of the box's sides a point lies on (2 on an edge line, 3 at a corner).
  int sides(const Vec3& p) const
  {
    const Vec3 q = p.cwiseAbs().cwiseQuotient(half);
    int on = 0;
    for (int k = 0; k < 3; ++k)
    {
      on += std::abs(q[k] - 1.0) < 1e-9;
    }
    return on;
  }
};

} // namespace

TEST(FeatureBand, BetterTrianglesNextToTheCreasesSameTopology)
{
  ConstrainedBox b;
  const double q_before = mean_quality(b.mesh);
  const double q_lines_before = mean_quality_at_lines(b.mesh, b.fc);
  const int nv_before = b.mesh.num_vertices();
  std::vector<int> data(b.mesh.faces.size());
  for (std::size_t f = 0; f < data.size(); ++f)
  {
    data[f] = static_cast<int>(f % 7);
  }
  const FeatureBandResult r = remesh_feature_band(b.mesh, b.projector, b.fp, b.fc, {}, &data);
  EXPECT_GT(r.band_vertices, 0);
  EXPECT_GT(r.splits + r.collapses + r.flips, 0);
  const double q_after = mean_quality(b.mesh);
  const double q_lines_after = mean_quality_at_lines(b.mesh, b.fc);
  std::cout << "Qavg " << q_before << " -> " << q_after << ", at the lines " << q_lines_before << " -> " << q_lines_after << "\n";
  EXPECT_GT(q_after, q_before + 0.04) << "before " << q_before << " after " << q_after;
  EXPECT_GT(q_lines_after, q_lines_before + 0.04)
    << "at the lines before " << q_lines_before << " after " << q_lines_after;
  EXPECT_GT(test::min_angle(b.mesh), 15.0);
  // The density is kept: the vertex count changes by a few percent at most.
  EXPECT_NEAR(b.mesh.num_vertices(), nv_before, 0.1 * nv_before);
  // Still a closed, consistently oriented manifold sphere without unused vertices.
  const Topology topo(b.mesh);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_TRUE(topo.is_consistently_oriented(b.mesh));
  EXPECT_EQ(topo.euler_characteristic(), 2);
  for (int v = 0; v < b.mesh.num_vertices(); ++v)
  {
    EXPECT_TRUE(topo.is_used(v)) << "vertex " << v;
  }
  EXPECT_EQ(data.size(), b.mesh.faces.size()) << "the face data follows the faces";
  // The constraints follow the renumbering: corners on three sides, line vertices on two,
  // line edges are edges of the mesh, every line vertex is joined to its line neighbours.
  ASSERT_EQ(b.fc.kind.size(), b.mesh.points.size());
  int corners = 0;
  for (int v = 0; v < b.mesh.num_vertices(); ++v)
  {
    if (b.fc.kind[v] == FeatureConstraints::Corner)
    {
      ++corners;
      EXPECT_EQ(b.sides(b.mesh.points[v]), 3);
    }
    else if (b.fc.kind[v] == FeatureConstraints::OnLine)
    {
      EXPECT_EQ(b.sides(b.mesh.points[v]), 2) << "vertex " << v;
      for (int w : b.fc.line_neighbors[v])
      {
        ASSERT_GE(w, 0);
        EXPECT_GE(topo.find_edge(v, w), 0) << v << "-" << w;
        EXPECT_NE(b.fc.kind[w], FeatureConstraints::Smooth);
      }
    }
  }
  EXPECT_EQ(corners, 8);
  for (const auto& e : b.fc.line_edges)
  {
    EXPECT_GE(topo.find_edge(e[0], e[1]), 0) << "line edge " << e[0] << "-" << e[1];
  }
  EXPECT_LT(max_distance_from(b.input, b.mesh), 0.004 * bounding_box_diagonal(b.input.points));
}

// The share of triangles whose smallest angle is under 30 degrees.
double share_under_30(const TriMesh& m)
{
  int bad = 0;
  for (const Face& t : m.faces)
  {
    bad += triangle_min_angle(m.points[t[0]], m.points[t[1]], m.points[t[2]]) < 30.0;
  }
  return double(bad) / double(m.faces.size());
}

TEST(BadRegionsWithFeatures, FewerBadTrianglesOnABoxWhoseLinesAndCornersStay)
{
  ConstrainedBox b;
  const double bad_before = share_under_30(b.mesh);
  ASSERT_GT(bad_before, 0.01);
  const int nv_before = b.mesh.num_vertices();
  // Flags on the corners, which never move or go: they must end on the corners again.
  std::vector<char> held(b.mesh.points.size(), 0);
  for (int v = 0; v < b.mesh.num_vertices(); ++v)
  {
    held[v] = b.fc.kind[v] == FeatureConstraints::Corner;
  }
  const FeatureBandResult r = remesh_bad_regions(b.mesh, b.projector, b.fp, b.fc, {}, &held);
  EXPECT_GT(r.splits + r.collapses + r.flips, 0);
  const double bad_after = share_under_30(b.mesh);
  std::cout << "under 30 deg " << bad_before << " -> " << bad_after << "\n";
  EXPECT_LT(bad_after, 0.5 * bad_before);
  EXPECT_NEAR(b.mesh.num_vertices(), nv_before, 0.1 * nv_before);
  const Topology topo(b.mesh);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_TRUE(topo.is_consistently_oriented(b.mesh));
  EXPECT_EQ(topo.euler_characteristic(), 2);
  // The flags and the constraints follow the renumbering.
  ASSERT_EQ(held.size(), b.mesh.points.size());
  ASSERT_EQ(b.fc.kind.size(), b.mesh.points.size());
  int corners = 0;
  for (int v = 0; v < b.mesh.num_vertices(); ++v)
  {
    EXPECT_GE(b.sides(b.mesh.points[v]), 1) << "vertex " << v << " is on the box";
    if (b.fc.kind[v] == FeatureConstraints::Corner)
    {
      ++corners;
      EXPECT_EQ(b.sides(b.mesh.points[v]), 3);
    }
    else if (b.fc.kind[v] == FeatureConstraints::OnLine)
    {
      EXPECT_EQ(b.sides(b.mesh.points[v]), 2) << "vertex " << v;
    }
    EXPECT_EQ(held[v] != 0, b.fc.kind[v] == FeatureConstraints::Corner) << "vertex " << v;
  }
  EXPECT_EQ(corners, 8);
  for (const auto& e : b.fc.line_edges)
  {
    EXPECT_GE(topo.find_edge(e[0], e[1]), 0) << "line edge " << e[0] << "-" << e[1];
  }
}

TEST(FeatureBand, OffWithoutIterationsOrConstraints)
{
  ConstrainedBox b;
  const TriMesh before = b.mesh;
  FeatureBandOptions off;
  off.iterations = 0;
  const FeatureBandResult r = remesh_feature_band(b.mesh, b.projector, b.fp, b.fc, off);
  EXPECT_EQ(r.splits + r.collapses + r.flips, 0);
  EXPECT_EQ(b.mesh.points, before.points);
  EXPECT_EQ(b.mesh.faces, before.faces);
  FeatureConstraints none;
  none.kind.assign(b.mesh.points.size(), FeatureConstraints::Smooth);
  remesh_feature_band(b.mesh, b.projector, b.fp, none);
  EXPECT_EQ(b.mesh.faces, before.faces);
}

TEST(FeatureBand, OpenBoxKeepsItsBoundary)
{
  // The box without its top: one boundary loop, whose vertices stay boundary vertices.
  const Vec3 half(1.0, 0.7, 0.5);
  TriMesh input = box(16, half.x(), half.y(), half.z());
  TriMesh open = sphere_on_box(3, half);
  auto drop_top = [&](TriMesh& m) {
    std::vector<Face> kept;
    for (const Face& f : m.faces)
    {
      const Vec3 c = (m.points[f[0]] + m.points[f[1]] + m.points[f[2]]) / 3.0;
      if (c.z() < half.z() - 1e-6 && !(m.points[f[0]].z() > half.z() - 1e-6 &&
          m.points[f[1]].z() > half.z() - 1e-6 && m.points[f[2]].z() > half.z() - 1e-6))
      {
        kept.push_back(f);
      }
    }
    m.faces = kept;
  };
  drop_top(input);
  const SurfaceProjector projector(input);
  for (Vec3& p : open.points)
  {
    p = projector.onto_surface(p).point;
  }
  drop_top(open);
  // Drop the vertices no face uses.
  {
    std::vector<int> map(open.points.size(), -1);
    TriMesh m;
    for (Face& f : open.faces)
    {
      for (int& v : f)
      {
        if (map[v] < 0)
        {
          map[v] = m.num_vertices();
          m.points.push_back(open.points[v]);
        }
        v = map[v];
      }
    }
    m.faces = open.faces;
    open = m;
  }
  const Topology before(open);
  ASSERT_EQ(before.boundary_loops().size(), 1u);
  const int euler = before.euler_characteristic();
  const FeatureLines lines = detect_features(input, 45.0);
  const FeatureProjector fp(input, lines);
  FeatureConstraints fc = constrain_to_features(open, fp);
  ASSERT_TRUE(fc.any());
  const std::size_t boundary_before = before.boundary_loops()[0].size();
  remesh_feature_band(open, projector, fp, fc);
  const Topology after(open);
  EXPECT_TRUE(after.is_manifold());
  EXPECT_EQ(after.euler_characteristic(), euler);
  ASSERT_EQ(after.boundary_loops().size(), 1u);
  EXPECT_EQ(after.boundary_loops()[0].size(), boundary_before) << "no boundary edge split or collapsed";
}
