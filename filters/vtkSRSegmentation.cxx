#include "vtkSRSegmentation.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include "segment/segmentation.h"

#include <vtkErrorCode.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <limits>

vtkStandardNewMacro(vtkSRSegmentation);

// The defaults are the core's (SegmentationOptions); NumberOfSites has none there.
vtkSRSegmentation::vtkSRSegmentation()
  : PinnedSites(vtkSmartPointer<vtkIdList>::New())
{
  const srmesh::SegmentationOptions d;
  this->LloydIterations = d.lloyd_iterations;
  this->Seed = static_cast<int>(d.seed);
  this->DensityMode = d.density_mode == srmesh::DensityMode::Paper ? DENSITY_PAPER : DENSITY_ADAPTED;
  this->DensityFloor = d.density_floor;
  this->DensityExponent = d.density_exponent;
  this->DensityClamp = d.density_clamp;
  this->MaxSplitRounds = d.max_split_rounds;
  this->CreaseAngle = d.crease_angle;
}

void vtkSRSegmentation::SetPinnedSites(vtkIdList* ids)
{
  auto copy = vtkSmartPointer<vtkIdList>::New();
  if (ids)
  {
    copy->DeepCopy(ids);
  }
  bool same = copy->GetNumberOfIds() == this->PinnedSites->GetNumberOfIds();
  for (vtkIdType i = 0; same && i < copy->GetNumberOfIds(); ++i)
  {
    same = copy->GetId(i) == this->PinnedSites->GetId(i);
  }
  if (!same)
  {
    this->PinnedSites = copy;
    this->Modified();
  }
}

vtkIdList* vtkSRSegmentation::GetPinnedSites()
{
  return this->PinnedSites;
}

void vtkSRSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSites: " << this->NumberOfSites << "\n";
  os << indent << "LloydIterations: " << this->LloydIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "DensityMode: " << (this->DensityMode == DENSITY_PAPER ? "Paper" : "Adapted")
     << "\n";
  os << indent << "DensityFloor: " << this->DensityFloor << "\n";
  os << indent << "DensityExponent: " << this->DensityExponent << "\n";
  os << indent << "DensityClamp: " << this->DensityClamp << "\n";
  os << indent << "MaxSplitRounds: " << this->MaxSplitRounds << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
  os << indent << "PinnedSites:";
  for (vtkIdType i = 0; i < this->PinnedSites->GetNumberOfIds(); ++i)
  {
    os << " " << this->PinnedSites->GetId(i);
  }
  os << (this->PinnedSites->GetNumberOfIds() ? "\n" : " (none)\n");
}

int vtkSRSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(input);
    srmesh::SegmentationOptions options;
    options.sites = this->NumberOfSites;
    options.lloyd_iterations = this->LloydIterations;
    options.seed = static_cast<std::uint64_t>(this->Seed);
    options.density_mode = this->DensityMode == DENSITY_PAPER ? srmesh::DensityMode::Paper
                                                              : srmesh::DensityMode::Adapted;
    options.density_floor = this->DensityFloor;
    options.density_exponent = this->DensityExponent;
    options.density_clamp = this->DensityClamp;
    options.max_split_rounds = this->MaxSplitRounds;
    options.crease_angle = this->CreaseAngle;
    options.progress = srmesh::bridge::progress_for(this);
    for (vtkIdType i = 0; i < this->PinnedSites->GetNumberOfIds(); ++i)
    {
      const vtkIdType id = this->PinnedSites->GetId(i);
      options.pinned_sites.push_back(static_cast<int>(std::max<vtkIdType>(
        std::numeric_limits<int>::min(), std::min<vtkIdType>(id, std::numeric_limits<int>::max()))));
    }
    vtkDataArray* given = input->GetPointData()->GetArray("Curvature_Density");
    if (given && given->GetNumberOfComponents() == 1 &&
      given->GetNumberOfTuples() == mesh.num_vertices())
    {
      options.curvature_density.resize(mesh.num_vertices());
      for (int v = 0; v < mesh.num_vertices(); ++v)
      {
        options.curvature_density[v] = given->GetComponent(v, 0);
      }
    }
    const srmesh::Segmentation seg = srmesh::segment_mesh(mesh, options);

    // Keep the input's cells when they are exactly the triangles the core saw.
    const bool all_triangles = input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0 &&
      input->GetNumberOfStrips() == 0 && input->GetNumberOfPolys() == mesh.num_faces() &&
      input->GetPolys()->IsHomogeneous() == 3;
    if (all_triangles)
    {
      output->ShallowCopy(input);
    }
    else
    {
      vtkSmartPointer<vtkPolyData> tri = srmesh::bridge::to_polydata(mesh);
      output->ShallowCopy(tri);
      output->GetPointData()->PassData(input->GetPointData());
    }
    srmesh::bridge::add_segmentation_arrays(
      output, seg, !given || options.curvature_density.empty());
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
