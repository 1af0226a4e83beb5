// Fast marching (Kimmel & Sethian 1998): distances against analytic geodesics.
#include "geodesic/fast_marching.h"
#include "mesh/topology.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace srmesh;

namespace
{

double median(std::vector<double> x)
{
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

double great_circle(const Vec3& a, const Vec3& b)
{
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

} // namespace

TEST(FastMarching, PlaneDistanceIsEuclidean)
{
  for (bool alternate : { false, true })
  {
    const TriMesh mesh = test::grid(40, 40, 1.0, 1.0, alternate);
    const int source = 20 * 41 + 20; // the centre vertex
    const FastMarchingResult r = fast_marching(mesh, { source });
    double worst = 0.0;
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      const double exact = (mesh.points[v] - mesh.points[source]).norm();
      if (exact > 0.0)
      {
        worst = std::max(worst, std::abs(r.distance[v] - exact) / exact);
      }
      EXPECT_EQ(r.source[v], 0);
    }
    EXPECT_LT(worst, 0.01) << "alternate " << alternate;
  }
}

TEST(FastMarching, JitteredPlaneWithObtuseTrianglesIsEuclidean)
{
  // Jittered grid: many obtuse angles, which the unfolding splits.
  TriMesh mesh = test::grid(40, 40, 1.0, 1.0, false);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const double h = 1.0 / 40;
  for (int j = 1; j < 40; ++j)
  {
    for (int i = 1; i < 40; ++i)
    {
      mesh.points[j * 41 + i] += Vec3(u(rng) * h, u(rng) * h, 0.0);
    }
  }
  const Topology topo(mesh);
  const FastMarching solver(mesh, topo);
  EXPECT_GT(solver.num_split_corners(), 100);
  const int source = 20 * 41 + 20;
  const FastMarchingResult r = solver.run({ source });
  std::vector<double> err;
  double worst = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    const double exact = (mesh.points[v] - mesh.points[source]).norm();
    if (exact > 3 * h)
    {
      err.push_back(std::abs(r.distance[v] - exact) / exact);
      worst = std::max(worst, err.back());
    }
  }
  EXPECT_LT(median(err), 0.005);
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() * 99 / 100], 0.01);
  EXPECT_LT(worst, 0.02);
}

TEST(FastMarching, SphereMatchesGreatCircle)
{
  const TriMesh mesh = test::icosphere(5);
  const FastMarchingResult r = fast_marching(mesh, { 0 });
  std::vector<double> err;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    const double exact = great_circle(mesh.points[v], mesh.points[0]);
    if (exact > 0.1)
    {
      err.push_back(std::abs(r.distance[v] - exact) / exact);
    }
  }
  EXPECT_LT(median(err), 0.02);
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() * 95 / 100], 0.02);
}

TEST(FastMarching, MultiSourceLabelsAreNearestSites)
{
  const TriMesh mesh = test::icosphere(5);
  std::mt19937_64 rng(3);
  std::vector<int> sites;
  std::vector<char> taken(mesh.num_vertices(), 0);
  while (sites.size() < 100)
  {
    const int v = static_cast<int>(rng() % mesh.num_vertices());
    if (!taken[v])
    {
      taken[v] = 1;
      sites.push_back(v);
    }
  }
  const FastMarchingResult r = fast_marching(mesh, sites);
  int wrong = 0;
  std::vector<double> err;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    int best = -1;
    double best_d = 1e9;
    for (int i = 0; i < 100; ++i)
    {
      const double d = great_circle(mesh.points[v], mesh.points[sites[i]]);
      if (d < best_d)
      {
        best_d = d;
        best = i;
      }
    }
    wrong += best != r.source[v] ? 1 : 0;
    const double own = great_circle(mesh.points[v], mesh.points[sites[r.source[v]]]);
    if (own > 0.05)
    {
      err.push_back(std::abs(r.distance[v] - own) / own);
    }
  }
  EXPECT_LE(wrong, 0.03 * mesh.num_vertices());
  EXPECT_LT(median(err), 0.02);
  for (int i = 0; i < 100; ++i)
  {
    EXPECT_EQ(r.source[sites[i]], i);
    EXPECT_EQ(r.distance[sites[i]], 0.0);
  }
}

TEST(FastMarching, UnreachableComponentStaysInfinite)
{
  TriMesh mesh = test::icosahedron();
  const TriMesh other = test::icosahedron();
  const int offset = mesh.num_vertices();
  for (const Vec3& p : other.points)
  {
    mesh.points.push_back(p + Vec3(5, 0, 0));
  }
  for (const Face& f : other.faces)
  {
    mesh.faces.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  const FastMarchingResult r = fast_marching(mesh, { 0 });
  EXPECT_TRUE(std::isfinite(r.distance[5]));
  EXPECT_FALSE(std::isfinite(r.distance[offset]));
  EXPECT_EQ(r.source[offset], -1);
}

TEST(FastMarching, BadSources)
{
  const TriMesh mesh = test::icosahedron();
  try
  {
    fast_marching(mesh, { 0, 0 });
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "fast marching: vertex 0 is given twice as a source");
  }
  try
  {
    fast_marching(mesh, { 12 });
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "fast marching: source 0 (vertex 12) is not a used vertex of the mesh");
  }
}
