#include "hierarchy_io.h"

#include "cli.h"
#include "output_files.h"
#include "stats_report.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRMeshQuality.h"
#include "vtkSRStagesInternal.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace srmesh
{
namespace cli
{

namespace
{
std::string level_path(const std::string& dir, int k)
{
  return dir + "/level" + std::to_string(k) + ".vtp";
}

// The points and triangles of a level file, and its ParentEdge array.
bool read_level(const std::string& path, TriMesh& mesh, std::vector<std::array<int, 2>>& parent,
  std::string& problem)
{
  vtkSmartPointer<vtkPolyData> pd = read_mesh(path);
  mesh = bridge::to_trimesh(pd, false);
  vtkDataArray* a = pd->GetPointData()->GetArray("ParentEdge");
  if (!a || a->GetNumberOfComponents() != 2 || a->GetNumberOfTuples() != pd->GetNumberOfPoints())
  {
    problem = path + " has no ParentEdge point array of 2 components";
    return false;
  }
  parent.resize(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    parent[i] = { { static_cast<int>(a->GetComponent(i, 0)),
      static_cast<int>(a->GetComponent(i, 1)) } };
  }
  return true;
}
} // namespace

void prepare_hierarchy_directory(const std::string& dir)
{
  std::vector<std::string> names = { "levels.json" };
  for (int k = 0; k <= 6; ++k)
  {
    names.push_back("level" + std::to_string(k) + ".vtp");
  }
  prepare_output_directory("--hierarchy", dir, names);
}

void write_hierarchy(const SemiRegularHierarchy& h, vtkPolyData* reference, const std::string& dir)
{
  std::string json = "[\n";
  for (int k = 0; k <= h.num_levels(); ++k)
  {
    vtkSmartPointer<vtkPolyData> level = bridge::hierarchy_level_to_polydata(h, k);
    auto quality = vtkSmartPointer<vtkSRMeshQuality>::New();
    quality->SetInputData(level);
    quality->SetReferenceData(reference);
    run(quality);
    StatRows rows = stats_rows(quality);
    rows.insert(rows.begin(), { "level", std::to_string(k) });
    json += stats_json(rows, "  ") + (k < h.num_levels() ? ",\n" : "\n");
    write_mesh(level, level_path(dir, k));
  }
  json += "]\n";
  write_output_file(dir + "/levels.json", json);
}

HierarchyCheck check_hierarchy_directory(const std::string& dir, vtkPolyData* mesh)
{
  HierarchyCheck c;
  TriMesh coarse, fine;
  std::vector<std::array<int, 2>> parent;
  struct stat st;
  for (int k = 0; ::stat(level_path(dir, k).c_str(), &st) == 0; ++k)
  {
    if (!read_level(level_path(dir, k), fine, parent, c.problem))
    {
      return c;
    }
    if (k == 0)
    {
      for (const auto& p : parent)
      {
        if (p[0] != -1 || p[1] != -1)
        {
          c.problem = level_path(dir, 0) + " has a point with a parent edge";
          return c;
        }
      }
    }
    else
    {
      const std::string problem = check_subdivision_connectivity(coarse, fine, parent);
      if (!problem.empty())
      {
        c.problem = "level" + std::to_string(k) + ".vtp over level" + std::to_string(k - 1) +
          ".vtp: " + problem;
        return c;
      }
    }
    c.levels = k;
    coarse = std::move(fine);
    fine = TriMesh();
  }
  if (c.levels < 0)
  {
    c.problem = "'" + dir + "' holds no level0.vtp";
    return c;
  }
  // The mesh as written (float or double coordinates): the same points in the same order, to
  // a millionth of the diagonal, and the same triangles.
  const TriMesh m = bridge::to_trimesh(mesh, false);
  bool same = m.num_vertices() == coarse.num_vertices() && m.faces == coarse.faces;
  const double tolerance = 1e-6 * bounding_box_diagonal(coarse.points);
  for (int v = 0; same && v < m.num_vertices(); ++v)
  {
    same = (m.points[v] - coarse.points[v]).norm() <= tolerance;
  }
  if (!same)
  {
    c.problem = "the mesh does not have the points and triangles of level" +
      std::to_string(c.levels) + ".vtp (in their order: check a .vtp, .vtk, .ply or .obj output; "
      "an STL file does not keep the point order)";
  }
  return c;
}

} // namespace cli
} // namespace srmesh
