// Times vtkSRMeshQuality's statistics and two-sided distance on a large mesh against its own
// quadric decimation. Usage: quality_distance_bench MESH.ply [REDUCTION=0.9] [SAMPLES=0]
#include "cli.h"
#include "vtkSRMeshQuality.h"

#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: quality_distance_bench MESH.ply|MESH.vtp [REDUCTION] [SAMPLES]\n";
    return 2;
  }
  const std::string path = argv[1];
  const double reduction = argc > 2 ? std::atof(argv[2]) : 0.9;
  const int samples = argc > 3 ? std::atoi(argv[3]) : 0;
  vtkSmartPointer<vtkPolyData> mesh = srmesh::cli::read_mesh(path);
  auto dec = vtkSmartPointer<vtkQuadricDecimation>::New();
  dec->SetInputData(mesh);
  dec->SetTargetReduction(reduction);
  dec->Update();
  auto q = vtkSmartPointer<vtkSRMeshQuality>::New();
  q->SetInputConnection(dec->GetOutputPort());
  q->SetReferenceData(mesh);
  q->SetNumberOfSamples(samples);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  q->Update();
  const std::clock_t c1 = std::clock();
  const auto t1 = std::chrono::steady_clock::now();
  std::cout << "mesh " << dec->GetOutput()->GetNumberOfPolys() << " triangles, reference "
            << mesh->GetNumberOfPolys() << " triangles, samples " << samples << "\n"
            << "Qavg " << q->GetQavg() << " hausdorff_pct_diag " << q->GetHausdorffPctDiag()
            << " rms_pct_diag " << q->GetRmsPctDiag() << "\n"
            << "time " << std::chrono::duration<double>(t1 - t0).count() << " s wall, "
            << double(c1 - c0) / CLOCKS_PER_SEC << " s CPU (all threads)\n";
  return 0;
}
