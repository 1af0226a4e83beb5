// Comparison peers: vertex-count accuracy and time of QEM and CGAL isotropic remeshing.
// usage: peers_bench [MESH ...]   (default fandisk.obj and bunny_closed.ply from
// /work/shared/meshes); targets 10% and 30% of the input vertices (and 1942 on fandisk).
// Prints a Markdown table. Not part of ctest.
#include "vtkSRMeshConvertInternal.h"
#include "quality/quality.h"
#include "cli.h"
#include "peers.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> read(const std::string& path)
{
  return srmesh::cli::read_mesh(path);
}

// Mean triangle quality Q = (6 / sqrt(3)) * inradius / longest edge of `pd` (quality/).
double average_quality(vtkPolyData* pd)
{
  return srmesh::compute_quality(srmesh::bridge::to_trimesh(pd, false)).q_avg;
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i)
    meshes.push_back(argv[i]);
  if (meshes.empty())
    meshes = { "/work/shared/meshes/fandisk.obj", "/work/shared/meshes/bunny_closed.ply" };
  std::printf("| mesh | input vertices | method | target | vertices | error %% | runs | "
              "parameter | Qavg | seconds (all runs) | seconds (returned run) |\n"
              "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& path : meshes)
  {
    auto in = read(path);
    const int nv = static_cast<int>(in->GetNumberOfPoints());
    std::vector<int> targets = { nv / 10, (3 * nv) / 10 };
    if (path.find("fandisk") != std::string::npos && targets[1] != 1942)
      targets.push_back(1942);
    const std::string name = path.substr(path.find_last_of('/') + 1);
    for (int target : targets)
    {
      for (int method = 0; method < 2; ++method)
      {
        if (method == 1 && !srmesh::peers::cgal_available())
        {
          std::printf("| %s | %d | cgal_isotropic | %d | absent | | | | | | |\n", name.c_str(), nv,
            target);
          continue;
        }
        srmesh::peers::PeerInfo info;
        const auto t0 = std::chrono::steady_clock::now();
        auto out = method == 0 ? srmesh::peers::run_qem(in, target, &info)
                               : srmesh::peers::run_cgal_isotropic(in, target, 5, &info);
        const double sec =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("| %s | %d | %s | %d | %d | %+.2f | %d | %.5g | %.3f | %.2f | %.2f |\n",
          name.c_str(), nv, method == 0 ? "qem" : "cgal_isotropic", target,
          static_cast<int>(out->GetNumberOfPoints()),
          100.0 * (out->GetNumberOfPoints() - target) / target, info.passes, info.parameter,
          average_quality(out), sec, info.last_run_seconds);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
