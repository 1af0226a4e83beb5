#include "mesh/topology.h"
#include "patch/patch_builder.h"
#include "test_labelling.h"
#include "test_meshes.h"

#include "vtkSRMeshConvertInternal.h"

#include <vtkNew.h>
#include <vtkPLYReader.h>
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
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(test::data_path(name).c_str());
  reader->Update();
  return bridge::to_trimesh(reader->GetOutput());
}

struct Stats
{
  int hexagons = 0, min_corners = 1000, max_corners = 0;
};

Stats stats(const PatchLayout& layout)
{
  Stats st;
  std::map<int, int> h0, h1;
  for (const Patch& p : layout.patches)
  {
    ++h0[p.original_corners];
    ++h1[static_cast<int>(p.sides.size())];
  }
  for (auto& kv : h0) printf("orig %d: %d  ", kv.first, kv.second);
  printf("\n");
  for (auto& kv : h1) printf("final %d: %d  ", kv.first, kv.second);
  printf("\n");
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
} // namespace

TEST(PatchBuilder, IcosphereLayout)
{
  const TriMesh m = test::icosphere(4);
  const Segmentation seg = test::dijkstra_segmentation(m, 60);
  ASSERT_EQ(test::count_non_disks(m, seg.label, 60), 0);
  PatchOptions po;
  if (getenv("MR")) po.merge_ratio = atof(getenv("MR"));
  const PatchLayout layout = build_patches(m, seg, po);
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
  PatchOptions po;
  if (getenv("MR")) po.merge_ratio = atof(getenv("MR"));
  const PatchLayout layout = build_patches(m, seg, po);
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
  PatchOptions po;
  if (getenv("MR")) po.merge_ratio = atof(getenv("MR"));
  const PatchLayout layout = build_patches(m, seg, po);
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
