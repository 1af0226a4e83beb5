#include "remesh_pipeline.h"

#include "clean_report.h"
#include "cli.h"
#include "progress.h"

#include "remesh/remesh.h"

#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>

namespace srmesh
{
namespace cli
{
namespace
{
// The control mesh a patch builder produced, as a core mesh (for the vertex-count prediction).
TriMesh control_of(vtkPolyData* patches)
{
  TriMesh m;
  m.points.resize(patches->GetNumberOfPoints());
  for (vtkIdType i = 0; i < patches->GetNumberOfPoints(); ++i)
  {
    double p[3];
    patches->GetPoint(i, p);
    m.points[i] = Vec3(p[0], p[1], p[2]);
  }
  auto it = vtk::TakeSmartPointer(patches->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      m.faces.push_back(
        { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    }
  }
  return m;
}

// Fan triangles (= sides) of every patch, from the patch builder's SegmentId cell array.
std::vector<int> sides_per_patch(vtkPolyData* patches)
{
  std::vector<int> sides;
  vtkDataArray* seg = patches->GetCellData()->GetArray("SegmentId");
  if (!seg)
  {
    throw processing_error("the patch layout has no SegmentId cell array");
  }
  const vtkIdType first_poly = patches->GetNumberOfVerts() + patches->GetNumberOfLines();
  for (vtkIdType c = 0; c < patches->GetNumberOfPolys(); ++c)
  {
    const int s = static_cast<int>(seg->GetTuple1(first_poly + c));
    if (s >= 0)
    {
      if (s >= static_cast<int>(sides.size()))
      {
        sides.resize(s + 1, 0);
      }
      ++sides[s];
    }
  }
  return sides;
}

using clock = std::chrono::steady_clock;
double since(clock::time_point t)
{
  return std::chrono::duration<double>(clock::now() - t).count();
}

void timed_run(vtkAlgorithm* a, const char* label, bool bars, double& seconds,
  ExitCode code = kProcessing)
{
  const auto t = clock::now();
  ProgressBar bar(a, label, bars);
  run(a, code);
  seconds += since(t);
}
} // namespace

vtkPolyData* RemeshPipeline::result() const
{
  return stitcher->GetOutput();
}

RemeshPipeline run_remesh(vtkPolyData* input, const RemeshSettings& s)
{
  RemeshPipeline p;
  const auto t_start = clock::now();
  p.clean = vtkSmartPointer<vtkSRClean>::New();
  p.clean->SetInputData(input);
  if (!s.clean)
  {
    p.clean->OrientOff();
  }
  // Nothing usable left after cleaning is an input error.
  timed_run(p.clean, "clean", false, p.stage_seconds[0], kInput);
  if (s.report)
  {
    print_clean_report(p.clean, std::cerr);
  }
  const long used = p.clean->GetOutput()->GetNumberOfPoints();
  const bool has_sites = s.sites > 0;
  const long target = s.target_vertices > 0 ? s.target_vertices : std::max(4L, std::lround(0.3 * used));
  if (s.target_vertices > 0 && target > 4L * used * (1L << (2 * s.levels)))
  {
    throw usage_error("--target-vertices " + std::to_string(target) + " is far above what " +
      std::to_string(s.levels) + " level(s) can give from " + std::to_string(used) +
      " input vertices");
  }
  // Memory guard, before anything is allocated: about 3 * 4^L output vertices per site.
  const double expected = has_sites ? 3.0 * std::pow(4.0, s.levels) * s.sites : double(target);
  if (expected > 5e7)
  {
    throw usage_error("the output would have about " +
      std::to_string(static_cast<long long>(expected)) +
      " vertices (over 50 million, several GB): lower --levels or the target");
  }

  p.curvature = vtkSmartPointer<vtkSRCurvature>::New();
  p.curvature->SetInputConnection(p.clean->GetOutputPort());
  p.segmentation = vtkSmartPointer<vtkSRSegmentation>::New();
  p.segmentation->SetInputConnection(p.curvature->GetOutputPort());
  p.segmentation->SetLloydIterations(s.lloyd_iterations);
  p.segmentation->SetSeed(s.seed);
  if (s.density_floor >= 0)
  {
    p.segmentation->SetDensityFloor(s.density_floor);
  }
  if (s.density_exponent > 0)
  {
    p.segmentation->SetDensityExponent(s.density_exponent);
  }
  if (s.density_clamp > 0)
  {
    p.segmentation->SetDensityClamp(s.density_clamp);
  }
  p.patches = vtkSmartPointer<vtkSRPatchBuilder>::New();
  p.patches->SetInputConnection(p.segmentation->GetOutputPort());
  p.fit = vtkSmartPointer<vtkSRSubdivisionFit>::New();
  p.fit->SetInputConnection(0, p.patches->GetOutputPort());
  p.fit->SetInputConnection(1, p.segmentation->GetOutputPort());
  p.fit->SetLevels(s.levels);
  p.stitcher = vtkSmartPointer<vtkSRStitcher>::New();
  p.stitcher->SetInputConnection(0, p.fit->GetOutputPort());
  p.stitcher->SetInputConnection(1, p.patches->GetOutputPort());
  p.stitcher->SetInputConnection(2, p.segmentation->GetOutputPort());
  p.stitcher->SetStitchMode(s.paper_strips ? vtkSRStitcher::PAPER_STRIPS : vtkSRStitcher::MERGE_MID_CURVE);
  p.stitcher->SetRelaxationIterations(s.relax_iterations);
  p.stitcher->SetSnapThreshold(s.snap_threshold);
  p.stitcher->SetRepairBadTriangles(s.repair);

  timed_run(p.curvature, "curvature", s.progress_bars, p.stage_seconds[1]);
  // Sites: exactly `sites`, or calibrated to the target: segment with the first guess,
  // predict the output size from the patch layout (exact: V' = V + E per Loop level), correct
  // once. A segmentation the patch builder cannot turn into a valid layout is drawn again from
  // the next seed (at most three times), with a warning.
  int sites = has_sites ? static_cast<int>(s.sites) : initial_sites_for_target(target, s.levels);
  int retries = 0;
  for (int round = 0; round < (has_sites ? 1 : 2); ++round)
  {
    sites = static_cast<int>(std::min<long>(sites, used));
    p.segmentation->SetNumberOfSites(sites);
    timed_run(p.segmentation, "segmentation", s.progress_bars, p.stage_seconds[2]);
    try
    {
      timed_run(p.patches, "patches", s.progress_bars, p.stage_seconds[3]);
    }
    catch (const Failure& f)
    {
      if (++retries > 3)
      {
        throw;
      }
      if (s.report)
      {
        std::cerr << "remesh: warning: " << f.what() << "; segmenting again with seed "
                  << s.seed + retries << "\n";
      }
      p.segmentation->SetSeed(s.seed + retries);
      --round;
      continue;
    }
    if (has_sites)
    {
      break;
    }
    const long predicted = s.paper_strips
      ? predicted_unshared_vertices(sides_per_patch(p.patches->GetOutput()), s.levels)
      : predicted_refined_vertices(control_of(p.patches->GetOutput()), s.levels);
    const double ratio = double(target) / double(std::max(1L, predicted));
    if (std::abs(ratio - 1.0) <= 0.04)
    {
      break;
    }
    const int next = static_cast<int>(std::lround(sites * ratio));
    if (next == sites || next < 1)
    {
      break;
    }
    sites = next;
  }
  p.sites = sites;
  timed_run(p.fit, "fitting", s.progress_bars, p.stage_seconds[4]);
  timed_run(p.stitcher, "stitching", s.progress_bars, p.stage_seconds[5]);
  p.seconds = since(t_start);
  return p;
}

void write_stages(const RemeshPipeline& p, const std::string& dir)
{
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
  {
    throw processing_error("cannot create '" + dir + "': " + std::strerror(errno));
  }
  write_mesh(p.clean->GetOutput(), dir + "/clean.vtp");
  write_mesh(p.curvature->GetOutput(), dir + "/curvature.vtp");
  write_mesh(p.segmentation->GetOutput(), dir + "/segments.vtp");
  write_mesh(p.patches->GetOutput(), dir + "/patches.vtp");
  write_mesh(p.fit->GetOutput(), dir + "/submeshes.vtp");
  write_mesh(p.result(), dir + "/remeshed.vtp");
}

} // namespace cli
} // namespace srmesh
