// remesh_bad_regions: the local remeshing around the bad triangles of the plain finish.
#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/bad_regions.h"
#include "stitch/band_remesher.h"
#include "stitch/projection.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace srmesh;

namespace
{

double distance_to(const TriMesh& m, const Vec3& p)
{
  return std::sqrt(ClosestPointQuery(m).closest(p).distance2);
}

// The unit square's 8 x 8 grid with its row y = 4/8 pushed up to y = 4.85/8: the triangles
// between it and the next row are slivers (height 0.15 of their base: smallest angles under
// 10 degrees), those below it are stretched.
TriMesh squeezed_grid()
{
  TriMesh m = test::grid(8, 8);
  for (Vec3& p : m.points)
  {
    if (std::abs(p.y() - 0.5) < 1e-9)
    {
      p.y() += 0.85 / 8.0;
    }
  }
  return m;
}

// A cone of height 0.5 and base radius 0.25 standing on the unit square at its centre.
double cone(const Vec3& p)
{
  const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
  return 0.5 * std::max(0.0, 1.0 - 4.0 * r);
}

TriMesh with_cone(TriMesh m)
{
  for (Vec3& p : m.points)
  {
    p.z() = cone(p);
  }
  return m;
}

// `mesh` after remesh_bad_regions with the guard tolerance `tolerance` for every edit (0: off).
TriMesh with_guard(TriMesh mesh, const SurfaceProjector& projector, double tolerance)
{
  BadRegionOptions o;
  o.band.guard_tolerance = tolerance;
  o.band.flip_guard_tolerance = tolerance;
  remesh_bad_regions(mesh, projector, o);
  return mesh;
}

} // namespace

TEST(BadRegions, SliversOfAPlaneAreRemeshedOnItsPlaneWithTheSameTopology)
{
  const TriMesh plane = test::grid(24, 24);
  const SurfaceProjector projector(plane);
  TriMesh m = squeezed_grid();
  ASSERT_LT(test::min_angle(m), 10.0);
  const int nv = m.num_vertices();
  std::vector<int> data(m.faces.size(), 7);
  BadRegionOptions local; // the band around the slivers, not the whole mesh
  local.whole_mesh_share = 0.0;
  const FeatureBandResult r = remesh_bad_regions(m, projector, local, nullptr, &data);
  EXPECT_GT(r.band_vertices, 0);
  EXPECT_GT(r.splits + r.collapses + r.flips, 0);
  EXPECT_GT(test::min_angle(m), 30.0) << "no bad triangle is left";
  EXPECT_NEAR(m.num_vertices(), nv, 0.1 * nv) << "the density is kept";
  for (const Vec3& p : m.points)
  {
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_GE(p.x(), -1e-12);
    EXPECT_LE(p.x(), 1.0 + 1e-12);
    EXPECT_GE(p.y(), -1e-12);
    EXPECT_LE(p.y(), 1.0 + 1e-12);
  }
  const Topology topo(m);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_TRUE(topo.is_consistently_oriented(m));
  EXPECT_EQ(topo.euler_characteristic(), 1);
  EXPECT_EQ(topo.boundary_loops().size(), 1u);
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    EXPECT_TRUE(topo.is_used(v)) << "vertex " << v;
  }
  EXPECT_EQ(data.size(), m.faces.size()) << "the face data follows the faces";
  EXPECT_TRUE(std::all_of(data.begin(), data.end(), [](int d) { return d == 7; }));
}

TEST(BadRegions, VertexFlagsFollowTheRenumbering)
{
  // The boundary vertices are flagged: without boundary edits they never go, and no boundary
  // edge is split, so after the pass the flagged vertices are the boundary vertices. The flags miss the last vertex (as
  // when a split added it after they were made): it gets 0.
  const TriMesh plane = test::grid(24, 24);
  const SurfaceProjector projector(plane);
  TriMesh m = squeezed_grid();
  const Topology before(m);
  std::vector<char> flags(m.points.size(), 0);
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    flags[v] = before.is_boundary_vertex(v);
  }
  ASSERT_EQ(flags.back(), 1);
  flags.pop_back();
  BadRegionOptions o; // boundary vertices kept, as the flags test needs
  o.band.boundary_edits = false;
  const FeatureBandResult r = remesh_bad_regions(m, projector, o, &flags);
  ASSERT_GT(r.collapses, 0) << "the mesh was renumbered";
  ASSERT_EQ(flags.size(), m.points.size());
  const Topology after(m);
  int boundary_unflagged = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    if (after.is_boundary_vertex(v))
    {
      boundary_unflagged += flags[v] == 0;
    }
    else
    {
      EXPECT_EQ(flags[v], 0) << "interior vertex " << v;
    }
  }
  EXPECT_EQ(boundary_unflagged, 1);
}

TEST(BadRegions, AStripOfBoundaryVerticesIsRemeshedAlongItsRim)
{
  // A 16 x 1 strip of the rectangle [0, 1] x [0, 0.5]: every vertex is on the boundary, the
  // boundary edges along x are 0.0625 long and the triangles have 7 degree corners. Without
  // boundary edits nothing may change; with them the short boundary edges collapse along the
  // rim and the long ones split onto it.
  const TriMesh input = test::grid(24, 12, 1.0, 0.5);
  const SurfaceProjector projector(input);
  const TriMesh strip = test::grid(16, 1, 1.0, 0.5);
  ASSERT_LT(test::min_angle(strip), 8.0);
  TriMesh kept = strip;
  BadRegionOptions off;
  off.band.boundary_edits = false;
  remesh_bad_regions(kept, projector, off);
  EXPECT_LT(test::min_angle(kept), 8.0);
  TriMesh m = strip;
  const FeatureBandResult r = remesh_bad_regions(m, projector);
  EXPECT_GT(r.collapses, 0);
  EXPECT_GT(r.splits, 0);
  EXPECT_GT(test::min_angle(m), 12.0) << "7 before; 13.1 measured";
  const Topology topo(m);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_TRUE(topo.is_consistently_oriented(m));
  EXPECT_EQ(topo.euler_characteristic(), 1);
  EXPECT_EQ(topo.boundary_loops().size(), 1u);
  int corners = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    const double rim = std::min({ p.x(), 1.0 - p.x(), p.y(), 0.5 - p.y() });
    EXPECT_GE(rim, -1e-12);
    if (topo.is_boundary_vertex(v))
    {
      EXPECT_NEAR(rim, 0.0, 1e-12) << "boundary vertex " << v << " on the rim";
    }
    corners += (std::abs(p.x() - 0.5) > 0.5 - 1e-12) && (std::abs(p.y() - 0.25) > 0.25 - 1e-12);
  }
  EXPECT_EQ(corners, 4) << "the rectangle's corners stay";
}

TEST(BadRegions, TheInputGuardKeepsTheTipOfACone)
{
  // The coarse grid on the cone has its centre vertex on the tip and narrow triangles (26
  // degree corners) on the flanks, whose edges next to the tip are 0.177 long. Unguarded, the
  // band's edits take the tip in by 0.15 of the cone's 0.5 (measured; 0.36 with the first
  // version's ratios and targets); the guard refuses every edit that takes an input point
  // farther away than it was and than its tolerance times the local target edge (0.5 by
  // default: 0.073 in, measured; 0.1 here as well: 0).
  const TriMesh input = with_cone(test::grid(48, 48));
  const SurfaceProjector projector(input);
  const Vec3 tip(0.5, 0.5, 0.5);
  const TriMesh coarse = with_cone(test::grid(8, 8));
  ASSERT_NEAR(distance_to(coarse, tip), 0.0, 1e-12);
  ASSERT_LT(test::min_angle(coarse), 30.0);

  TriMesh guarded = coarse;
  const FeatureBandResult g = remesh_bad_regions(guarded, projector);
  EXPECT_GT(g.splits + g.collapses + g.flips, 0);
  EXPECT_LT(distance_to(guarded, tip), 0.5 * 0.177);

  const TriMesh strict = with_guard(coarse, projector, 0.1);
  EXPECT_LT(distance_to(strict, tip), 0.1 * 0.125);

  const TriMesh free = with_guard(coarse, projector, 0.0);
  EXPECT_GT(distance_to(free, tip), distance_to(guarded, tip) + 0.05);
}

TEST(BadRegions, TheBandIsTheWholeMeshWhenTheBadTrianglesAreEverywhere)
{
  // The squeezed row's 16 slivers and the 16 stretched triangles below it (28 degrees) touch
  // 64 of the 128 triangles (50%, measured): over the default share of 20% the band is every
  // vertex; at a share of 0.5 (the rule needs more than the share) or with the rule off it is
  // the vertices within two rings of the bad triangles.
  const TriMesh plane = test::grid(24, 24);
  const SurfaceProjector projector(plane);
  const int nv = squeezed_grid().num_vertices();
  TriMesh whole = squeezed_grid();
  EXPECT_EQ(remesh_bad_regions(whole, projector).band_vertices, nv);
  // Remeshing every vertex moves the good triangles too; the later repairs of the finish take
  // what is left under 30 degrees (measured: 22).
  EXPECT_GT(test::min_angle(whole), 20.0);
  for (const double share : { 0.0, 0.5 })
  {
    TriMesh local = squeezed_grid();
    BadRegionOptions o;
    o.whole_mesh_share = share;
    const int band = remesh_bad_regions(local, projector, o).band_vertices;
    EXPECT_GT(band, 0) << share;
    EXPECT_LT(band, nv - 9) << share;
    EXPECT_GT(test::min_angle(local), 30.0) << share;
  }
}

TEST(BadRegions, OffWithoutIterationsOrBadTriangles)
{
  const TriMesh plane = test::grid(24, 24);
  const SurfaceProjector projector(plane);
  TriMesh m = squeezed_grid();
  const TriMesh before = m;
  BadRegionOptions off;
  off.band.iterations = 0;
  EXPECT_EQ(remesh_bad_regions(m, projector, off).band_vertices, 0);
  EXPECT_EQ(m.points, before.points);
  EXPECT_EQ(m.faces, before.faces);
  TriMesh good = test::grid(8, 8);
  const TriMesh good_before = good;
  remesh_bad_regions(good, projector);
  EXPECT_EQ(good.points, good_before.points) << "a grid of right isosceles triangles (45 deg)";
  EXPECT_EQ(good.faces, good_before.faces);
}

TEST(InputGuard, RefusesAPointLeftBehindAndATriangleTurnedAgainstTheInput)
{
  // The input: the unit square in z = 0, with one input point at its centre. The output: the
  // same square as two triangles, which own that point.
  const TriMesh plane = test::grid(4, 4);
  const ClosestPointQuery input(plane);
  const std::vector<Vec3> points = { Vec3(0.5, 0.5, 0.0) };
  InputGuard guard(points, input);
  TriMesh out;
  out.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) };
  out.faces = { { 0, 1, 2 }, { 0, 2, 3 } };
  guard.assign(out, std::vector<char>(4, 1), 10.0);
  const std::vector<int> old_faces = { 0, 1 };
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
  // The other diagonal: the same square, the point still on it.
  EXPECT_TRUE(guard.keeps(out, old_faces, { { a, b, d }, { b, c, d } }, 0.01));
  // Lifted by 0.2: the point is left 0.2 below, more than it was (0) and than the tolerance.
  const Vec3 up(0, 0, 0.2);
  EXPECT_FALSE(guard.keeps(out, old_faces, { { a + up, b + up, c + up }, { a + up, c + up, d + up } }, 0.1));
  EXPECT_TRUE(guard.keeps(out, old_faces, { { a + up, b + up, c + up }, { a + up, c + up, d + up } }, 0.3));
  // Turned over: the same plane, but facing -z against the input's +z.
  EXPECT_FALSE(guard.keeps(out, old_faces, { { a, c, b }, { a, d, c } }, 0.01));
}
