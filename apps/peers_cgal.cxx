// The cgal_isotropic peer (compiled with SRMESH_HAVE_CGAL only; see apps/CMakeLists.txt).
#ifdef SRMESH_HAVE_CGAL

#include "peers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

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

// The input as a polygon soup, repaired and oriented, then turned into a halfedge mesh (CGAL
// duplicates non-manifold vertices on the way).
Mesh to_cgal(vtkPolyData* in)
{
  std::vector<Kernel::Point_3> points(in->GetNumberOfPoints());
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    double p[3];
    in->GetPoint(i, p);
    points[i] = Kernel::Point_3(p[0], p[1], p[2]);
  }
  std::vector<std::vector<std::size_t>> polygons;
  auto it = vtk::TakeSmartPointer(in->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      polygons.push_back({ static_cast<std::size_t>(ids[0]), static_cast<std::size_t>(ids[k]),
        static_cast<std::size_t>(ids[k + 1]) });
    }
  }
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (mesh.number_of_faces() == 0)
  {
    throw std::runtime_error("cgal_isotropic: CGAL could not build a mesh from the input");
  }
  return mesh;
}

Mesh remesh(const Mesh& input, double length, int iterations)
{
  Mesh mesh = input;
  std::vector<Mesh::Edge_index> border;
  for (Mesh::Halfedge_index h : mesh.halfedges())
  {
    if (mesh.is_border(h))
    {
      border.push_back(mesh.edge(h));
    }
  }
  PMP::split_long_edges(border, length, mesh);
  PMP::isotropic_remeshing(mesh.faces(), length, mesh,
    CGAL::parameters::number_of_iterations(iterations).protect_constraints(true));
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
  int passes = 0;
  while (passes < 3)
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
    length *= std::sqrt(v / target_vertices);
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
