// Remeshes a UV sphere with the installed vtkSRRemesher and prints the output's size.
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSRRemesher.h>
#include <vtkSphereSource.h>

#include <cstdio>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(40);
  vtkNew<vtkSRRemesher> remesher;
  remesher->SetInputConnection(sphere->GetOutputPort());
  remesher->SetTargetVertices(400);
  remesher->Update();
  vtkPolyData* out = remesher->GetOutput();
  std::printf("consumer: %lld points, %lld triangles\n",
    static_cast<long long>(out->GetNumberOfPoints()),
    static_cast<long long>(out->GetNumberOfPolys()));
  return out->GetNumberOfPolys() > 0 ? 0 : 1;
}
