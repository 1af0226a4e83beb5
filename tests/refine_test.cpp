// refine_without_moving: long edges split at midpoints, planar Delaunay flips, surface kept.
#include "mesh/closest_point.h"
#include "mesh/refine.h"
#include "mesh/topology.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace srmesh;

namespace
{

double area(const TriMesh& m)
{
  double a = 0.0;
  for (const Face& f : m.faces)
  {
    a += 0.5 * (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).norm();
  }
  return a;
}

double longest_edge(const TriMesh& m)
{
  double l = 0.0;
  for (const Face& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      l = std::max(l, (m.points[f[k]] - m.points[f[(k + 1) % 3]]).norm());
    }
  }
  return l;
}

double smallest_angle_deg(const TriMesh& m)
{
  double best = 180.0;
  for (const Face& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 u = (m.points[f[(k + 1) % 3]] - m.points[f[k]]).normalized();
      const Vec3 v = (m.points[f[(k + 2) % 3]] - m.points[f[k]]).normalized();
      best = std::min(best, std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / M_PI);
    }
  }
  return best;
}

// A planar fan of `n` long thin triangles from the origin to points along x = 1 (a CAD-style
// triangulation of the triangle (0,0) (1,0) (1,1)).
TriMesh thin_fan(int n)
{
  TriMesh m;
  m.points.push_back(Vec3(0, 0, 0));
  for (int i = 0; i <= n; ++i)
  {
    m.points.push_back(Vec3(1, double(i) / n, 0));
  }
  for (int i = 0; i < n; ++i)
  {
    m.faces.push_back({ 0, i + 1, i + 2 });
  }
  return m;
}

} // namespace

TEST(Refine, ShortEdgesLeaveTheMeshAsItIs)
{
  const TriMesh grid = test::grid(4, 4);
  RefineOptions o;
  o.max_edge = 0.5;
  const RefinedMesh r = refine_without_moving(grid, o);
  EXPECT_EQ(r.splits, 0);
  EXPECT_EQ(r.flips, 0);
  EXPECT_EQ(r.mesh.points, grid.points);
  EXPECT_EQ(r.mesh.faces, grid.faces);
}

TEST(Refine, SplitsEveryLongEdgeAndKeepsTheSquare)
{
  const TriMesh square = test::grid(1, 1);
  RefineOptions o;
  o.max_edge = 0.2;
  const RefinedMesh r = refine_without_moving(square, o);
  EXPECT_LE(longest_edge(r.mesh), 0.2);
  EXPECT_NEAR(area(r.mesh), 1.0, 1e-12);
  for (std::size_t v = 0; v < square.points.size(); ++v)
  {
    EXPECT_EQ(r.mesh.points[v], square.points[v]); // input points first, unmoved
  }
  for (const Vec3& p : r.mesh.points)
  {
    EXPECT_EQ(p.z(), 0.0);
  }
  for (const Face& f : r.mesh.faces)
  {
    const Vec3 n = (r.mesh.points[f[1]] - r.mesh.points[f[0]])
                     .cross(r.mesh.points[f[2]] - r.mesh.points[f[0]]);
    EXPECT_GT(n.z(), 0.0); // orientation kept
  }
  const Topology topo(r.mesh);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_EQ(topo.euler_characteristic(), 1);
  EXPECT_EQ(topo.boundary_loops().size(), 1u);
  EXPECT_EQ(r.parents.size(), r.mesh.points.size() - square.points.size());
}

TEST(Refine, PlanarFlipsRemoveTheSliversOfAFan)
{
  const TriMesh fan = thin_fan(20);
  ASSERT_LT(smallest_angle_deg(fan), 3.0);
  RefineOptions o;
  o.max_edge = 0.1;
  const RefinedMesh r = refine_without_moving(fan, o);
  EXPECT_GT(r.flips, 0);
  EXPECT_LE(longest_edge(r.mesh), 0.1);
  EXPECT_NEAR(area(r.mesh), 0.5, 1e-12);
  // Planar and flipped to the end: every interior edge is locally Delaunay (its two opposite
  // angles sum to at most pi).
  const Topology topo(r.mesh);
  const auto angle = [&](int apex, int x, int y) {
    const Vec3 u = (r.mesh.points[x] - r.mesh.points[apex]).normalized();
    const Vec3 v = (r.mesh.points[y] - r.mesh.points[apex]).normalized();
    return std::acos(std::clamp(u.dot(v), -1.0, 1.0));
  };
  int interior = 0;
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    if (topo.edge_face_count(e) != 2)
    {
      continue;
    }
    const auto [a, b] = topo.edge_vertices(e);
    double sum = 0.0;
    for (const int f : topo.edge_faces(e))
    {
      for (const int c : r.mesh.faces[f])
      {
        if (c != a && c != b)
        {
          sum += angle(c, a, b);
        }
      }
    }
    EXPECT_LE(sum, M_PI + 1e-9);
    ++interior;
  }
  EXPECT_GT(interior, 20);
}

TEST(Refine, CreasesAreKept)
{
  // The icosahedron's edges are creases of 41.8 degrees: flips happen only inside its faces,
  // so every refined triangle lies in one of them (its centroid on the surface) and the
  // surface is the same.
  const TriMesh ico = test::icosahedron();
  RefineOptions o;
  o.max_edge = 0.3;
  const RefinedMesh r = refine_without_moving(ico, o);
  EXPECT_GT(r.splits, 0);
  EXPECT_NEAR(area(r.mesh), area(ico), 1e-12);
  const ClosestPointQuery query(ico);
  for (const Face& f : r.mesh.faces)
  {
    const Vec3 c = (r.mesh.points[f[0]] + r.mesh.points[f[1]] + r.mesh.points[f[2]]) / 3.0;
    EXPECT_LT(query.closest(c).distance2, 1e-24);
  }
  const Topology topo(r.mesh);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_TRUE(topo.is_consistently_oriented(r.mesh));
  EXPECT_EQ(topo.euler_characteristic(), 2);
}

TEST(Refine, CurvedSliversAreNotFlipped)
{
  // A curved strip of two triangles whose diagonal is a crease of the (non-planar) quad: a
  // flip would move the surface by far more than the flatness tolerance.
  TriMesh quad;
  quad.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.5), Vec3(0, 1, 0) };
  quad.faces = { { 0, 1, 3 }, { 1, 2, 3 } };
  RefineOptions o;
  o.max_edge = 10.0; // nothing to split: returned as it is
  EXPECT_EQ(refine_without_moving(quad, o).mesh.faces, quad.faces);
  o.max_edge = 0.5;
  const RefinedMesh r = refine_without_moving(quad, o);
  EXPECT_NEAR(area(r.mesh), area(quad), 1e-12);
  const ClosestPointQuery query(quad);
  for (const Face& f : r.mesh.faces)
  {
    const Vec3 c = (r.mesh.points[f[0]] + r.mesh.points[f[1]] + r.mesh.points[f[2]]) / 3.0;
    EXPECT_LT(query.closest(c).distance2, 1e-24);
  }
}

TEST(Refine, InterpolatesValuesToMidpoints)
{
  const TriMesh square = test::grid(1, 1);
  RefineOptions o;
  o.max_edge = 0.8;
  const RefinedMesh r = refine_without_moving(square, o);
  std::vector<double> x;
  for (const Vec3& p : square.points)
  {
    x.push_back(p.x());
  }
  const std::vector<double> y = interpolate_to_refined(r, x);
  ASSERT_EQ(y.size(), r.mesh.points.size());
  for (std::size_t v = 0; v < y.size(); ++v)
  {
    EXPECT_NEAR(y[v], r.mesh.points[v].x(), 1e-15); // x is linear: interpolation is exact
  }
}

TEST(Refine, RefusesAZeroEdgeAndStopsAtThePointBudget)
{
  const TriMesh square = test::grid(1, 1);
  RefineOptions o;
  EXPECT_THROW(refine_without_moving(square, o), InvalidParameter);
  o.max_edge = 1e-4;
  o.max_points = 1000;
  const RefinedMesh r = refine_without_moving(square, o);
  EXPECT_TRUE(r.budget_spent);
  EXPECT_EQ(r.mesh.num_vertices(), 1000);
  EXPECT_NEAR(area(r.mesh), 1.0, 1e-12);
}
