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

namespace
{

/// Distinct random vertices.
std::vector<int> random_sites(int n, int count, std::mt19937_64& rng)
{
  std::vector<int> sites;
  std::vector<char> taken(n, 0);
  while (static_cast<int>(sites.size()) < count)
  {
    const int v = static_cast<int>(rng() % n);
    if (!taken[v])
    {
      taken[v] = 1;
      sites.push_back(v);
    }
  }
  return sites;
}

} // namespace

// Five Lloyd-like rounds on the unit sphere (a third of the sites step to a neighbouring vertex,
// then a few sites are added): the incremental run must give the full run's labels, and
// distances as close to the great-circle distance as the full run's. (They are not identical:
// a kept vertex keeps the value its old neighbours gave it, where a full run, having given some
// of those neighbours to a moved site, falls back to edge updates; the kept value is the more
// accurate one.)
TEST(FastMarching, IncrementalRunMatchesFullRun)
{
  const TriMesh mesh = test::icosphere(5);
  std::mt19937_64 rng(11);
  const Topology topo(mesh);
  const FastMarching solver(mesh, topo);
  const int n = mesh.num_vertices();
  std::vector<int> sites = random_sites(n, 150, rng);
  FastMarchingResult inc = solver.run(sites);
  long disagree = 0, compared = 0;
  for (int round = 0; round < 5; ++round)
  {
    std::vector<int> next = sites;
    std::vector<char> used(n, 0);
    for (int s : sites)
    {
      used[s] = 1;
    }
    int moved = 0;
    for (std::size_t i = 0; i < next.size(); ++i)
    {
      if (rng() % 3 == 0)
      {
        const Face& f = mesh.faces[*topo.vertex_faces_begin(next[i])];
        const int to = f[0] != next[i] ? f[0] : f[1];
        if (!used[to])
        {
          used[next[i]] = 0;
          used[to] = 1;
          next[i] = to;
          ++moved;
        }
      }
    }
    EXPECT_GT(moved, 20);
    if (round == 3)
    {
      for (int k = 0; k < 4; ++k)
      {
        int v = static_cast<int>(rng() % n);
        while (used[v])
        {
          v = (v + 1) % n;
        }
        used[v] = 1;
        next.push_back(v);
      }
    }
    inc = solver.run_incremental(inc, sites, next);
    sites = next;
    const FastMarchingResult full = solver.run(sites);
    std::vector<double> err_inc, err_full;
    for (int v = 0; v < n; ++v)
    {
      ++compared;
      disagree += inc.source[v] != full.source[v] ? 1 : 0;
      const double gi = great_circle(mesh.points[v], mesh.points[sites[inc.source[v]]]);
      const double gf = great_circle(mesh.points[v], mesh.points[sites[full.source[v]]]);
      if (gf > 0.05)
      {
        err_inc.push_back(std::abs(inc.distance[v] - gi) / gi);
        err_full.push_back(std::abs(full.distance[v] - gf) / gf);
      }
    }
    std::sort(err_inc.begin(), err_inc.end());
    std::sort(err_full.begin(), err_full.end());
    const std::size_t p99 = err_inc.size() * 99 / 100;
    EXPECT_LE(err_inc[p99], err_full[p99] + 1e-4) << "round " << round;
    EXPECT_LE(err_inc.back(), err_full.back() + 0.01) << "round " << round;
    for (std::size_t i = 0; i < sites.size(); ++i)
    {
      EXPECT_EQ(inc.source[sites[i]], static_cast<int>(i));
      EXPECT_EQ(inc.distance[sites[i]], 0.0);
    }
  }
  EXPECT_LE(disagree, 0.002 * compared);
}

TEST(FastMarching, IncrementalRunWithoutChangesIsIdentity)
{
  const TriMesh mesh = test::icosphere(3);
  const Topology topo(mesh);
  const FastMarching solver(mesh, topo);
  const std::vector<int> sites = { 0, 17, 300, 511 };
  const FastMarchingResult full = solver.run(sites);
  const FastMarchingResult same = solver.run_incremental(full, sites, sites);
  EXPECT_EQ(same.source, full.source);
  EXPECT_EQ(same.distance, full.distance);
}

TEST(FastMarching, IncrementalRunBadPrevious)
{
  const TriMesh mesh = test::icosahedron();
  const Topology topo(mesh);
  const FastMarching solver(mesh, topo);
  const FastMarchingResult full = solver.run({ 0, 5 });
  try
  {
    solver.run_incremental(full, { 0, 5 }, { 0 });
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(),
      "fast marching: an incremental run cannot remove sources (2 before, 1 now)");
  }
  try
  {
    solver.run_incremental(FastMarchingResult{}, { 0, 5 }, { 0, 6 });
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "fast marching: the previous result has 0 labels for 12 vertices");
  }
}
