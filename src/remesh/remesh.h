// The whole remesher: curvature -> segmentation -> patches -> fitting -> stitching, with the
// number of sites chosen so the output has a requested number of vertices.
#pragma once

#include "fit/subdivision_fit.h"
#include "patch/patch_builder.h"
#include "segment/segmentation.h"
#include "stitch/stitch.h"

#include <functional>
#include <string>

namespace srmesh
{

/// Vertex count of the stitched mesh the layout gives after `levels` Loop levels (exact: the
/// layout is conforming, so it is the vertex count of its control mesh refined `levels` times).
long predicted_vertices(const PatchLayout& layout, int levels);
/// Vertices of `control` (used ones) after `levels` Loop refinements: V' = V + E, E' = 2E + 3F,
/// F' = 4F per level.
long predicted_refined_vertices(const TriMesh& control, int levels);
/// Vertices of the submeshes when none are shared (the paper's strips keep every submesh's
/// boundary apart): each patch with n sides is a fan of n triangles refined `levels` times.
long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels);

/// First guess of the number of sites for a target vertex count: a closed layout has about
/// 3 control vertices per site, and every Loop level multiplies the vertex count by about 4.
int initial_sites_for_target(long target_vertices, int levels);

struct TargetedSegmentation
{
  Segmentation segmentation;
  PatchLayout layout;
  int sites_requested = 0; ///< m given to the last segmentation run
  long predicted_vertices = 0;
  int runs = 0;            ///< segmentation runs made (1 or 2)
};

/// Segments with a number of sites chosen for `target_vertices` output vertices: segment with
/// the first guess, predict the output size from the layout, correct m once when the
/// prediction is off by more than `tolerance` (relative).
TargetedSegmentation segment_for_target(const TriMesh& mesh, long target_vertices, int levels,
  SegmentationOptions seg_options, const PatchOptions& patch_options, double tolerance = 0.04);

struct RemeshOptions
{
  long target_vertices = 0;  ///< 0: 30% of the input's used vertices (ignored when sites > 0)
  int sites = 0;             ///< > 0: use exactly this many sites (no calibration)
  int levels = 1;            ///< Loop levels per patch
  int lloyd_iterations = 15;
  std::uint64_t seed = 1;
  SegmentationOptions segmentation; ///< density options etc. (sites/iterations/seed overridden)
  PatchOptions patches;
  FitOptions fit;                   ///< levels overridden
  StitchOptions stitch;
  /// Called with the stage name and its progress in [0,1]; return false to abort.
  std::function<bool(const std::string& stage, double fraction)> progress;
};

struct RemeshResult
{
  TriMesh mesh;
  Segmentation segmentation;
  PatchLayout layout;
  std::vector<Submesh> submeshes;
  StitchResult stitch;
  int sites_requested = 0;
  double seconds_segmentation = 0, seconds_patches = 0, seconds_fit = 0, seconds_stitch = 0;
};

/// Runs every stage on `mesh` (which must be a manifold triangle mesh; clean it first).
RemeshResult remesh(const TriMesh& mesh, const RemeshOptions& options);

} // namespace srmesh
