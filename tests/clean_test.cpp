#include "clean/clean.h"
#include "vtkSRMeshConvertInternal.h"
#include "mesh/topology.h"
#include "test_meshes.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace srmesh;

namespace
{

TriMesh read_vtk(const std::string& name)
{
  const std::string path = test::data_path(name);
  vtkSmartPointer<vtkPolyData> pd;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  else
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  return bridge::to_trimesh(pd, false);
}

// The invariants every cleaned mesh has.
void expect_clean(const CleanResult& r, const CleanOptions& o = {})
{
  const TriMesh& m = r.mesh;
  ASSERT_GT(m.num_faces(), 0);
  const Topology t(m);
  EXPECT_TRUE(t.is_manifold()) << t.num_nonmanifold_edges() << " non-manifold edges, "
                               << t.num_nonmanifold_vertices() << " non-manifold vertices";
  EXPECT_TRUE(t.is_consistently_oriented(m));
  for (int v = 0; v < m.num_vertices(); ++v)
  {
    EXPECT_TRUE(t.is_used(v)) << "unused vertex " << v;
  }
  const double diag = bounding_box_diagonal(m.points);
  std::set<std::array<int, 3>> seen;
  for (const Face& f : m.faces)
  {
    ASSERT_TRUE(f[0] != f[1] && f[1] != f[2] && f[0] != f[2]);
    const double a2 =
      (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).norm();
    EXPECT_GT(a2, o.area_tolerance * diag * diag);
    std::array<int, 3> s = f;
    std::sort(s.begin(), s.end());
    EXPECT_TRUE(seen.insert(s).second) << "duplicate face";
  }
  ASSERT_EQ(r.vertex_map.size(), m.points.size());
  ASSERT_EQ(r.face_map.size(), m.faces.size());
  int total = 0;
  for (int s : r.component_sizes)
  {
    total += s;
  }
  EXPECT_EQ(total, m.num_faces());
}

CleanOptions keep_all()
{
  CleanOptions o;
  o.min_component_faces = 1;
  return o;
}

} // namespace

TEST(Clean, CleanMeshIsUnchanged)
{
  const TriMesh m = test::icosphere(2);
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.mesh.points, m.points);
  EXPECT_EQ(r.mesh.faces, m.faces);
  EXPECT_EQ(r.welded_vertices + r.unused_vertices_removed + r.degenerate_faces_removed() +
      r.duplicate_faces_removed + r.nonmanifold_edges + r.nonmanifold_vertices +
      r.vertices_added_by_splitting + r.flipped_faces + r.small_components_removed,
    0);
  EXPECT_EQ(r.component_sizes, std::vector<int>{ m.num_faces() });
  expect_clean(r);
}

TEST(Clean, WeldsDuplicatedEdge)
{
  // Two triangles of a square, unwelded along the diagonal (points 2,3 repeat 0,... ).
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  m.faces = { { 0, 1, 2 }, { 3, 4, 5 } };
  const CleanResult r = clean_mesh(m, keep_all());
  EXPECT_EQ(r.welded_vertices, 2);
  EXPECT_EQ(r.mesh.num_vertices(), 4);
  EXPECT_EQ(r.mesh.num_faces(), 2);
  EXPECT_EQ(Topology(r.mesh).num_edges(), 5);
  EXPECT_EQ(r.num_components(), 1);
  expect_clean(r, keep_all());
}

TEST(Clean, WeldTolerance)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 1e-7, 0, 0 }, { 1, 1 + 1e-7, 0 },
    { 0, 1, 0 } };
  m.faces = { { 0, 1, 2 }, { 3, 4, 5 } };
  EXPECT_EQ(clean_mesh(m, keep_all()).welded_vertices, 0);
  CleanOptions o = keep_all();
  o.weld_tolerance = 1e-6;
  const CleanResult r = clean_mesh(m, o);
  EXPECT_EQ(r.welded_vertices, 2);
  EXPECT_EQ(r.mesh.num_vertices(), 4);
  EXPECT_EQ(r.mesh.points[0], Vec3(0, 0, 0)) << "the lowest index keeps its position";
}

TEST(Clean, UnusedVerticesDropped)
{
  TriMesh m = test::icosahedron();
  m.points.insert(m.points.begin() + 0, Vec3(5, 5, 5));
  for (Face& f : m.faces)
  {
    for (int& v : f)
    {
      ++v;
    }
  }
  m.points.push_back(Vec3(-5, 0, 0));
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.unused_vertices_removed, 2);
  EXPECT_EQ(r.mesh.num_vertices(), 12);
  EXPECT_EQ(r.vertex_map[0], 1);
  expect_clean(r);
}

TEST(Clean, ZeroAreaTriangleRemoved)
{
  TriMesh m = test::grid(2, 2);
  const int a = m.num_vertices();
  m.points.push_back({ 3, 0, 0 });
  m.points.push_back({ 4, 0, 0 });
  m.points.push_back({ 5, 0, 0 });
  m.faces.push_back({ a, a + 1, a + 2 }); // collinear
  m.faces.push_back({ 0, 1, 0 });          // repeated corner
  const CleanResult r = clean_mesh(m, keep_all());
  EXPECT_EQ(r.zero_area_faces_removed, 1);
  EXPECT_EQ(r.repeated_index_faces_removed, 1);
  EXPECT_EQ(r.degenerate_faces_removed(), 2);
  EXPECT_EQ(r.unused_vertices_removed, 0);
  EXPECT_EQ(r.mesh.num_faces(), 8);
  EXPECT_EQ(r.mesh.num_vertices(), 9) << "points of removed faces are dropped as well";
  expect_clean(r, keep_all());
}

// Zero area is relative to the triangle's own longest edge, not to the whole mesh's diagonal:
// a unit sphere next to one stray triangle 1e12 away keeps all its triangles (with the old
// |cross| <= 1e-12 diag^2 rule all 320 were "zero area"), and a needle whose height is 1e-13 of
// its length is still removed however small the mesh.
TEST(Clean, ZeroAreaIsRelativeToTheTriangle)
{
  TriMesh m = test::icosphere(2);
  const int faces = m.num_faces();
  const int a = m.num_vertices();
  m.points.push_back({ 1e12, 0, 0 });
  m.points.push_back({ 1e12 + 1, 0, 0 });
  m.points.push_back({ 1e12, 1, 0 });
  m.faces.push_back({ a, a + 1, a + 2 });
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.zero_area_faces_removed, 0);
  EXPECT_EQ(r.small_components_removed, 1);
  EXPECT_EQ(r.mesh.num_faces(), faces);

  TriMesh tiny = test::grid(2, 2);
  for (Vec3& p : tiny.points)
  {
    p *= 1e-30;
  }
  const int b = tiny.num_vertices();
  tiny.points.push_back({ 3e-30, 0, 0 });
  tiny.points.push_back({ 4e-30, 1e-43, 0 });
  tiny.points.push_back({ 5e-30, 0, 0 });
  tiny.faces.push_back({ b, b + 1, b + 2 });
  const CleanResult t = clean_mesh(tiny, keep_all());
  EXPECT_EQ(t.zero_area_faces_removed, 1);
  EXPECT_EQ(t.mesh.num_faces(), 8);
}

TEST(Clean, DuplicatedFaceRemoved)
{
  TriMesh m = test::icosahedron();
  m.faces.push_back(m.faces[3]);
  m.faces.push_back({ m.faces[5][0], m.faces[5][2], m.faces[5][1] }); // reversed copy
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.duplicate_faces_removed, 2);
  EXPECT_EQ(r.mesh.num_faces(), 20);
  EXPECT_EQ(r.face_map.back(), 19) << "the first occurrence is kept";
  EXPECT_EQ(r.flipped_faces, 0);
  expect_clean(r);
}

TEST(Clean, BowTieVertexSplit)
{
  // Two triangles touching at vertex 0 only.
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { -1, 0, 0 }, { -1, -1, 0 } };
  m.faces = { { 0, 1, 2 }, { 0, 3, 4 } };
  EXPECT_EQ(Topology(m).num_nonmanifold_vertices(), 1);
  const CleanResult r = clean_mesh(m, keep_all());
  EXPECT_EQ(r.nonmanifold_vertices, 1);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.vertices_added_by_splitting, 1);
  EXPECT_EQ(r.mesh.num_vertices(), 6);
  EXPECT_EQ(r.vertex_map[5], 0);
  EXPECT_EQ(r.num_components(), 2);
  expect_clean(r, keep_all());
}

TEST(Clean, ThreeFacesOnOneEdgeSplit)
{
  // Three fins on the edge (0,1): two of them are glued, the third becomes a separate sheet.
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0.5 }, { -1, 0.1, 0.5 }, { 0, 1, 0.5 } };
  m.faces = { { 0, 1, 2 }, { 1, 0, 3 }, { 1, 0, 4 } };
  EXPECT_EQ(Topology(m).num_nonmanifold_edges(), 1);
  const CleanResult r = clean_mesh(m, keep_all());
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_EQ(r.vertices_added_by_splitting, 2) << "the edge's two endpoints are copied once";
  EXPECT_EQ(r.mesh.num_faces(), 3);
  EXPECT_EQ(r.mesh.num_vertices(), 7);
  const Topology t(r.mesh);
  for (int e = 0; e < t.num_edges(); ++e)
  {
    EXPECT_LE(t.edge_face_count(e), 2);
  }
  EXPECT_EQ(r.component_sizes, (std::vector<int>{ 2, 1 }));
  expect_clean(r, keep_all());
}

TEST(Clean, TwoCubesSharingAnEdgeBecomeTwoClosedCubes)
{
  const CleanResult r = clean_mesh(read_vtk("cubes_complex_edge.obj"));
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_EQ(r.vertices_added_by_splitting, 2);
  EXPECT_EQ(r.component_sizes, (std::vector<int>{ 12, 12 }));
  const Topology t(r.mesh);
  EXPECT_EQ(t.num_boundary_edges(), 0) << "faces paired by angle: each cube closes";
  EXPECT_EQ(t.euler_characteristic(), 4);
  expect_clean(r);
}

TEST(Clean, TwoCubesSharingAVertex)
{
  const CleanResult r = clean_mesh(read_vtk("cubes_complex_vertex.obj"));
  EXPECT_EQ(r.nonmanifold_vertices, 1);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.vertices_added_by_splitting, 1);
  EXPECT_EQ(r.mesh.num_vertices(), 16);
  EXPECT_EQ(r.component_sizes, (std::vector<int>{ 12, 12 }));
  EXPECT_EQ(Topology(r.mesh).num_boundary_edges(), 0);
  expect_clean(r);
}

TEST(Clean, FlippedFaceReoriented)
{
  TriMesh m = test::icosphere(1);
  std::swap(m.faces[7][0], m.faces[7][1]);
  EXPECT_FALSE(Topology(m).is_consistently_oriented(m));
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.flipped_faces, 1);
  const TriMesh ref = test::icosphere(1);
  for (int f = 0; f < ref.num_faces(); ++f)
  {
    const Face& a = r.mesh.faces[f];
    const Face& b = ref.faces[f];
    const bool rotation = (a == b) || (a == Face{ b[1], b[2], b[0] }) ||
      (a == Face{ b[2], b[0], b[1] });
    EXPECT_TRUE(rotation) << "face " << f << ": the majority orientation wins";
  }
  expect_clean(r);
}

TEST(Clean, MajorityOrientationKept)
{
  // Flip 30 of 80 faces: the 50 others decide.
  const TriMesh ref = test::icosphere(1);
  TriMesh m = ref;
  for (int f = 0; f < 30; ++f)
  {
    std::swap(m.faces[f][1], m.faces[f][2]);
  }
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.flipped_faces, 30);
  for (int f = 30; f < ref.num_faces(); ++f)
  {
    EXPECT_EQ(r.mesh.faces[f], ref.faces[f]);
  }
  EXPECT_TRUE(Topology(r.mesh).is_consistently_oriented(r.mesh));
}

TEST(Clean, OrientOffCutsInconsistentEdges)
{
  TriMesh m = test::icosphere(1);
  std::swap(m.faces[7][0], m.faces[7][1]);
  CleanOptions o = keep_all();
  o.orient = false;
  const CleanResult r = clean_mesh(m, o);
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_EQ(r.edges_cut_for_orientation, 3);
  EXPECT_TRUE(Topology(r.mesh).is_manifold());
  EXPECT_TRUE(Topology(r.mesh).is_consistently_oriented(r.mesh));
}

TEST(Clean, MoebiusStripIsCut)
{
  // A non-orientable strip: 8 quads around a loop, half-twisted.
  TriMesh m;
  const int n = 8;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * M_PI * i / n, h = 0.3;
    const double c = std::cos(t / 2), s = std::sin(t / 2);
    const Vec3 center(2 * std::cos(t), 2 * std::sin(t), 0);
    const Vec3 radial(std::cos(t), std::sin(t), 0);
    m.points.push_back(center + h * (c * radial + s * Vec3(0, 0, 1)));
    m.points.push_back(center - h * (c * radial + s * Vec3(0, 0, 1)));
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = 2 * ((i + 1) % n) + 1;
    if (i == n - 1)
    {
      std::swap(c, d); // the half twist
    }
    m.faces.push_back({ a, b, d });
    m.faces.push_back({ a, d, c });
  }
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.edges_cut_for_orientation, 1);
  EXPECT_EQ(r.num_components(), 1);
  expect_clean(r);
}

TEST(Clean, SmallComponentsDropped)
{
  TriMesh m = test::icosphere(1); // 80 faces
  const int a = m.num_vertices();
  m.points.push_back({ 5, 0, 0 });
  m.points.push_back({ 6, 0, 0 });
  m.points.push_back({ 5, 1, 0 });
  m.faces.push_back({ a, a + 1, a + 2 });
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.small_components_removed, 1);
  EXPECT_EQ(r.small_component_faces_removed, 1);
  EXPECT_EQ(r.component_sizes, std::vector<int>{ 80 });
  EXPECT_EQ(r.mesh.num_vertices(), 42);
  CleanOptions o;
  o.min_component_faces = 1;
  EXPECT_EQ(clean_mesh(m, o).component_sizes, (std::vector<int>{ 80, 1 }));
}

TEST(Clean, LargestComponentAlwaysKept)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  m.faces = { { 0, 1, 2 } };
  const CleanResult r = clean_mesh(m);
  EXPECT_EQ(r.mesh.num_faces(), 1);
  EXPECT_EQ(r.small_components_removed, 0);
}

TEST(Clean, Errors)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 } };
  m.faces = { { 0, 1, 2 }, { 0, 0, 3 }, { 3, 0, 0 } };
  try
  {
    clean_mesh(m);
    FAIL() << "expected InvalidInput";
  }
  catch (const InvalidInput& e)
  {
    EXPECT_STREQ(e.what(),
      "nothing left after cleaning: all 3 triangles are degenerate or duplicated (2 with a "
      "repeated corner, 1 of zero area, 0 duplicated)");
  }
  CleanOptions o;
  o.weld_tolerance = -1;
  try
  {
    clean_mesh(test::icosahedron(), o);
    FAIL() << "expected InvalidParameter";
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(),
      "weld tolerance must be in [0, 0.1] (relative to the bounding-box diagonal), got "
      "-1.000000");
  }
  o = CleanOptions();
  o.min_component_faces = 0;
  EXPECT_THROW(clean_mesh(test::icosahedron(), o), InvalidParameter);
  EXPECT_THROW(clean_mesh(TriMesh()), InvalidInput);
}

// Real dirty meshes (small copies in testing_data/, see testing_data/README.md).
class CleanReal : public ::testing::TestWithParam<const char*>
{
};

TEST_P(CleanReal, ManifoldAfterCleaning)
{
  const TriMesh in = read_vtk(GetParam());
  const CleanResult r = clean_mesh(in);
  expect_clean(r);
  EXPECT_LE(r.mesh.num_faces(), in.num_faces());
}

INSTANTIATE_TEST_SUITE_P(Nasty, CleanReal,
  ::testing::Values("cubes_complex_edge.obj", "cubes_complex_vertex.obj", "degtri_sliding.ply",
    "boeing.ply", "elephant_with_holes.ply", "cow.obj", "truck.obj"));

TEST(CleanReal, DegenerateSliding)
{
  // Two fans meeting a line in different vertices, joined by 4 zero-area triangles: removing
  // them and splitting the 4 crack edges at the corners on them gives one sheet again.
  const CleanResult r = clean_mesh(read_vtk("degtri_sliding.ply"));
  EXPECT_EQ(r.zero_area_faces_removed, 4);
  EXPECT_EQ(r.crack_edges_split, 4);
  EXPECT_EQ(r.mesh.num_faces(), 8);
  EXPECT_EQ(r.mesh.num_vertices(), 8);
  EXPECT_EQ(r.component_sizes, std::vector<int>{ 8 });
  const Topology t(r.mesh);
  EXPECT_EQ(t.boundary_loops().size(), 1u);
  EXPECT_EQ(t.euler_characteristic(), 1);
  expect_clean(r);
}

TEST(CleanReal, CowPinchedVertex)
{
  const CleanResult r = clean_mesh(read_vtk("cow.obj"));
  EXPECT_EQ(r.nonmanifold_vertices, 1);
  EXPECT_EQ(r.vertices_added_by_splitting, 1);
  EXPECT_EQ(r.mesh.num_faces(), 5804);
}

TEST(CleanReal, ElephantCracksWelded)
{
  const CleanResult r = clean_mesh(read_vtk("elephant_with_holes.ply"));
  EXPECT_EQ(r.welded_vertices, 65);
}

// ---- the VTK filter ----------------------------------------------------------------------------
#include "vtkSRClean.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

namespace
{

struct ErrorText
{
  std::string text;
  static void cb(vtkObject*, unsigned long, void* self, void* call)
  {
    static_cast<ErrorText*>(self)->text = static_cast<const char*>(call);
  }
};
} // namespace

TEST(Clean, FilterCountsArraysAndPointData)
{
  // cubes_complex_edge with a point scalar equal to the point id.
  const TriMesh m = read_vtk("cubes_complex_edge.obj");
  auto pd = bridge::to_polydata(m);
  auto ids = vtkSmartPointer<vtkDoubleArray>::New();
  ids->SetName("Id");
  for (int i = 0; i < m.num_vertices(); ++i)
  {
    ids->InsertNextValue(i);
  }
  pd->GetPointData()->AddArray(ids);
  auto f = vtkSmartPointer<vtkSRClean>::New();
  f->SetInputData(pd);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  EXPECT_EQ(f->GetNumberOfNonManifoldEdges(), 1);
  EXPECT_EQ(f->GetNumberOfSplitVertices(), 2);
  EXPECT_EQ(f->GetNumberOfComponents(), 2);
  EXPECT_EQ(f->GetComponentSize(0), 12);
  EXPECT_EQ(f->GetComponentSize(2), -1);
  EXPECT_EQ(f->GetNumberOfInputTriangles(), 24);
  EXPECT_EQ(out->GetNumberOfPoints(), 16);
  EXPECT_EQ(out->GetNumberOfPolys(), 24);
  vtkDataArray* nm = out->GetFieldData()->GetArray("Clean_NonManifold_Edges");
  ASSERT_NE(nm, nullptr);
  EXPECT_EQ(nm->GetTuple1(0), 1.0);
  ASSERT_NE(out->GetFieldData()->GetArray("Clean_Components"), nullptr);
  vtkDataArray* orig = out->GetPointData()->GetArray("Original_Point_Id");
  vtkDataArray* id = out->GetPointData()->GetArray("Id");
  ASSERT_NE(orig, nullptr);
  ASSERT_NE(id, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(id->GetTuple1(i), orig->GetTuple1(i)) << "point data follow the copies";
  }
  ASSERT_NE(out->GetCellData()->GetArray("Original_Triangle_Id"), nullptr);
}

TEST(Clean, FilterErrorReturnsNothing)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  m.faces = { { 0, 1, 2 } };
  auto f = vtkSmartPointer<vtkSRClean>::New();
  f->SetInputData(bridge::to_polydata(m));
  ErrorText err;
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(&ErrorText::cb);
  cb->SetClientData(&err);
  f->AddObserver(vtkCommand::ErrorEvent, cb);
  f->Update();
  EXPECT_NE(err.text.find("nothing left after cleaning: all 1 triangles are degenerate or "
                          "duplicated (0 with a repeated corner, 1 of zero area, 0 duplicated)"),
    std::string::npos)
    << err.text;
  EXPECT_EQ(f->GetOutput()->GetNumberOfPolys(), 0);
}

// Randomised abuse: faces deleted, duplicated (either orientation) and flipped, vertices
// duplicated, random fins (non-manifold edges), zero-area and repeated-corner triangles, bow
// ties. Every run must give a manifold, oriented, clean mesh or the documented error.
TEST(Clean, RandomisedDirtyMeshes)
{
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 60; ++trial)
  {
    TriMesh m = trial % 2 ? test::icosphere(2) : test::torus(16, 8, 2.0, 0.6);
    auto uni = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
    const int nf0 = m.num_faces(), nv0 = m.num_vertices();
    for (int i = 0; i < 1 + uni(12); ++i) // delete faces
      m.faces.erase(m.faces.begin() + uni(m.num_faces()));
    for (int i = 0; i < uni(10); ++i) // duplicate faces
    {
      Face f = m.faces[uni(m.num_faces())];
      if (uni(2))
        std::swap(f[1], f[2]);
      m.faces.push_back(f);
    }
    for (int i = 0; i < uni(10); ++i) // flip faces
    {
      Face& f = m.faces[uni(m.num_faces())];
      std::swap(f[0], f[1]);
    }
    for (int i = 0; i < uni(20); ++i) // duplicate a vertex position, rewire one corner to it
    {
      const int v = uni(nv0);
      m.points.push_back(m.points[v]);
      for (Face& f : m.faces)
      {
        if (f[0] == v && uni(3) == 0)
          f[0] = m.num_vertices() - 1;
      }
    }
    for (int i = 0; i < uni(6); ++i) // fins on existing edges
    {
      const Face f = m.faces[uni(m.num_faces())];
      m.points.push_back(m.points[f[2]] * 1.5 + Vec3(0.01 * uni(7), 0.0, 0.0));
      m.faces.push_back({ f[0], f[1], m.num_vertices() - 1 });
    }
    for (int i = 0; i < uni(4); ++i) // random triangles between existing vertices
      m.faces.push_back({ uni(nv0), uni(nv0), uni(nv0) });
    for (int i = 0; i < uni(4); ++i) // zero-area slivers on an edge
    {
      const Face f = m.faces[uni(m.num_faces())];
      m.points.push_back(0.5 * (m.points[f[0]] + m.points[f[1]]));
      m.faces.push_back({ f[0], m.num_vertices() - 1, f[1] });
    }
    (void)nf0;
    CleanOptions o;
    o.min_component_faces = 1 + uni(12);
    o.orient = trial % 5 != 0;
    o.weld_tolerance = trial % 7 == 0 ? 1e-3 : 0.0;
    o.area_tolerance = trial % 11 == 0 ? 0.0 : 1e-12;
    CleanResult r;
    try
    {
      r = clean_mesh(m, o);
    }
    catch (const InvalidInput& e)
    {
      EXPECT_NE(std::string(e.what()).find("nothing left after cleaning"), std::string::npos);
      continue;
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Topology t(r.mesh);
    EXPECT_TRUE(t.is_manifold());
    if (o.orient)
    {
      expect_clean(r, o);
    }
    EXPECT_TRUE(t.is_consistently_oriented(r.mesh));
  }
}
