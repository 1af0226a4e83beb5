#include "fit/subdivision_fit.h"
#include "mesh/topology.h"
#include "mesh/closest_point.h"
#include "patch/patch_builder.h"
#include "segment/segmentation.h"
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
#include <map>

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

TEST(SubdivisionFit, OpenSubdivLoopMatchesVtkLoop)
{
  const TriMesh ico = test::icosahedron(1.0);
  for (int levels : { 1, 2 })
  {
    const TriMesh osd = loop_refine(ico, levels);
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetInputData(bridge::to_polydata(ico));
    loop->SetNumberOfSubdivisions(levels);
    loop->Update();
    vtkPolyData* out = loop->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), osd.num_vertices());
    ASSERT_EQ(out->GetNumberOfCells(), osd.num_faces());
    EXPECT_EQ(osd.num_faces(), 20 << (2 * levels));
    // Same refined positions (vertex order differs: compare as point sets).
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      double best = 1e300;
      for (const Vec3& q : osd.points)
      {
        best = std::min(best, (q - Vec3(p[0], p[1], p[2])).norm());
      }
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 1e-6) << "levels " << levels;
  }
}

TEST(SubdivisionFit, InteriorValenceIsSix)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 30);
  const PatchLayout layout = build_patches(m, seg);
  FitOptions fo;
  fo.levels = 2;
  const auto subs = fit_submeshes(m, seg, layout, fo);
  for (size_t s = 0; s < subs.size(); ++s)
  {
    const Submesh& sm = subs[s];
    Topology t(sm.mesh);
    const int n = static_cast<int>(layout.patches[s].sides.size());
    int centre = 0;
    for (int v = 0; v < sm.mesh.num_vertices(); ++v)
    {
      if (t.is_boundary_vertex(v))
      {
        continue;
      }
      if (t.valence(v) != 6)
      {
        EXPECT_EQ(t.valence(v), n) << "only the patch centre is extraordinary";
        ++centre;
      }
    }
    EXPECT_LE(centre, 1);
  }
}

TEST(SubdivisionFit, NeighboursShareBoundaryVertices)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 30);
  const PatchLayout layout = build_patches(m, seg);
  FitOptions fo;
  fo.levels = 2;
  const auto subs = fit_submeshes(m, seg, layout, fo);
  // (arc, param) -> position, from every submesh: both patches of an arc agree exactly.
  std::map<std::pair<int, int>, Vec3> seen;
  int matched = 0;
  for (const Submesh& sm : subs)
  {
    for (int v = 0; v < sm.mesh.num_vertices(); ++v)
    {
      if (sm.arc[v] < 0)
      {
        continue;
      }
      EXPECT_GE(sm.arc_param[v], 1);
      EXPECT_LE(sm.arc_param[v], 3);
      const auto key = std::make_pair(sm.arc[v], sm.arc_param[v]);
      auto it = seen.find(key);
      if (it == seen.end())
      {
        seen[key] = sm.mesh.points[v];
      }
      else
      {
        EXPECT_EQ((it->second - sm.mesh.points[v]).norm(), 0.0);
        ++matched;
      }
    }
    for (int v = 0; v < sm.mesh.num_vertices(); ++v)
    {
      if (sm.corner[v] >= 0)
      {
        EXPECT_EQ((sm.mesh.points[v] - layout.corners[sm.corner[v]].position).norm(), 0.0);
      }
    }
  }
  EXPECT_EQ(matched, static_cast<int>(seen.size())) << "closed mesh: every arc has two patches";
}

TEST(SubdivisionFit, ThreadsDoNotChangeTheResult)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 30);
  const PatchLayout layout = build_patches(m, seg);
  FitOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = fit_submeshes(m, seg, layout, one);
  const auto b = fit_submeshes(m, seg, layout, two);
  ASSERT_EQ(a.size(), b.size());
  for (size_t s = 0; s < a.size(); ++s)
  {
    ASSERT_EQ(a[s].mesh.points.size(), b[s].mesh.points.size());
    for (size_t v = 0; v < a[s].mesh.points.size(); ++v)
    {
      EXPECT_EQ(a[s].mesh.points[v], b[s].mesh.points[v]);
    }
    EXPECT_EQ(a[s].fit_error, b[s].fit_error);
  }
}

TEST(SubdivisionFit, DegenerateThreeCornerPatch)
{
  // One patch of a flat grid with three nearly collinear corners.
  const TriMesh m = test::grid(20, 20);
  Segmentation seg;
  seg.label.assign(m.points.size(), 0);
  seg.sites = { 10 * 21 + 10 };
  PatchLayout layout;
  const Vec3 c[3] = { Vec3(0.1, 0.5, 0), Vec3(0.9, 0.5, 0), Vec3(0.5, 0.5005, 0) };
  for (int i = 0; i < 3; ++i)
  {
    PatchCorner k;
    k.position = c[i];
    k.kind = CornerKind::Boundary;
    k.segments = { 0 };
    layout.corners.push_back(k);
  }
  Patch p;
  p.segment = 0;
  p.site_vertex = seg.sites[0];
  p.center = Vec3(0.5, 0.5002, 0);
  for (int i = 0; i < 3; ++i)
  {
    PatchArc arc;
    arc.corner0 = i;
    arc.corner1 = (i + 1) % 3;
    arc.left = 0;
    arc.right = -1;
    for (int k = 0; k <= 4; ++k)
    {
      arc.polyline.push_back(c[i] + (c[(i + 1) % 3] - c[i]) * (k / 4.0));
    }
    layout.arcs.push_back(arc);
    PatchSide side;
    side.corner0 = i;
    side.corner1 = (i + 1) % 3;
    side.arc = i;
    p.sides.push_back(side);
  }
  layout.patches.push_back(p);
  for (int levels : { 0, 1, 3 })
  {
    FitOptions fo;
    fo.levels = levels;
    const auto subs = fit_submeshes(m, seg, layout, fo);
    ASSERT_EQ(subs.size(), 1u);
    check_submesh(subs[0], p, levels);
    for (const Vec3& q : subs[0].mesh.points)
    {
      EXPECT_NEAR(q.z(), 0.0, 1e-9);
    }
  }
}

TEST(SubdivisionFit, BadParameters)
{
  const TriMesh m = test::icosphere(2);
  const Segmentation seg = test::dijkstra_segmentation(m, 8);
  const PatchLayout layout = build_patches(m, seg);
  FitOptions fo;
  fo.levels = 7;
  try
  {
    fit_submeshes(m, seg, layout, fo);
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "fit_submeshes: levels must be in [0, 6]");
  }
  fo.levels = 6;
  fo.max_triangles = 1000;
  EXPECT_THROW(fit_submeshes(m, seg, layout, fo), InvalidParameter);
}

TEST(SubdivisionFit, OnTheCvtSegmentation)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(test::data_path("bunny_lowres.ply").c_str());
  reader->Update();
  const TriMesh m = bridge::to_trimesh(reader->GetOutput());
  SegmentationOptions so;
  so.sites = 120;
  const Segmentation seg = segment_mesh(m, so);
  const PatchLayout layout = build_patches(m, seg);
  int hexagons = 0;
  for (const Patch& p : layout.patches)
  {
    hexagons += p.sides.size() == 6 ? 1 : 0;
    EXPECT_GE(p.sides.size(), 3u);
  }
  EXPECT_GE(hexagons, 0.85 * layout.patches.size());
  FitOptions fo;
  fo.levels = 1;
  const auto subs = fit_submeshes(m, seg, layout, fo);
  const double diag = bounding_box_diagonal(m.points);
  ClosestPointQuery q(m);
  double sum = 0.0;
  int count = 0;
  for (size_t s = 0; s < subs.size(); ++s)
  {
    check_submesh(subs[s], layout.patches[s], 1);
    for (const Vec3& p : subs[s].mesh.points)
    {
      sum += q.closest(p).distance2;
      ++count;
    }
  }
  EXPECT_LT(std::sqrt(sum / count) / diag, 0.005);
}
