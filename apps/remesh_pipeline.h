// `srmesh remesh` and `srmesh compare` run the core remesher (srmesh::remesh, src/remesh/)
// through this adapter: VTK data in and out, progress bars and notes on stderr, the core's
// errors as the program's exit codes.
#pragma once

#include "remesh/remesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace srmesh
{
namespace cli
{

/// One remesh run and its VTK views.
struct RemeshRun
{
  RemeshResult core;
  vtkSmartPointer<vtkPolyData> input;   ///< the mesh as read
  vtkSmartPointer<vtkPolyData> cleaned; ///< the cleaned input (vtkSRClean's output)
  vtkSmartPointer<vtkPolyData> mesh;    ///< the result (vtkSRRemesher's output)
  vtkPolyData* result() const { return mesh; }
};

/// Runs the remesher on `input` with `options`; per-stage progress bars on stderr with `bars`,
/// the cleaning report and the run's notes ("remesh: ...") with `report`. Throws Failure:
/// kInput when nothing usable is left after cleaning, kUsage for impossible settings,
/// kProcessing when the remeshing failed.
RemeshRun run_remesh(vtkPolyData* input, RemeshOptions options, bool bars = false,
  bool report = true);

/// Writes clean.vtp, curvature.vtp, segments.vtp, patches.vtp, submeshes.vtp and remeshed.vtp
/// of a run made with options.keep_stages into `directory` (created when missing).
void write_stages(const RemeshRun& run, const std::string& directory);

} // namespace cli
} // namespace srmesh
