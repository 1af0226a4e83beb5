#include "curvature/curvature.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace srmesh;

namespace
{
double median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
} // namespace

TEST(Curvature, IcosphereRadius2)
{
  const TriMesh m = test::icosphere(5, 2.0);
  const CurvatureResult c = compute_curvature(m);
  std::vector<double> eh, ek;
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    eh.push_back(std::abs(std::abs(c.mean[v]) - 0.5) / 0.5);
    ek.push_back(std::abs(c.gauss[v] - 0.25) / 0.25);
    EXPECT_GT(c.mean[v], 0.0) << "outward sphere has positive H";
  }
  EXPECT_LE(median(eh), 0.03);
  EXPECT_LE(median(ek), 0.03);
}

TEST(Curvature, TorusGrid)
{
  const double R = 2.0, r = 0.5;
  const TriMesh m = test::torus(160, 60, R, r);
  const CurvatureResult c = compute_curvature(m);
  std::vector<double> eh, ek;
  const double kmax = 1.0 / (r * (R - r)); // max |K| at the inner equator... (cos v = -1)
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    const double rho = std::hypot(p.x(), p.y());
    const double cosv = (rho - R) / r;
    const double K = cosv / (r * (R + r * cosv));
    const double H = (R + 2 * r * cosv) / (2 * r * (R + r * cosv));
    eh.push_back(std::abs(std::abs(c.mean[v]) - std::abs(H)) / std::abs(H));
    ek.push_back(std::abs(c.gauss[v] - K) / kmax);
  }
  EXPECT_LE(median(eh), 0.03);
  EXPECT_LE(median(ek), 0.03);
}

TEST(Curvature, FlatGridWithBoundaryIsZero)
{
  const TriMesh m = test::grid(10, 10, 1.0, 1.0, true);
  const CurvatureResult c = compute_curvature(m);
  double total = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    const bool corner = (p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1);
    // Straight boundary and interior: no curvature; the four corners turn by pi/2.
    const double expected = corner ? (3.14159265358979323846 / 2) / c.area[v] : 0.0;
    EXPECT_NEAR(c.gauss[v], expected, 1e-9 * std::max(1.0, expected));
    total += c.area[v];
  }
  EXPECT_NEAR(total, 1.0, 1e-12) << "mixed areas partition the surface";
}

TEST(Curvature, EmptyMeshThrows)
{
  TriMesh m;
  try
  {
    compute_curvature(m);
    FAIL();
  }
  catch (const InvalidInput& e)
  {
    EXPECT_STREQ(e.what(), "the mesh is empty (0 points, 0 triangles)");
  }
}
