// The cgal_isotropic peer (compiled with SRMESH_HAVE_CGAL only; see apps/CMakeLists.txt).
#ifdef SRMESH_HAVE_CGAL

#include "peers.h"

#include "vtkSRMeshConvertInternal.h"

#include "clean/clean.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace srmesh
{
namespace peers
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The input cleaned by srmesh's own cleaning stage (clean/clean.h: welded, degenerate and
// duplicated faces removed, non-manifold parts split, oriented; no component dropped), then
// made a CGAL halfedge mesh. CGAL's soup repair (repair_polygon_soup + orient_polygon_soup +
// remove_degenerate_faces) was not enough: isotropic_remeshing crashed in its tangential
// relaxation on dragon_vrip_res3 with constrained borders.
Mesh to_cgal(vtkPolyData* in)
{
  const TriMesh tri = bridge::to_trimesh(in, false);
  CleanOptions options;
  options.min_component_faces = 1;
  CleanResult clean;
  try
  {
    clean = clean_mesh(tri, options);
  }
  catch (const Error& e)
  {
    throw std::runtime_error(std::string("cgal_isotropic: ") + e.what());
  }
  std::vector<Kernel::Point_3> points;
  points.reserve(clean.mesh.points.size());
  for (const Vec3& p : clean.mesh.points)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(clean.mesh.faces.size());
  for (const Face& f : clean.mesh.faces)
  {
    polygons.push_back({ static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]),
      static_cast<std::size_t>(f[2]) });
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    throw std::runtime_error("cgal_isotropic: the cleaned input is not a polygon mesh");
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0 || !mesh.is_valid(false))
  {
    throw std::runtime_error("cgal_isotropic: CGAL could not build a mesh from the input");
  }
  return mesh;
}

// Border edges are constrained: they may be split and collapsed (so the border is resampled to
// the target length too) but never flipped, and their vertices are not smoothed off the border.
Mesh remesh(const Mesh& input, double length, int iterations)
{
  Mesh mesh = input;
  auto constrained = mesh.add_property_map<Mesh::Edge_index, bool>("e:srmesh_border", false).first;
  for (Mesh::Edge_index e : mesh.edges())
  {
    constrained[e] = mesh.is_border(e);
  }
  PMP::isotropic_remeshing(mesh.faces(), length, mesh,
    CGAL::parameters::number_of_iterations(iterations)
      .edge_is_constrained_map(constrained)
      .protect_constraints(false));
  mesh.remove_property_map(constrained);
  mesh.collect_garbage();
  return mesh;
}

vtkSmartPointer<vtkPolyData> to_vtk(const Mesh& mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.number_of_vertices()));
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    points->SetPoint(static_cast<vtkIdType>(v.idx()), p.x(), p.y(), p.z());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (Mesh::Face_index f : mesh.faces())
  {
    vtkIdType ids[3];
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (k < 3)
      {
        ids[k] = static_cast<vtkIdType>(v.idx());
      }
      ++k;
    }
    if (k == 3)
    {
      polys->InsertNextCell(3, ids);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}
} // namespace

vtkSmartPointer<vtkPolyData> run_cgal_isotropic(
  vtkPolyData* in, int target_vertices, int iterations, PeerInfo* info)
{
  if (!in || in->GetNumberOfPolys() == 0)
  {
    throw std::invalid_argument("cgal_isotropic: the input has no triangles");
  }
  if (target_vertices < 4)
  {
    throw std::invalid_argument(
      "cgal_isotropic: target of " + std::to_string(target_vertices) + " vertices is below 4");
  }
  const Mesh input = to_cgal(in);
  const double area = PMP::area(input);
  // A ~ V * sqrt(3)/2 * L^2 for V vertices of equilateral triangles (F ~ 2V).
  double length = std::sqrt(2.0 * area / (std::sqrt(3.0) * target_vertices));
  Mesh best;
  double best_length = length, best_err = -1.0, best_seconds = 0.0;
  double prev_log_l = 0.0, prev_log_v = 0.0;
  int passes = 0;
  while (passes < 5)
  {
    const auto t0 = std::chrono::steady_clock::now();
    Mesh out = remesh(input, length, iterations);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++passes;
    const double v = static_cast<double>(out.number_of_vertices());
    const double err = std::abs(v - target_vertices);
    if (best_err < 0 || err < best_err)
    {
      best = std::move(out);
      best_err = err;
      best_length = length;
      best_seconds = seconds;
    }
    if (v <= 0 || err <= 0.01 * target_vertices)
    {
      break;
    }
    // V ~ L^s with s = -2 for a closed surface; borders and small components make |s| smaller:
    // from the second run on, s is the secant slope in log-log (clamped to [-4, -0.25]).
    double slope = -2.0;
    const double log_l = std::log(length), log_v = std::log(v);
    if (passes > 1 && std::abs(log_l - prev_log_l) > 1e-9)
    {
      slope = std::clamp((log_v - prev_log_v) / (log_l - prev_log_l), -4.0, -0.25);
    }
    prev_log_l = log_l;
    prev_log_v = log_v;
    length = std::exp(log_l + (std::log(static_cast<double>(target_vertices)) - log_v) / slope);
  }
  if (info)
  {
    info->passes = passes;
    info->parameter = best_length;
    info->vertices = static_cast<int>(best.number_of_vertices());
    info->last_run_seconds = best_seconds;
  }
  return to_vtk(best);
}

} // namespace peers
} // namespace srmesh

#endif // SRMESH_HAVE_CGAL
