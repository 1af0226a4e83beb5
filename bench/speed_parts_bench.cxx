// Times the building blocks the pipeline repeats on a large mesh (not part of ctest).
// usage: speed_parts_bench MESH.ply [REPEATS [STAGES_DIR]]; prints one line per part (best of
// REPEATS). With STAGES_DIR (written by `srmesh remesh ... --keep-stages DIR` on MESH) the patch
// builder and the fit are timed on its segments.vtp / patches.vtp too.
#include "cli.h"

#include "clean/clean.h"
#include "curvature/curvature.h"
#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRMeshConvertInternal.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkPolyData.h>

#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <cstdio>
#include <string>

using namespace srmesh;

namespace
{
void timed(const char* name, int repeats, const std::function<void()>& f)
{
  double best = 1e300;
  for (int i = 0; i < repeats; ++i)
  {
    const auto t = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  }
  std::printf("%-28s %8.3f s\n", name, best);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: speed_parts_bench MESH [REPEATS]\n");
    return 2;
  }
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024); // as srmesh does
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  vtkSmartPointer<vtkPolyData> pd;
  timed("read_mesh", repeats, [&] { pd = cli::read_mesh(argv[1]); });
  TriMesh mesh;
  timed("to_trimesh", repeats, [&] { mesh = bridge::to_trimesh(pd); });
  timed("to_polydata", repeats, [&] { bridge::to_polydata(mesh); });
  timed("validate_mesh", repeats, [&] { validate_mesh(mesh); });
  timed("Topology", repeats, [&] { Topology t(mesh); });
  {
    Topology t(mesh);
    timed("  num_nonmanifold_vertices", repeats, [&] { t.num_nonmanifold_vertices(); });
    timed("  is_consistently_oriented", repeats, [&] { t.is_consistently_oriented(mesh); });
    timed("  boundary_loops", repeats, [&] { t.boundary_loops(); });
    std::vector<int> comp;
    timed("  face_components", repeats, [&] { t.face_components(comp); });
  }
  timed("ClosestPointQuery", repeats, [&] { ClosestPointQuery q(mesh); });
  timed("clean_mesh", repeats, [&] { clean_mesh(mesh); });
  timed("compute_curvature", repeats, [&] { compute_curvature(mesh); });
  timed("vtkSRClean", repeats, [&] {
    auto c = vtkSmartPointer<vtkSRClean>::New();
    c->SetInputData(pd);
    c->Update();
  });
  timed("vtkSRCurvature", repeats, [&] {
    auto c = vtkSmartPointer<vtkSRCurvature>::New();
    c->SetInputData(pd);
    c->Update();
  });
  timed("write_mesh ply", repeats, [&] { cli::write_mesh(pd, "/tmp/speed_parts_out.ply"); });
  std::remove("/tmp/speed_parts_out.ply");
  if (argc > 3)
  {
    const std::string dir = argv[3];
    vtkSmartPointer<vtkPolyData> segments = cli::read_mesh(dir + "/segments.vtp");
    vtkSmartPointer<vtkPolyData> patches;
    timed("vtkSRPatchBuilder", repeats, [&] {
      auto p = vtkSmartPointer<vtkSRPatchBuilder>::New();
      p->SetInputData(segments);
      p->Update();
      patches = p->GetOutput();
    });
    timed("vtkSRSubdivisionFit", repeats, [&] {
      auto f = vtkSmartPointer<vtkSRSubdivisionFit>::New();
      f->SetInputData(0, patches);
      f->SetInputData(1, segments);
      f->Update();
    });
  }
  return 0;
}
