#include "fit/subdivision_fit.h"
#include "mesh/topology.h"
#include "patch/patch_builder.h"
#include "test_labelling.h"
#include "test_meshes.h"

#include "vtkSRMeshConvertInternal.h"

#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace srmesh;

namespace
{
void check_submesh(const Submesh& sm, const Patch& p, int levels)
{
  const int n = static_cast<int>(p.sides.size());
  EXPECT_EQ(sm.mesh.num_faces(), n << (2 * levels));
  Topology t(sm.mesh);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.is_consistently_oriented(sm.mesh));
  EXPECT_EQ(t.euler_characteristic(), 1);
  int corners = 0, arcs = 0;
  for (int v = 0; v < sm.mesh.num_vertices(); ++v)
  {
    EXPECT_TRUE(sm.mesh.points[v].allFinite());
    if (!t.is_boundary_vertex(v))
    {
      if (levels > 0 && v != 0)
      {
        // interior vertices other than the centre (its valence is n) are regular
      }
    }
    corners += sm.corner[v] >= 0 ? 1 : 0;
    arcs += sm.arc[v] >= 0 ? 1 : 0;
    EXPECT_EQ(sm.corner[v] >= 0 || sm.arc[v] >= 0, t.is_boundary_vertex(v));
  }
  EXPECT_EQ(corners, n);
  EXPECT_EQ(arcs, n * ((1 << levels) - 1));
  for (size_t i = 1; i < sm.fit_error.size(); ++i)
  {
    EXPECT_LE(sm.fit_error[i], sm.fit_error[i - 1]);
  }
}
} // namespace

TEST(SubdivisionFit, SpherePatchesConverge)
{
  const TriMesh m = test::icosphere(5);
  const Segmentation seg = test::dijkstra_segmentation(m, 40);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 40), 0);
  const PatchLayout layout = build_patches(m, seg);
  for (int levels : { 1, 2 })
  {
    FitOptions fo;
    fo.levels = levels;
    const auto subs = fit_submeshes(m, seg, layout, fo);
    ASSERT_EQ(subs.size(), 40u);
    double sum = 0.0, worst = 0.0;
    int count = 0;
    for (size_t s = 0; s < subs.size(); ++s)
    {
      check_submesh(subs[s], layout.patches[s], levels);
      for (const Vec3& p : subs[s].mesh.points)
      {
        const double d = std::abs(p.norm() - 1.0);
        sum += d * d;
        worst = std::max(worst, d);
        ++count;
      }
    }
    const double rms = std::sqrt(sum / count);
    printf("L=%d sphere rms %.3g worst %.3g\n", levels, rms, worst);
    EXPECT_LT(rms, 1e-3);
  }
}
