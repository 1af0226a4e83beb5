// Comparison peers (apps/peers.h): vertex-count calibration and quality.
#include "quality/quality.h"
#include "vtkSRMeshConvertInternal.h"
#include "peers.h"
#include "test_meshes.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace srmesh;

namespace
{

// Mean triangle quality Q = (6 / sqrt(3)) * inradius / longest edge of `pd` (quality/).
double average_quality(vtkPolyData* pd)
{
  return srmesh::compute_quality(srmesh::bridge::to_trimesh(pd, false)).q_avg;
}

// An icosphere with a smooth bump field: sphere-like but not already uniform.
TriMesh bumpy_sphere()
{
  TriMesh m = test::icosphere(5);
  for (Vec3& p : m.points)
  {
    p *= 1.0 + 0.1 * std::sin(3 * p[0]) * std::cos(2 * p[1]);
    p[2] *= 0.8;
  }
  return m;
}
} // namespace

TEST(Peers, QualityHelperOnEquilateral)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, std::sqrt(3.0) / 2, 0 } };
  m.faces = { { 0, 1, 2 } };
  EXPECT_NEAR(average_quality(bridge::to_polydata(m)), 1.0, 1e-12);
}

TEST(Peers, QemHitsVertexCount)
{
  auto in = bridge::to_polydata(bumpy_sphere()); // 10242 vertices
  for (int target : { 1024, 3000 })
  {
    peers::PeerInfo info;
    auto out = peers::run_qem(in, target, &info);
    EXPECT_NEAR(out->GetNumberOfPoints(), target, 0.05 * target);
    EXPECT_EQ(info.vertices, out->GetNumberOfPoints());
    EXPECT_GE(info.passes, 1);
    EXPECT_LE(info.passes, 8);
    EXPECT_GT(out->GetNumberOfPolys(), 0);
  }
}

TEST(Peers, QemOpenMesh)
{
  auto in = bridge::to_polydata(test::grid(40, 40)); // 1681 vertices, a border
  auto out = peers::run_qem(in, 400);
  EXPECT_NEAR(out->GetNumberOfPoints(), 400, 20);
}

TEST(Peers, QemRejectsBadTargets)
{
  auto in = bridge::to_polydata(test::icosphere(2));
  EXPECT_THROW(peers::run_qem(in, 0), std::invalid_argument);
  EXPECT_THROW(peers::run_qem(in, 100000), std::invalid_argument);
}

TEST(Peers, CgalIsotropic)
{
  if (!peers::cgal_available())
  {
    EXPECT_THROW(peers::run_cgal_isotropic(bridge::to_polydata(test::icosphere(2)), 100), std::runtime_error);
    GTEST_SKIP() << "built without CGAL";
  }
  auto in = bridge::to_polydata(bumpy_sphere());
  const int target = 2000;
  peers::PeerInfo info;
  auto out = peers::run_cgal_isotropic(in, target, 5, &info);
  EXPECT_NEAR(out->GetNumberOfPoints(), target, 0.15 * target);
  EXPECT_EQ(info.vertices, out->GetNumberOfPoints());
  EXPECT_GT(info.parameter, 0.0);
  const double q = average_quality(out);
  EXPECT_GT(q, 0.85);
  // A closed genus-0 surface stays one: V - E + F = 2 means F = 2V - 4.
  EXPECT_EQ(out->GetNumberOfPolys(), 2 * out->GetNumberOfPoints() - 4);
}

TEST(Peers, CgalIsotropicOpenMesh)
{
  if (!peers::cgal_available())
  {
    GTEST_SKIP() << "built without CGAL";
  }
  auto out = peers::run_cgal_isotropic(bridge::to_polydata(test::grid(40, 40)), 400);
  EXPECT_NEAR(out->GetNumberOfPoints(), 400, 60);
  EXPECT_GT(average_quality(out), 0.7) << "protected square border: corner triangles are poor";
}
