// Stage 2: CVT segmentation. Invariants on procedural and real meshes, Lloyd energy,
// determinism, curvature adaptation, parameter errors, and the VTK filter's arrays.
#include "segment/segmentation.h"

#include "curvature/curvature.h"
#include "mesh/topology.h"
#include "patch/patch_builder.h"
#include "test_meshes.h"
#include "vtkSRMeshConvertInternal.h"
#include "vtkSRSegmentation.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>

using namespace srmesh;

namespace
{

TriMesh load(const std::string& name)
{
  const std::string path = test::data_path(name);
  vtkSmartPointer<vtkPolyData> pd;
  if (name.size() > 4 && name.substr(name.size() - 4) == ".obj")
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  else
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd = r->GetOutput();
  }
  return bridge::to_trimesh(pd);
}

/// Checks every documented invariant of a segmentation of `mesh`.
void expect_invariants(const TriMesh& mesh, const Segmentation& s, const std::string& what)
{
  const Topology topo(mesh);
  const int m = static_cast<int>(s.sites.size());
  ASSERT_EQ(static_cast<int>(s.label.size()), mesh.num_vertices()) << what;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (topo.is_used(v))
    {
      ASSERT_GE(s.label[v], 0) << what;
      ASSERT_LT(s.label[v], m) << what;
      ASSERT_TRUE(std::isfinite(s.distance[v])) << what;
    }
    else
    {
      EXPECT_EQ(s.label[v], -1) << what;
    }
  }
  std::set<int> distinct(s.sites.begin(), s.sites.end());
  EXPECT_EQ(static_cast<int>(distinct.size()), m) << what;
  for (int i = 0; i < m; ++i)
  {
    EXPECT_EQ(s.label[s.sites[i]], i) << what;
    EXPECT_EQ(s.distance[s.sites[i]], 0.0) << what;
  }
  // Disk property, computed here independently: union-find connectivity and V - E + F.
  std::vector<int> parent(mesh.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x)
  { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  std::vector<int> V(m, 0), E(m, 0), F(m, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (s.label[v] >= 0)
    {
      ++V[s.label[v]];
    }
  }
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    if (s.label[ev[0]] == s.label[ev[1]])
    {
      ++E[s.label[ev[0]]];
      parent[find(ev[0])] = find(ev[1]);
    }
  }
  for (const Face& f : mesh.faces)
  {
    if (s.label[f[0]] == s.label[f[1]] && s.label[f[1]] == s.label[f[2]])
    {
      ++F[s.label[f[0]]];
    }
  }
  std::vector<int> pieces(m, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (s.label[v] >= 0 && find(v) == v)
    {
      ++pieces[s.label[v]];
    }
  }
  int bad = 0;
  for (int i = 0; i < m; ++i)
  {
    bad += (pieces[i] != 1 || V[i] - E[i] + F[i] != 1) ? 1 : 0;
  }
  EXPECT_EQ(bad, 0) << what << ": segments that are not connected disks";
  // Face and vertex types.
  ASSERT_EQ(static_cast<int>(s.face_type.size()), mesh.num_faces());
  std::vector<int> vt(mesh.num_vertices(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    const Face& t = mesh.faces[f];
    const std::set<int> l = { s.label[t[0]], s.label[t[1]], s.label[t[2]] };
    ASSERT_EQ(s.face_type[f], static_cast<int>(l.size())) << what;
    for (int v : t)
    {
      if (l.size() == 3)
      {
        vt[v] = 2;
      }
      else if (l.size() == 2)
      {
        vt[v] = std::max(vt[v], 1);
      }
    }
  }
  // A corner of any type-3 face is type 2 even if it is also on a type-2 face.
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    if (s.face_type[f] == 3)
    {
      for (int v : mesh.faces[f])
      {
        vt[v] = 2;
      }
    }
  }
  EXPECT_EQ(vt, s.vertex_type) << what;
  for (std::size_t i = 1; i < s.lloyd_energy.size(); ++i)
  {
    EXPECT_LE(s.lloyd_energy[i], s.lloyd_energy[i - 1]) << what << " iteration " << i;
  }
}

/// Fraction of segments whose type-I faces form one edge-connected manifold disk with one
/// boundary loop that covers every vertex of the segment (stricter than the invariant).
double strict_disk_fraction(const TriMesh& mesh, const Segmentation& s)
{
  const int m = static_cast<int>(s.sites.size());
  std::vector<std::vector<Face>> faces(m);
  std::vector<int> nv(m, 0);
  for (const Face& f : mesh.faces)
  {
    if (s.label[f[0]] == s.label[f[1]] && s.label[f[1]] == s.label[f[2]])
    {
      faces[s.label[f[0]]].push_back(f);
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (s.label[v] >= 0)
    {
      ++nv[s.label[v]];
    }
  }
  int strict = 0;
  for (int i = 0; i < m; ++i)
  {
    if (faces[i].empty())
    {
      continue;
    }
    std::map<int, int> remap;
    TriMesh sub;
    for (Face f : faces[i])
    {
      for (int& v : f)
      {
        auto it = remap.emplace(v, static_cast<int>(sub.points.size())).first;
        if (it->second == static_cast<int>(sub.points.size()))
        {
          sub.points.push_back(mesh.points[v]);
        }
        v = it->second;
      }
      sub.faces.push_back(f);
    }
    const Topology t(sub);
    std::vector<int> fc;
    strict += (sub.num_vertices() == nv[i] && t.face_components(fc) == 1 && t.is_manifold() &&
                t.euler_characteristic() == 1 && t.boundary_loops().size() == 1)
      ? 1
      : 0;
  }
  return static_cast<double>(strict) / m;
}

double great_circle(const Vec3& a, const Vec3& b)
{
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

double spearman(const std::vector<double>& a, const std::vector<double>& b)
{
  auto ranks = [](const std::vector<double>& x)
  {
    std::vector<int> idx(x.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](int i, int j) { return x[i] < x[j]; });
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < idx.size(); ++i)
    {
      r[idx[i]] = static_cast<double>(i);
    }
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = 0.5 * (a.size() - 1.0);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return sab / std::sqrt(saa * sbb);
}

/// Rank correlation between segment area and area-weighted mean curvature density.
double area_density_correlation(const TriMesh& mesh, const Segmentation& s)
{
  const std::vector<double> area = mixed_vertex_areas(mesh);
  const int m = static_cast<int>(s.sites.size());
  std::vector<double> a(m, 0.0), d(m, 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (s.label[v] >= 0)
    {
      a[s.label[v]] += area[v];
      d[s.label[v]] += area[v] * s.density[v];
    }
  }
  for (int i = 0; i < m; ++i)
  {
    d[i] /= a[i];
  }
  return spearman(a, d);
}

std::string error_of(const TriMesh& mesh, const SegmentationOptions& o)
{
  try
  {
    segment_mesh(mesh, o);
  }
  catch (const InvalidParameter& e)
  {
    return e.what();
  }
  return "no error";
}

TriMesh merge(const TriMesh& a, const TriMesh& b, const Vec3& shift)
{
  TriMesh r = a;
  const int offset = a.num_vertices();
  for (const Vec3& p : b.points)
  {
    r.points.push_back(p + shift);
  }
  for (const Face& f : b.faces)
  {
    r.faces.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  return r;
}

} // namespace

TEST(Segmentation, SphereLabelsAreNearestSitesByGreatCircle)
{
  const TriMesh mesh = test::icosphere(5);
  SegmentationOptions o;
  o.sites = 100;
  const Segmentation s = segment_mesh(mesh, o);
  expect_invariants(mesh, s, "icosphere");
  ASSERT_EQ(s.sites.size(), 100u);
  ASSERT_EQ(s.lloyd_energy.size(), 15u);
  int wrong = 0;
  std::vector<double> err;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    int best = 0;
    double best_d = 1e9;
    for (int i = 0; i < 100; ++i)
    {
      const double d = great_circle(mesh.points[v], mesh.points[s.sites[i]]);
      if (d < best_d)
      {
        best_d = d;
        best = i;
      }
    }
    wrong += best != s.label[v] ? 1 : 0;
    const double own = great_circle(mesh.points[v], mesh.points[s.sites[s.label[v]]]);
    if (own > 0.05)
    {
      err.push_back(std::abs(s.distance[v] - own) / own);
    }
  }
  EXPECT_LE(wrong, 0.03 * mesh.num_vertices());
  std::sort(err.begin(), err.end());
  EXPECT_LE(err[err.size() / 2], 0.02);
  // Constant density on the sphere: Lloyd makes the cells nearly equal.
  std::vector<double> area(100, 0.0);
  const std::vector<double> va = mixed_vertex_areas(mesh);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    area[s.label[v]] += va[v];
  }
  const auto [lo, hi] = std::minmax_element(area.begin(), area.end());
  EXPECT_LT(*hi / *lo, 2.0);
}

TEST(Segmentation, LloydEnergyDecreasesAndIsRecordedPerIteration)
{
  const TriMesh mesh = load("kitten.ply");
  SegmentationOptions o;
  o.sites = 200;
  o.lloyd_iterations = 15;
  const Segmentation s = segment_mesh(mesh, o);
  ASSERT_EQ(s.lloyd_energy.size(), 15u);
  EXPECT_LT(s.lloyd_energy.back(), s.lloyd_energy.front());
  for (std::size_t i = 1; i < s.lloyd_energy.size(); ++i)
  {
    EXPECT_LE(s.lloyd_energy[i], s.lloyd_energy[i - 1]);
  }
  o.lloyd_iterations = 0;
  const Segmentation s0 = segment_mesh(mesh, o);
  EXPECT_TRUE(s0.lloyd_energy.empty());
  expect_invariants(mesh, s0, "kitten, no Lloyd");
}

TEST(Segmentation, SameSeedSameLabels)
{
  const TriMesh mesh = load("camelhead.ply");
  SegmentationOptions o;
  o.sites = 150;
  o.seed = 42;
  const Segmentation a = segment_mesh(mesh, o);
  const Segmentation b = segment_mesh(mesh, o);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.sites, b.sites);
  EXPECT_EQ(a.distance, b.distance);
  o.seed = 43;
  const Segmentation c = segment_mesh(mesh, o);
  EXPECT_NE(a.label, c.label);
}

class RealMeshDisks : public ::testing::TestWithParam<std::string>
{
};

TEST_P(RealMeshDisks, EverySegmentIsAConnectedDisk)
{
  const TriMesh mesh = load(GetParam());
  for (int sites : { 30, 300 })
  {
    SegmentationOptions o;
    o.sites = sites;
    const Segmentation s = segment_mesh(mesh, o);
    expect_invariants(mesh, s, GetParam() + " " + std::to_string(sites));
    EXPECT_GE(static_cast<int>(s.sites.size()), sites);
    // Dangling-vertex cleaning makes nearly all segments proper manifold disks (eight.ply has
    // about one vertex per segment at 300 sites; the elephant's touching holes pinch some).
    if (GetParam() != "eight.ply" && GetParam() != "elephant_with_holes.ply")
    {
      EXPECT_GE(strict_disk_fraction(mesh, s), 0.95) << GetParam() << " " << sites;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, RealMeshDisks,
  ::testing::Values(
    "fandisk.obj", "kitten.ply", "camelhead.ply", "eight.ply", "elephant_with_holes.ply"),
  [](const ::testing::TestParamInfo<std::string>& info)
  {
    std::string n = info.param.substr(0, info.param.find('.'));
    return n;
  });

TEST(Segmentation, FewSitesOnHandlesAndClosedSurfacesAreSplitIntoDisks)
{
  // One site on a torus, a sphere, and two components: the invariant forces extra sites.
  const TriMesh torus = test::torus(48, 24, 2.0, 0.6);
  SegmentationOptions o;
  o.sites = 1;
  const Segmentation t = segment_mesh(torus, o);
  expect_invariants(torus, t, "torus, 1 site");
  EXPECT_GE(t.sites.size(), 3u);
  const TriMesh sphere = test::icosphere(3);
  const Segmentation sp = segment_mesh(sphere, o);
  expect_invariants(sphere, sp, "sphere, 1 site");
  EXPECT_GE(sp.sites.size(), 2u);
  const TriMesh two = merge(test::icosphere(3), torus, Vec3(10, 0, 0));
  o.sites = 2;
  const Segmentation tw = segment_mesh(two, o);
  expect_invariants(two, tw, "sphere + torus");
  // Both components have sites.
  int on_sphere = 0;
  for (int v : tw.sites)
  {
    on_sphere += v < sphere.num_vertices() ? 1 : 0;
  }
  EXPECT_GE(on_sphere, 2);
  EXPECT_GE(static_cast<int>(tw.sites.size()) - on_sphere, 3);
}

TEST(Segmentation, ThinTubesAreCutAcrossNotAlong)
{
  // A thin ring-shaped tube (circumference 0.63, length 12.6; like the thin tube of cow.obj):
  // Lloyd segments are bands around the tube (annuli). A site across the tube from the band's
  // site makes two disks; a site at the band's farthest vertex (along the tube) leaves two
  // bands, and splitting went on down to segments of a single ring vertex (no face at all).
  const TriMesh tube = test::torus(240, 12, 2.0, 0.1);
  SegmentationOptions o;
  o.sites = 8;
  const Segmentation s = segment_mesh(tube, o);
  expect_invariants(tube, s, "thin torus, 8 sites");
  const int m = static_cast<int>(s.sites.size());
  std::vector<int> faces(m, 0);
  for (const Face& f : tube.faces)
  {
    if (s.label[f[0]] == s.label[f[1]] && s.label[f[0]] == s.label[f[2]])
    {
      ++faces[s.label[f[0]]];
    }
  }
  EXPECT_LE(m, 3 * o.sites) << "sites added along the tube";
  for (int i = 0; i < m; ++i)
  {
    EXPECT_GE(faces[i], 10) << "segment " << i << " of " << m;
  }
}

TEST(Segmentation, AnOpenDiskComponentGetsTwoSegmentsMeetingItsBoundary)
{
  // A square grid beside a sphere, one site each: the grid's only segment would meet nothing but
  // its boundary loop, so no corner (truck.obj's small open parts failed the patch builder with
  // "has a single neighbour and no corner"). It is split, and the layout builds.
  const TriMesh grid = test::grid(12, 12);
  const TriMesh both = merge(grid, test::icosphere(2), Vec3(5, 0, 0));
  SegmentationOptions o;
  o.sites = 2;
  const Segmentation s = segment_mesh(both, o);
  expect_invariants(both, s, "grid + sphere, 2 sites");
  int on_grid = 0;
  for (int v : s.sites)
  {
    on_grid += v < grid.num_vertices() ? 1 : 0;
  }
  EXPECT_GE(on_grid, 2);
  EXPECT_NO_THROW(build_patches(both, s));
}

TEST(Segmentation, TinyComponentsAndUnusedVertices)
{
  // A lone triangle and a tetrahedron next to a sphere, plus an unused vertex.
  TriMesh mesh = test::icosphere(3);
  TriMesh tri;
  tri.points = { Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0) };
  tri.faces = { { 0, 1, 2 } };
  mesh = merge(mesh, tri, Vec3(5, 0, 0));
  TriMesh tet;
  tet.points = { Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), Vec3(0, 0, 0.1) };
  tet.faces = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  mesh = merge(mesh, tet, Vec3(-5, 0, 0));
  mesh.points.push_back(Vec3(9, 9, 9));
  SegmentationOptions o;
  o.sites = 20;
  const Segmentation s = segment_mesh(mesh, o);
  expect_invariants(mesh, s, "sphere + triangle + tetrahedron");
  EXPECT_EQ(s.label.back(), -1);
}

TEST(Segmentation, OpenPlaneAndPaperDensityOnAPlane)
{
  const TriMesh plane = test::grid(30, 30);
  SegmentationOptions o;
  o.sites = 25;
  const Segmentation s = segment_mesh(plane, o);
  expect_invariants(plane, s, "plane");
  // D = 0 everywhere: the paper's density has no weight; still a valid segmentation.
  o.density_mode = DensityMode::Paper;
  const Segmentation p = segment_mesh(plane, o);
  expect_invariants(plane, p, "plane, paper density");
  EXPECT_EQ(p.sites.size(), 25u);
}

TEST(Segmentation, SegmentsAreSmallerWhereCurvatureIsHigh)
{
  // An elongated ellipsoid: curvature is high at the tips, low at the waist.
  TriMesh ellipsoid = test::icosphere(5);
  for (Vec3& p : ellipsoid.points)
  {
    p.x() *= 3.0;
  }
  SegmentationOptions o;
  o.sites = 200;
  const Segmentation e = segment_mesh(ellipsoid, o);
  expect_invariants(ellipsoid, e, "ellipsoid");
  EXPECT_LE(area_density_correlation(ellipsoid, e), -0.3);
  const TriMesh kitten = load("kitten.ply");
  const Segmentation k = segment_mesh(kitten, o);
  EXPECT_LE(area_density_correlation(kitten, k), -0.3);
  // The density options steer the adaptation: a larger exponent adapts more.
  o.density_exponent = 2.0;
  const Segmentation k2 = segment_mesh(kitten, o);
  EXPECT_LT(area_density_correlation(kitten, k2), area_density_correlation(kitten, k));
}

TEST(Segmentation, PrecomputedDensityIsUsed)
{
  const TriMesh mesh = load("kitten.ply");
  SegmentationOptions o;
  o.sites = 100;
  const Segmentation a = segment_mesh(mesh, o);
  o.curvature_density = compute_curvature(mesh).density;
  const Segmentation b = segment_mesh(mesh, o);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.density, b.density);
  o.curvature_density.pop_back();
  EXPECT_EQ(
    error_of(mesh, o), "segmentation: the curvature density has 4999 values for 5000 vertices");
}

TEST(Segmentation, ProgressAndAbort)
{
  const TriMesh mesh = test::icosphere(3);
  SegmentationOptions o;
  o.sites = 10;
  std::vector<double> seen;
  o.progress = [&](double f)
  {
    seen.push_back(f);
    return true;
  };
  segment_mesh(mesh, o);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  o.progress = [](double f) { return f < 0.5; };
  EXPECT_THROW(segment_mesh(mesh, o), Aborted);
}

TEST(Segmentation, BadParameters)
{
  const TriMesh mesh = test::icosahedron();
  SegmentationOptions o;
  o.sites = 0;
  EXPECT_EQ(error_of(mesh, o), "segmentation: the number of sites must be at least 1 (got 0)");
  o.sites = 13;
  EXPECT_EQ(
    error_of(mesh, o), "segmentation: 13 sites requested but the mesh has only 12 used vertices");
  o.sites = 3;
  o.lloyd_iterations = -1;
  EXPECT_EQ(
    error_of(mesh, o), "segmentation: the number of Lloyd iterations must be at least 0 (got -1)");
  o.lloyd_iterations = 15;
  o.density_floor = -1.0;
  EXPECT_EQ(error_of(mesh, o), "segmentation: the density floor must be finite and >= 0");
  o.density_floor = 0.5;
  o.density_exponent = 0.0;
  EXPECT_EQ(error_of(mesh, o), "segmentation: the density exponent must be finite and > 0");
  o.density_exponent = 1.0;
  o.density_clamp = 0.0;
  EXPECT_EQ(error_of(mesh, o), "segmentation: the density clamp must be > 0");
  o.density_clamp = 20.0;
  // All 12 vertices as sites is allowed.
  o.sites = 12;
  expect_invariants(mesh, segment_mesh(mesh, o), "icosahedron, 12 sites");
}

namespace
{
struct ErrorCapture : public vtkCommand
{
  static ErrorCapture* New() { return new ErrorCapture; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    message = static_cast<const char*>(data);
  }
  std::string message;
};
} // namespace

TEST(SegmentationFilter, OutputArrays)
{
  vtkSmartPointer<vtkPolyData> input = bridge::to_polydata(load("kitten.ply"));
  vtkNew<vtkSRSegmentation> filter;
  filter->SetInputData(input);
  filter->SetNumberOfSites(120);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), input->GetNumberOfPoints());
  auto* seg = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("SegmentId"));
  ASSERT_NE(seg, nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("GeodesicDistance"), nullptr);
  ASSERT_NE(vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("VertexType")), nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("Curvature_Density"), nullptr);
  auto* ft = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("FaceType"));
  ASSERT_NE(ft, nullptr);
  EXPECT_EQ(ft->GetNumberOfTuples(), out->GetNumberOfCells());
  auto* sites = vtkIdTypeArray::SafeDownCast(out->GetFieldData()->GetArray("SiteVertexId"));
  ASSERT_NE(sites, nullptr);
  EXPECT_GE(sites->GetNumberOfTuples(), 120);
  for (vtkIdType i = 0; i < sites->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(seg->GetValue(sites->GetValue(i)), i);
  }
  vtkDataArray* energy = out->GetFieldData()->GetArray("LloydEnergy");
  ASSERT_NE(energy, nullptr);
  EXPECT_EQ(energy->GetNumberOfTuples(), 15);
  // A given Curvature_Density is used as is: scaling it does not change the adapted density.
  vtkNew<vtkSRSegmentation> again;
  vtkSmartPointer<vtkPolyData> with = vtkSmartPointer<vtkPolyData>::New();
  with->ShallowCopy(out);
  again->SetInputData(with);
  again->SetNumberOfSites(120);
  again->Update();
  auto* seg2 = vtkIntArray::SafeDownCast(again->GetOutput()->GetPointData()->GetArray("SegmentId"));
  ASSERT_NE(seg2, nullptr);
  for (vtkIdType v = 0; v < seg->GetNumberOfTuples(); ++v)
  {
    ASSERT_EQ(seg->GetValue(v), seg2->GetValue(v));
  }
}

TEST(SegmentationFilter, ReportsErrors)
{
  vtkSmartPointer<vtkPolyData> input = bridge::to_polydata(test::icosahedron());
  vtkNew<vtkSRSegmentation> filter;
  vtkNew<ErrorCapture> capture;
  filter->AddObserver(vtkCommand::ErrorEvent, capture);
  vtkNew<ErrorCapture> executive_capture;
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executive_capture);
  filter->SetInputData(input);
  filter->SetNumberOfSites(20);
  filter->Update();
  EXPECT_NE(capture->message.find(
              "segmentation: 20 sites requested but the mesh has only 12 used vertices"),
    std::string::npos)
    << capture->message;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

// Pinned sites stay where they are through the Lloyd iterations, replace drawn sites (the
// count is kept), and are checked.
TEST(Segmentation, PinnedSitesDoNotMove)
{
  const TriMesh mesh = load("kitten.ply");
  SegmentationOptions o;
  o.sites = 80;
  const Segmentation free_run = segment_mesh(mesh, o);
  // Pin two vertices that the free run did not choose as sites.
  std::set<int> chosen(free_run.sites.begin(), free_run.sites.end());
  std::vector<int> pins;
  for (int v = 0; v < mesh.num_vertices() && pins.size() < 2; v += 997)
  {
    if (!chosen.count(v))
    {
      pins.push_back(v);
    }
  }
  ASSERT_EQ(pins.size(), 2u);
  o.pinned_sites = pins;
  const Segmentation s = segment_mesh(mesh, o);
  expect_invariants(mesh, s, "kitten, 2 pinned sites");
  for (const int v : pins)
  {
    const auto it = std::find(s.sites.begin(), s.sites.end(), v);
    ASSERT_NE(it, s.sites.end()) << "pinned vertex " << v << " is not a site";
    EXPECT_EQ(s.label[v], static_cast<int>(it - s.sites.begin()));
    EXPECT_EQ(s.distance[v], 0.0);
  }
  // The count of sites before the disk repair is the requested one: without repairs on the
  // kitten at 80 sites both runs have the same number of segments.
  EXPECT_EQ(s.sites.size(), free_run.sites.size());
  EXPECT_NE(s.label, free_run.label);

  o.pinned_sites = { pins[0], pins[0] };
  EXPECT_EQ(error_of(mesh, o), "segmentation: vertex " + std::to_string(pins[0]) +
      " is pinned twice");
  o.pinned_sites = { mesh.num_vertices() };
  EXPECT_EQ(error_of(mesh, o), "segmentation: pinned site 0 (vertex " +
      std::to_string(mesh.num_vertices()) + ") is not a used vertex of the mesh");
}

// Fandisk's sharp creases are CAD edges, not curvature to adapt to: with the crease handling
// (default) fewer sites sit on or next to a crease line than with crease_angle = 0 (D as the
// paper has it, where the creases' huge mean curvature draws sites to them).
TEST(Segmentation, SitesDoNotCrowdAlongSharpCreases)
{
  const TriMesh mesh = load("fandisk.obj");
  const Topology topo(mesh);
  std::vector<char> zone(mesh.num_vertices(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const std::vector<int> ef = topo.edge_faces(e);
    if (ef.size() != 2)
    {
      continue;
    }
    auto normal = [&](int f) {
      const Face& t = mesh.faces[f];
      return Vec3((mesh.points[t[1]] - mesh.points[t[0]])
                    .cross(mesh.points[t[2]] - mesh.points[t[0]])
                    .normalized());
    };
    if (normal(ef[0]).dot(normal(ef[1])) < std::cos(45.0 * M_PI / 180.0))
    {
      for (const int v : topo.edge_vertices(e))
      {
        zone[v] = 1;
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          zone[*w] = 1;
        }
      }
    }
  }
  auto in_zone = [&](const Segmentation& s) {
    int k = 0;
    for (const int v : s.sites)
    {
      k += zone[v];
    }
    return k;
  };
  SegmentationOptions o;
  o.sites = 160;
  const Segmentation with = segment_mesh(mesh, o);
  expect_invariants(mesh, with, "fandisk");
  o.crease_angle = 0.0;
  const Segmentation without = segment_mesh(mesh, o);
  EXPECT_GE(in_zone(without), in_zone(with) + 10)
    << "sites on or next to a crease: " << in_zone(without) << " without the crease handling, "
    << in_zone(with) << " with it";
}
