#include "vtkSRRemesher.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include "remesh/remesh.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <map>

vtkStandardNewMacro(vtkSRRemesher);

struct vtkSRRemesher::StageOutputs
{
  std::map<std::string, vtkSmartPointer<vtkPolyData>> data;
};

// Every default comes from the core's option structs.
vtkSRRemesher::vtkSRRemesher()
  : Stages(new StageOutputs)
{
  const srmesh::RemeshOptions d;
  this->TargetVertices = static_cast<int>(d.target_vertices);
  this->NumberOfSites = static_cast<int>(d.sites);
  this->Levels = d.fit.levels;
  this->LloydIterations = d.segmentation.lloyd_iterations;
  this->Seed = static_cast<int>(d.segmentation.seed);
  this->DensityFloor = d.segmentation.density_floor;
  this->DensityExponent = d.segmentation.density_exponent;
  this->DensityClamp = d.segmentation.density_clamp;
  this->StitchMode =
    d.stitch.mode == srmesh::StitchMode::PaperStrips ? PAPER_STRIPS : MERGE_MID_CURVE;
  this->RelaxationIterations = d.stitch.relax.iterations;
  this->SnapThreshold = d.stitch.snap.threshold;
  this->NormalFitRounds = d.stitch.normal_fit.rounds;
  this->BadRegionRounds = d.stitch.bad_regions.band.iterations;
  this->RepairBadTriangles = d.stitch.flip;
  this->PreserveFeatures = d.stitch.features.enabled;
  this->FeatureAngle = d.stitch.features.angle;
  this->PinThreshold = d.pin_threshold;
  this->SamplingEdgeRatio = d.sampling_edge_ratio;
  this->NumberOfThreads = d.threads;
  this->Connectivity = d.connectivity == srmesh::Connectivity::SemiRegular ? SEMI_REGULAR : FREE;
  this->SetNumberOfOutputPorts(2);
}

vtkSRRemesher::~vtkSRRemesher() = default;

void vtkSRRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetVertices: " << this->TargetVertices << "\n";
  os << indent << "NumberOfSites: " << this->NumberOfSites << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "LloydIterations: " << this->LloydIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "DensityFloor: " << this->DensityFloor << "\n";
  os << indent << "DensityExponent: " << this->DensityExponent << "\n";
  os << indent << "DensityClamp: " << this->DensityClamp << "\n";
  os << indent << "StitchMode: "
     << (this->StitchMode == MERGE_MID_CURVE ? "MergeMidCurve" : "PaperStrips") << "\n";
  os << indent << "RelaxationIterations: " << this->RelaxationIterations << "\n";
  os << indent << "SnapThreshold: " << this->SnapThreshold << "\n";
  os << indent << "NormalFitRounds: " << this->NormalFitRounds << "\n";
  os << indent << "BadRegionRounds: " << this->BadRegionRounds << "\n";
  os << indent << "RepairBadTriangles: " << (this->RepairBadTriangles ? "On" : "Off") << "\n";
  os << indent << "PreserveFeatures: " << (this->PreserveFeatures ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "PinThreshold: " << this->PinThreshold << "\n";
  os << indent << "SamplingEdgeRatio: " << this->SamplingEdgeRatio << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Connectivity: " << (this->Connectivity == FREE ? "Free" : "SemiRegular")
     << "\n";
  os << indent << "KeepStages: " << (this->KeepStages ? "On" : "Off") << "\n";
}

vtkPolyData* vtkSRRemesher::GetStageOutput(const char* name)
{
  const auto it = this->Stages->data.find(name ? name : "");
  return it == this->Stages->data.end() ? nullptr : it->second.Get();
}

int vtkSRRemesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* base = vtkPolyData::GetData(outputVector, 1);
  this->Stages->data.clear();
  this->Notes.clear();
  try
  {
    srmesh::RemeshOptions o;
    o.target_vertices = this->TargetVertices;
    o.sites = this->NumberOfSites;
    o.fit.levels = this->Levels;
    o.segmentation.lloyd_iterations = this->LloydIterations;
    o.segmentation.seed = static_cast<std::uint64_t>(this->Seed);
    o.segmentation.density_floor = this->DensityFloor;
    o.segmentation.density_exponent = this->DensityExponent;
    o.segmentation.density_clamp = this->DensityClamp;
    o.stitch.mode = this->StitchMode == PAPER_STRIPS ? srmesh::StitchMode::PaperStrips
                                                     : srmesh::StitchMode::MergeMidCurve;
    o.stitch.relax.iterations = this->RelaxationIterations;
    o.stitch.snap.threshold = this->SnapThreshold;
    o.stitch.normal_fit.rounds = this->NormalFitRounds;
    o.stitch.bad_regions.band.iterations = this->BadRegionRounds;
    o.stitch.flip = this->RepairBadTriangles != 0;
    o.stitch.features.enabled = this->PreserveFeatures != 0;
    o.stitch.features.angle = this->FeatureAngle;
    o.pin_threshold = this->PinThreshold;
    o.sampling_edge_ratio = this->SamplingEdgeRatio;
    o.threads = this->NumberOfThreads;
    o.connectivity = this->Connectivity == SEMI_REGULAR ? srmesh::Connectivity::SemiRegular
                                                        : srmesh::Connectivity::Free;
    o.keep_stages = this->KeepStages != 0;
    o.progress = [this](const std::string& stage, double fraction) {
      this->SetProgressText(stage.c_str());
      this->UpdateProgress(fraction);
      return !this->GetAbortExecute();
    };
    const srmesh::RemeshResult r = srmesh::remesh(srmesh::bridge::to_trimesh(input), o);
    output->ShallowCopy(srmesh::bridge::remesh_to_polydata(r));
    if (!r.hierarchy.levels.empty())
    {
      base->ShallowCopy(srmesh::bridge::hierarchy_level_to_polydata(r.hierarchy, 0));
    }
    if (o.keep_stages)
    {
      for (const srmesh::bridge::StageOutput& s : srmesh::bridge::stages_to_polydata(r, input))
      {
        this->Stages->data[s.name] = s.data;
      }
    }
    this->NumberOfSitesUsed = r.sites;
    this->NumberOfSegments = r.segments;
    this->NumberOfPinnedSites = r.pinned;
    this->NumberOfFullRuns = r.full_runs;
    this->Seconds = r.seconds.total;
    for (const std::string& n : r.notes)
    {
      this->Notes += n + "\n";
    }
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
