// `srmesh remesh` and `srmesh compare` run the core remesher (srmesh::remesh, src/remesh/)
// through this adapter: VTK data in and out, progress bars and notes on stderr, the core's
// errors as the program's exit codes.
#pragma once

#include "remesh/remesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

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

/// The files write_stages() writes, in order.
const std::vector<std::string>& stage_file_names();
/// Checks `directory` for write_stages() before any work: creates it when missing (its parent
/// must exist; a failed run removes it again while empty), and throws a usage error when it
/// cannot be made or written, or already holds one of the stage files or an input file
/// (nothing is overwritten).
void prepare_stage_directory(const std::string& directory);
/// Writes clean.vtp, curvature.vtp, segments.vtp, patches.vtp, submeshes.vtp, remeshed.vtp,
/// stitch-passes/NN-<pass>.vtp (the mesh after each stitching pass) and stitch-passes/passes.tsv
/// (pass, name, count, folded triangles against the cleaned input) of a run made with
/// options.keep_stages into `directory` (see prepare_stage_directory).
void write_stages(const RemeshRun& run, const std::string& directory);

} // namespace cli
} // namespace srmesh
