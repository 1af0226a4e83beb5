#include "cli.h"
#include "mesh/topology.h"
#include "patch/patch_builder.h"
#include "test_labelling.h"
#include "test_meshes.h"

#include "fit/subdivision_fit.h"
#include "vtkSRLayoutInternal.h"
#include "vtkSRMeshConvertInternal.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace srmesh;

namespace
{
TriMesh read_ply(const std::string& name)
{
  return cli::read_trimesh(test::data_path(name));
}

struct Stats
{
  int hexagons = 0, min_corners = 1000, max_corners = 0;
};

Stats stats(const PatchLayout& layout)
{
  Stats st;
  for (const Patch& p : layout.patches)
  {
    const int n = static_cast<int>(p.sides.size());
    st.hexagons += n == 6 ? 1 : 0;
    st.min_corners = std::min(st.min_corners, n);
    st.max_corners = std::max(st.max_corners, n);
  }
  return st;
}

// Every arc is used by its left patch forwards and its right patch reversed, once each.
void check_conforming(const PatchLayout& layout)
{
  std::vector<int> fwd(layout.arcs.size(), 0), rev(layout.arcs.size(), 0);
  for (size_t s = 0; s < layout.patches.size(); ++s)
  {
    for (const PatchSide& side : layout.patches[s].sides)
    {
      const PatchArc& arc = layout.arcs[side.arc];
      if (side.reversed)
      {
        ++rev[side.arc];
        EXPECT_EQ(arc.right, static_cast<int>(s));
      }
      else
      {
        ++fwd[side.arc];
        EXPECT_EQ(arc.left, static_cast<int>(s));
      }
      EXPECT_GE(arc.polyline.size(), 2u);
    }
  }
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    EXPECT_EQ(fwd[a], 1);
    EXPECT_EQ(rev[a], layout.arcs[a].right >= 0 ? 1 : 0);
  }
}

// The mesh `name` with a geodesic segmentation of `sites` sites as the filters take it: the
// point array SegmentId and the field array SiteVertexId.
vtkSmartPointer<vtkPolyData> segmented_polydata(const std::string& name, int sites)
{
  const TriMesh m = read_ply(name);
  const Segmentation seg = test::dijkstra_segmentation(m, sites);
  auto pd = bridge::to_polydata(m);
  pd->GetPointData()->AddArray(bridge::make_int_array("SegmentId", seg.label));
  pd->GetFieldData()->AddArray(bridge::make_int_array("SiteVertexId", seg.sites));
  return pd;
}
} // namespace

TEST(PatchBuilder, IcosphereLayout)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 60);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 60), 0);
  const PatchLayout layout = build_patches(m, seg);
  ASSERT_EQ(layout.patches.size(), 60u);
  check_conforming(layout);
  const Stats st = stats(layout);
  EXPECT_GE(st.min_corners, 3);
  EXPECT_GE(st.hexagons, 0.85 * 60);
  const TriMesh cm = control_mesh(layout);
  Topology t(cm);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.is_consistently_oriented(cm));
  EXPECT_EQ(t.euler_characteristic(), 2);
  printf("icosphere: %d hexagons of 60, corners %d..%d\n", st.hexagons, st.min_corners, st.max_corners);
}

TEST(PatchBuilder, BunnyLowres)
{
  const TriMesh m = read_ply("bunny_lowres.ply");
  const Segmentation seg = test::dijkstra_segmentation(m, 100);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 100), 0);
  const PatchLayout layout = build_patches(m, seg);
  check_conforming(layout);
  const Stats st = stats(layout);
  EXPECT_GE(st.min_corners, 3);
  EXPECT_GE(st.hexagons, 0.85 * 100);
  printf("bunny: %d hexagons of 100, corners %d..%d\n", st.hexagons, st.min_corners, st.max_corners);
}

TEST(PatchBuilder, OpenCamelheadHasBoundaryCorners)
{
  const TriMesh m = read_ply("camelhead.ply");
  const Segmentation seg = test::dijkstra_segmentation(m, 80);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 80), 0);
  const PatchLayout layout = build_patches(m, seg);
  check_conforming(layout);
  int boundary = 0, boundary_arcs = 0;
  for (const PatchCorner& c : layout.corners)
  {
    boundary += c.kind == CornerKind::Boundary ? 1 : 0;
  }
  for (const PatchArc& a : layout.arcs)
  {
    boundary_arcs += a.right < 0 ? 1 : 0;
  }
  EXPECT_GE(boundary, 2);
  std::set<int> on_boundary;
  for (const PatchArc& a : layout.arcs)
  {
    if (a.right < 0)
    {
      on_boundary.insert(a.corner0);
      on_boundary.insert(a.corner1);
    }
  }
  EXPECT_EQ(static_cast<int>(on_boundary.size()), boundary_arcs)
    << "one boundary loop: as many corners on it as arcs";
  const TriMesh cm = control_mesh(layout);
  Topology t(cm);
  EXPECT_EQ(t.boundary_loops().size(), 1u);
  const Stats st = stats(layout);
  printf("camelhead: %d hexagons of 80, corners %d..%d, %d boundary corners\n", st.hexagons, st.min_corners, st.max_corners, boundary);
}

TEST(PatchBuilder, TorusKeepsGenus)
{
  const TriMesh m = test::torus(60, 30, 2.0, 0.7);
  const Segmentation seg = test::dijkstra_segmentation(m, 50);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 50), 0);
  const PatchLayout layout = build_patches(m, seg);
  check_conforming(layout);
  const TriMesh cm = control_mesh(layout);
  Topology t(cm);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.is_consistently_oriented(cm));
  EXPECT_EQ(t.euler_characteristic(), 0);
  EXPECT_GE(stats(layout).min_corners, 3);
}

TEST(PatchBuilder, MedianIndexAndCornersOnSurface)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 40);
  const PatchLayout layout = build_patches(m, seg);
  int median = 0;
  for (const PatchCorner& c : layout.corners)
  {
    EXPECT_NEAR(c.position.norm(), 1.0, 2e-3) << "corners lie on the input surface";
    EXPECT_GE(c.mesh_face, 0);
    EXPECT_GE(c.segments.size(), c.kind == CornerKind::Median ? 2u : 3u);
    median += c.kind == CornerKind::Median ? 1 : 0;
  }
  EXPECT_GT(median, 0);
  for (const PatchArc& a : layout.arcs)
  {
    EXPECT_EQ(a.polyline.front(), layout.corners[a.corner0].position);
    EXPECT_EQ(a.polyline.back(), layout.corners[a.corner1].position);
  }
}

TEST(PatchBuilder, Errors)
{
  const TriMesh m = test::icosphere(2);
  Segmentation seg = test::dijkstra_segmentation(m, 8);
  PatchOptions po;
  po.target_corners = 2;
  try
  {
    build_patches(m, seg, po);
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "build_patches: target_corners must be in [3, 12]");
  }
  Segmentation one = seg;
  one.sites = { 0 };
  std::fill(one.label.begin(), one.label.end(), 0);
  try
  {
    build_patches(m, one);
    FAIL();
  }
  catch (const InvalidInput& e)
  {
    EXPECT_STREQ(e.what(), "build_patches: at least two segments are needed");
  }
  Segmentation bad = seg;
  bad.label.pop_back();
  EXPECT_THROW(build_patches(m, bad), InvalidInput);
}

TEST(LayoutEncoding, RoundTrip)
{
  const TriMesh m = read_ply("camelhead.ply");
  const Segmentation seg = test::dijkstra_segmentation(m, 40);
  const PatchLayout layout = build_patches(m, seg);
  const PatchLayout back = bridge::layout_from_polydata(bridge::layout_to_polydata(layout));
  ASSERT_EQ(back.corners.size(), layout.corners.size());
  ASSERT_EQ(back.arcs.size(), layout.arcs.size());
  ASSERT_EQ(back.patches.size(), layout.patches.size());
  for (size_t c = 0; c < layout.corners.size(); ++c)
  {
    EXPECT_EQ(back.corners[c].position, layout.corners[c].position);
    EXPECT_EQ(back.corners[c].kind, layout.corners[c].kind);
    EXPECT_EQ(back.corners[c].mesh_face, layout.corners[c].mesh_face);
    EXPECT_EQ(back.corners[c].segments, layout.corners[c].segments);
  }
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    EXPECT_EQ(back.arcs[a].corner0, layout.arcs[a].corner0);
    EXPECT_EQ(back.arcs[a].corner1, layout.arcs[a].corner1);
    EXPECT_EQ(back.arcs[a].left, layout.arcs[a].left);
    EXPECT_EQ(back.arcs[a].right, layout.arcs[a].right);
    EXPECT_EQ(back.arcs[a].polyline, layout.arcs[a].polyline);
  }
  for (size_t s = 0; s < layout.patches.size(); ++s)
  {
    const Patch& p = layout.patches[s];
    const Patch& q = back.patches[s];
    EXPECT_EQ(q.segment, p.segment);
    EXPECT_EQ(q.site_vertex, p.site_vertex);
    EXPECT_EQ(q.center, p.center);
    EXPECT_EQ(q.original_corners, p.original_corners);
    ASSERT_EQ(q.sides.size(), p.sides.size());
    for (size_t i = 0; i < p.sides.size(); ++i)
    {
      EXPECT_EQ(q.sides[i].corner0, p.sides[i].corner0);
      EXPECT_EQ(q.sides[i].corner1, p.sides[i].corner1);
      EXPECT_EQ(q.sides[i].arc, p.sides[i].arc);
      EXPECT_EQ(q.sides[i].reversed, p.sides[i].reversed);
      EXPECT_EQ(q.sides[i].neighbor, p.sides[i].neighbor);
    }
  }

  FitOptions fo;
  fo.levels = 2;
  const auto subs = fit_submeshes(m, seg, layout, fo);
  const auto sback = bridge::submeshes_from_polydata(bridge::submeshes_to_polydata(subs));
  ASSERT_EQ(sback.size(), subs.size());
  for (size_t s = 0; s < subs.size(); ++s)
  {
    EXPECT_EQ(sback[s].segment, subs[s].segment);
    EXPECT_EQ(sback[s].mesh.points, subs[s].mesh.points);
    EXPECT_EQ(sback[s].mesh.faces, subs[s].mesh.faces);
    EXPECT_EQ(sback[s].corner, subs[s].corner);
    EXPECT_EQ(sback[s].arc, subs[s].arc);
    EXPECT_EQ(sback[s].arc_param, subs[s].arc_param);
    EXPECT_EQ(sback[s].fit_error, subs[s].fit_error);
  }
}

// Levels 6 on 450 patches would be about 11 million triangles: refused like the command line's
// memory guard (10 million), before the fit allocates anything.
TEST(Filters, SubdivisionFitRefusesHugeOutputs)
{
  auto pd = segmented_polydata("bunny_lowres.ply", 450);
  vtkNew<vtkSRPatchBuilder> patches;
  patches->SetInputData(pd);
  patches->Update();
  const PatchLayout layout = bridge::layout_from_polydata(patches->GetOutput());
  long long sides = 0;
  for (const Patch& p : layout.patches)
  {
    sides += static_cast<long long>(p.sides.size());
  }
  ASSERT_GT(sides * 4096, 10000000);
  vtkNew<vtkSRSubdivisionFit> fit;
  std::string message;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&message);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) = static_cast<const char*>(call);
  });
  fit->AddObserver(vtkCommand::ErrorEvent, observer);
  fit->SetInputConnection(0, patches->GetOutputPort());
  fit->SetInputData(1, pd);
  fit->SetLevels(100);
  EXPECT_EQ(fit->GetLevels(), 6);
  fit->Update();
  EXPECT_EQ(fit->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(message.find("fit_submeshes: " + std::to_string(sides * 4096) +
              " triangles at this level exceed the limit of 10000000"),
    std::string::npos)
    << message;
}

TEST(Filters, PatchBuilderAndFitPipeline)
{
  auto pd = segmented_polydata("bunny_lowres.ply", 60);
  vtkNew<vtkSRPatchBuilder> patches;
  patches->SetInputData(pd);
  patches->Update();
  vtkPolyData* layout_pd = patches->GetOutput();
  const PatchLayout layout = bridge::layout_from_polydata(layout_pd);
  EXPECT_EQ(layout.patches.size(), 60u);
  EXPECT_TRUE(layout_pd->GetCellData()->GetArray("SegmentId"));
  vtkNew<vtkSRSubdivisionFit> fit;
  fit->SetInputConnection(0, patches->GetOutputPort());
  fit->SetInputData(1, pd);
  fit->SetLevels(1);
  fit->Update();
  const auto subs = bridge::submeshes_from_polydata(fit->GetOutput());
  ASSERT_EQ(subs.size(), 60u);
  for (size_t s = 0; s < subs.size(); ++s)
  {
    EXPECT_EQ(subs[s].mesh.num_faces(), 4 * static_cast<int>(layout.patches[s].sides.size()));
  }
  // Missing arrays: the exact error, and no output.
  const TriMesh m = read_ply("bunny_lowres.ply");
  vtkNew<vtkSRPatchBuilder> bad;
  std::string message;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&message);
  auto capture = [](vtkObject*, unsigned long, void* client, void* call) {
    *static_cast<std::string*>(client) = static_cast<const char*>(call);
  };
  observer->SetCallback(capture);
  bad->AddObserver(vtkCommand::ErrorEvent, observer);
  bad->SetInputData(bridge::to_polydata(m));
  bad->Update();
  EXPECT_EQ(bad->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(message.find("the input has no point array SegmentId (run vtkSRSegmentation first)"),
    std::string::npos)
    << message;
  vtkNew<vtkSRSubdivisionFit> unconnected;
  std::string message2;
  vtkNew<vtkCallbackCommand> observer2;
  observer2->SetClientData(&message2);
  observer2->SetCallback(capture);
  unconnected->AddObserver(vtkCommand::ErrorEvent, observer2);
  unconnected->SetInputConnection(0, patches->GetOutputPort());
  unconnected->SetInputData(1, bridge::to_polydata(m));
  unconnected->Update();
  EXPECT_NE(message2.find("the input has no point array SegmentId"), std::string::npos)
    << message2;
}
