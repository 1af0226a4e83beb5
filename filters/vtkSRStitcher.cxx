#include "vtkSRStitcher.h"

#include "vtkSRLayoutInternal.h"
#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include "stitch/stitch.h"

#include <vtkErrorCode.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

vtkStandardNewMacro(vtkSRStitcher);

namespace
{
// The optional field arrays: InvariantChecks (with `checks`), StitchPassNames,
// StitchPassCounts and StitchPassFolded (with `passes`).
void add_pass_fields(vtkFieldData* fd, const srmesh::StitchResult& r, bool checks, bool passes)
{
  if (checks)
  {
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName("InvariantChecks");
    a->InsertNextValue(r.invariant_checks);
    fd->AddArray(a);
  }
  if (passes)
  {
    auto names = vtkSmartPointer<vtkStringArray>::New();
    names->SetName("StitchPassNames");
    auto counts = vtkSmartPointer<vtkIntArray>::New();
    counts->SetName("StitchPassCounts");
    auto folded = vtkSmartPointer<vtkIntArray>::New();
    folded->SetName("StitchPassFolded");
    for (const srmesh::PassReport& pass : r.passes)
    {
      names->InsertNextValue(pass.name);
      counts->InsertNextValue(pass.count);
      folded->InsertNextValue(pass.folded);
    }
    fd->AddArray(names);
    fd->AddArray(counts);
    fd->AddArray(folded);
  }
}
} // namespace

// The defaults are the core's (StitchOptions).
vtkSRStitcher::vtkSRStitcher()
{
  this->SetNumberOfInputPorts(3);
  const srmesh::StitchOptions d;
  this->StitchMode = d.mode == srmesh::StitchMode::PaperStrips ? PAPER_STRIPS : MERGE_MID_CURVE;
  this->ProjectOntoSurface = d.project;
  this->RelaxationIterations = d.relax.iterations;
  this->RelaxationStep = d.relax.step;
  this->SnapThreshold = d.snap.threshold;
  this->SnapMinAngle = d.snap.min_angle;
  this->NormalFitRounds = d.normal_fit.rounds;
  this->BadRegionRounds = d.bad_regions.band.iterations;
  this->RepairBadTriangles = d.flip;
  this->PreserveFeatures = d.features.enabled;
  this->FeatureAngle = d.features.angle;
  this->CheckInvariants = d.check_invariants;
}

int vtkSRStitcher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port > 2)
  {
    return 0;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkSRStitcher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StitchMode: "
     << (this->StitchMode == MERGE_MID_CURVE ? "MergeMidCurve" : "PaperStrips") << "\n";
  os << indent << "ProjectOntoSurface: " << (this->ProjectOntoSurface ? "On" : "Off") << "\n";
  os << indent << "RelaxationIterations: " << this->RelaxationIterations << "\n";
  os << indent << "RelaxationStep: " << this->RelaxationStep << "\n";
  os << indent << "SnapThreshold: " << this->SnapThreshold << "\n";
  os << indent << "SnapMinAngle: " << this->SnapMinAngle << "\n";
  os << indent << "NormalFitRounds: " << this->NormalFitRounds << "\n";
  os << indent << "BadRegionRounds: " << this->BadRegionRounds << "\n";
  os << indent << "RepairBadTriangles: " << (this->RepairBadTriangles ? "On" : "Off") << "\n";
  os << indent << "PreserveFeatures: " << (this->PreserveFeatures ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CheckInvariants: " << (this->CheckInvariants ? "On" : "Off") << "\n";
  os << indent << "ReportPasses: " << (this->ReportPasses ? "On" : "Off") << "\n";
}


int vtkSRStitcher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* subs = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* patches = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[2], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!subs || !patches || !surface)
  {
    vtkErrorMacro(<< "vtkSRStitcher needs the submeshes (port 0), the patch layout (port 1) and "
                     "the input surface (port 2)");
    return 0;
  }
  try
  {
    const srmesh::TriMesh input = srmesh::bridge::to_trimesh(surface);
    const srmesh::PatchLayout layout = srmesh::bridge::layout_from_polydata(patches);
    const std::vector<srmesh::Submesh> submeshes = srmesh::bridge::submeshes_from_polydata(subs);
    srmesh::StitchOptions options;
    options.mode = this->StitchMode == PAPER_STRIPS ? srmesh::StitchMode::PaperStrips
                                                    : srmesh::StitchMode::MergeMidCurve;
    options.project = this->ProjectOntoSurface != 0;
    options.relax.iterations = this->RelaxationIterations;
    options.relax.step = this->RelaxationStep;
    options.snap.threshold = this->SnapThreshold;
    options.snap.min_angle = this->SnapMinAngle;
    options.normal_fit.rounds = this->NormalFitRounds;
    options.bad_regions.band.iterations = this->BadRegionRounds;
    options.flip = this->RepairBadTriangles != 0;
    options.features.enabled = this->PreserveFeatures != 0;
    options.features.angle = this->FeatureAngle;
    options.check_invariants = this->CheckInvariants != 0;
    options.count_folded = this->ReportPasses != 0;
    options.progress = srmesh::bridge::progress_for(this);
    const srmesh::StitchResult r = srmesh::stitch_submeshes(input, layout, submeshes, options);
    output->ShallowCopy(srmesh::bridge::to_polydata(r.mesh));
    add_pass_fields(output->GetFieldData(), r, this->CheckInvariants != 0, this->ReportPasses != 0);
    output->GetCellData()->AddArray(srmesh::bridge::make_int_array("SegmentId", r.face_segment));
    srmesh::bridge::add_stitch_counts(output->GetFieldData(), r);
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
