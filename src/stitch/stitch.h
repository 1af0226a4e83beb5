// Stage 5: stitching the fitted submeshes into one mesh (paper section 4), then finishing it
// on the input surface (docs/stitching-repair.md).
#pragma once

#include "patch/patch_layout.h"
#include "stitch/finish.h"
#include "stitch/merge.h"

#include <vector>

namespace srmesh
{

/// Options of stitching: how the submeshes are joined, and the options of the finishing passes
/// (FinishOptions: relax, flip, flips, snap, far_edges, second_snap, features, ...).
struct StitchOptions : FinishOptions
{
  StitchMode mode = StitchMode::MergeMidCurve;
  /// Project every vertex of the result onto the input surface (boundary vertices onto the
  /// input boundary) before the finish. Default on; the feature-preserving finish needs it.
  bool project = true;
  /// 2 or more: the feature-preserving finish runs on a second thread; 1: after the plain one.
  /// The result is the same. Default 2.
  int threads = 2;
};

/// The finished mesh and what the passes did (FinishResult), and how the submeshes were joined.
struct StitchResult : FinishResult
{
  int merged_vertices = 0;        ///< submesh vertices merged with a neighbour's
  int strip_faces = 0;            ///< faces made by the Q/R rule
  int corner_faces = 0;           ///< faces closing the holes at corners
  /// With FinishOptions::keep_connectivity: per vertex of `mesh`, its place on the base mesh
  /// (MergeResult::base; empty when the merge could not give it).
  std::vector<BaseCoordinate> base;
};

/// Merges the submeshes into one mesh with the input's topology, projects it onto the input and
/// runs both finishes (the feature-preserving one on a second thread), keeping the one
/// prefer_features picks. `result.passes` lists the steps: merge_submeshes, project_onto_input,
/// the kept finish's passes, prefer_features (1 when the feature finish was kept). Throws
/// ProcessingError when the submeshes do not fit together (never returns a broken mesh).
StitchResult stitch_submeshes(const TriMesh& input, const PatchLayout& layout,
  const std::vector<Submesh>& submeshes, const StitchOptions& options = {});

} // namespace srmesh
