#include "vtkSRCurvature.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include "curvature/curvature.h"

#include <vtkErrorCode.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSRCurvature);

void vtkSRCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkSRCurvature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(input);
    srmesh::CurvatureOptions options;
    options.progress = srmesh::bridge::progress_for(this);
    const srmesh::CurvatureResult r = srmesh::compute_curvature(mesh, options);
    output->ShallowCopy(input);
    srmesh::bridge::add_curvature_arrays(output, r);
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
