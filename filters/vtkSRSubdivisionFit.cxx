#include "vtkSRSubdivisionFit.h"

#include "vtkSRLayoutInternal.h"
#include "vtkSRMeshConvertInternal.h"

#include "fit/subdivision_fit.h"

#include <vtkErrorCode.h>
#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSRSubdivisionFit);

// The defaults are the core's (FitOptions).
vtkSRSubdivisionFit::vtkSRSubdivisionFit()
{
  this->SetNumberOfInputPorts(2);
  const srmesh::FitOptions d;
  this->Levels = d.levels;
  this->MaxIterations = d.max_iterations;
  this->Tolerance = d.tolerance;
  this->TangentWeight = d.tangent_weight;
  this->Fairness = d.fairness;
  this->NumberOfThreads = d.threads;
}

void vtkSRSubdivisionFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "TangentWeight: " << this->TangentWeight << "\n";
  os << indent << "Fairness: " << this->Fairness << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

int vtkSRSubdivisionFit::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

namespace
{
constexpr long long kMaxOutputTriangles = 10000000;
}

int vtkSRSubdivisionFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* patches = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* segmented = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    if (!segmented)
    {
      throw srmesh::InvalidInput("input port 1 (the segmented mesh) is not connected");
    }
    const srmesh::PatchLayout layout = srmesh::bridge::layout_from_polydata(patches);
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(segmented);
    const srmesh::Segmentation seg = srmesh::bridge::segmentation_from_polydata(segmented);
    srmesh::FitOptions options;
    options.levels = this->Levels;
    options.max_iterations = this->MaxIterations;
    options.tolerance = this->Tolerance;
    options.tangent_weight = this->TangentWeight;
    options.fairness = this->Fairness;
    options.threads = this->NumberOfThreads;
    options.progress = srmesh::bridge::progress_for(this);
    // The same bound as the command line's memory guard (10 million output triangles, several
    // GB), checked by fit_submeshes before it allocates: Levels goes up to 6 (4096 triangles
    // per patch side), so a large layout at a high level is refused with an error, not run.
    options.max_triangles = kMaxOutputTriangles;
    const auto submeshes = srmesh::fit_submeshes(mesh, seg, layout, options);
    output->ShallowCopy(srmesh::bridge::submeshes_to_polydata(submeshes));
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
