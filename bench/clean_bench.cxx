// Cleaning-stage benchmark on the shared nasty meshes (not part of ctest).
// usage: clean_bench [MESH_DIR | MESH_FILE...]   (default: the nasty meshes of
// /work/shared/meshes); prints a Markdown table.
#include "cli.h"
#include "clean/clean.h"
#include "mesh/topology.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

using namespace srmesh;

namespace
{
TriMesh read(const std::string& path)
{
  return srmesh::cli::read_trimesh(path);
}
} // namespace

int main(int argc, char** argv)
{
  std::string dir = "/work/shared/meshes";
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.find('.') != std::string::npos && a.find_last_of('.') > a.find_last_of('/') + 0)
      files.push_back(a);
    else
      dir = a;
  }
  const char* names[] = { "dragon_vrip_res3.ply", "truck.obj", "teapot.obj", "cow.obj", "pig.stl",
    "boeing.ply", "spot_uv.obj", "cubes_complex_edge.obj", "cubes_complex_vertex.obj",
    "degtri_sliding.ply", "elephant_with_holes.ply", "stanford_bunny.obj" };
  std::cout << "| mesh | points in | triangles in | unused | welded | degenerate removed "
               "(repeated / zero area) | crack edges split | duplicates removed | non-manifold edges / vertices "
               "split (copies) | orientation cuts | flipped | components kept (dropped) | "
               "points out | triangles out | manifold + oriented after | seconds |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
  if (files.empty())
  {
    for (const char* name : names)
      files.push_back(dir + "/" + name);
  }
  for (const std::string& path : files)
  {
    const std::string name = path.substr(path.find_last_of('/') + 1);
    const TriMesh m = read(path);
    const auto t0 = std::chrono::steady_clock::now();
    const CleanResult r = clean_mesh(m);
    const double sec =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Topology t(r.mesh);
    const bool ok = t.is_manifold() && t.is_consistently_oriented(r.mesh);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", sec);
    std::cout << "| " << name << " | " << r.input_vertices << " | " << r.input_faces << " | "
              << r.unused_vertices_removed << " | " << r.welded_vertices << " | "
              << r.degenerate_faces_removed() << " (" << r.repeated_index_faces_removed << " / "
              << r.zero_area_faces_removed << ") | " << r.crack_edges_split << " | "
              << r.duplicate_faces_removed << " | "
              << r.nonmanifold_edges << " / " << r.nonmanifold_vertices << " ("
              << r.vertices_added_by_splitting << ") | " << r.edges_cut_for_orientation << " | "
              << r.flipped_faces << " | " << r.num_components() << " ("
              << r.small_components_removed << ") | " << r.mesh.num_vertices() << " | "
              << r.mesh.num_faces() << " | " << (ok ? "yes" : "NO") << " | " << buf << " |\n";
  }
  return 0;
}
