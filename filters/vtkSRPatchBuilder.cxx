#include "vtkSRPatchBuilder.h"

#include "vtkSRLayoutInternal.h"
#include "vtkSRMeshConvertInternal.h"

#include "patch/patch_builder.h"

#include <vtkErrorCode.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSRPatchBuilder);

// The defaults are the core's (PatchOptions).
vtkSRPatchBuilder::vtkSRPatchBuilder()
{
  const srmesh::PatchOptions d;
  this->TargetCorners = d.target_corners;
  this->MergeRatio = d.merge_ratio;
  this->PreferDeficientNeighbors = d.prefer_deficient_neighbors;
}

void vtkSRPatchBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetCorners: " << this->TargetCorners << "\n";
  os << indent << "MergeRatio: " << this->MergeRatio << "\n";
  os << indent << "PreferDeficientNeighbors: " << this->PreferDeficientNeighbors << "\n";
}

namespace srmesh
{
namespace bridge
{
/// The Segmentation fields the later stages need, read from a segmented polydata.
Segmentation segmentation_from_polydata(vtkPolyData* input)
{
  vtkDataArray* label = input->GetPointData()->GetArray("SegmentId");
  if (!label || label->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    throw InvalidInput("the input has no point array SegmentId (run vtkSRSegmentation first)");
  }
  vtkDataArray* sites = input->GetFieldData()->GetArray("SiteVertexId");
  if (!sites)
  {
    throw InvalidInput("the input has no field array SiteVertexId (run vtkSRSegmentation first)");
  }
  Segmentation seg;
  for (vtkIdType i = 0; i < label->GetNumberOfTuples(); ++i)
  {
    seg.label.push_back(static_cast<int>(label->GetTuple1(i)));
  }
  for (vtkIdType i = 0; i < sites->GetNumberOfTuples(); ++i)
  {
    seg.sites.push_back(static_cast<int>(sites->GetTuple1(i)));
  }
  vtkDataArray* distance = input->GetPointData()->GetArray("GeodesicDistance");
  if (distance && distance->GetNumberOfTuples() == input->GetNumberOfPoints())
  {
    for (vtkIdType i = 0; i < distance->GetNumberOfTuples(); ++i)
    {
      seg.distance.push_back(distance->GetTuple1(i));
    }
  }
  return seg;
}
} // namespace bridge
} // namespace srmesh

int vtkSRPatchBuilder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(input);
    const srmesh::Segmentation seg = srmesh::bridge::segmentation_from_polydata(input);
    srmesh::PatchOptions options;
    options.target_corners = this->TargetCorners;
    options.merge_ratio = this->MergeRatio;
    options.prefer_deficient_neighbors = this->PreferDeficientNeighbors;
    options.progress = srmesh::bridge::progress_for(this);
    const srmesh::PatchLayout layout = srmesh::build_patches(mesh, seg, options);
    output->ShallowCopy(srmesh::bridge::layout_to_polydata(layout));
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
