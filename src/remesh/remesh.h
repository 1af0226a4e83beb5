// The whole method as one call: clean -> curvature -> segmentation -> patches -> fit -> stitch,
// with the site count calibrated to a vertex target, new seeds when a segmentation fails,
// a pinned second pass for missed tips, the zero-area repair and the final validity check.
// `srmesh remesh`, vtkSRRemesher and the benchmarks all run this.
#pragma once

#include "clean/clean.h"
#include "curvature/curvature.h"
#include "fit/subdivision_fit.h"
#include "patch/patch_builder.h"
#include "remesh/calibration.h"
#include "remesh/hierarchy.h"
#include "remesh/missed_points.h"
#include "remesh/zero_area.h"
#include "segment/segmentation.h"
#include "stitch/stitch.h"

#include <functional>
#include <string>
#include <vector>

namespace srmesh
{

/// Progress of the whole run: the stage running ("clean", "curvature", "segmentation",
/// "patches", "fitting", "stitching") and the fraction of the whole run done, in [0, 1].
/// Returning false aborts the run (remesh() throws Aborted).
using RemeshProgress = std::function<bool(const std::string& stage, double fraction)>;

/// What the output's connectivity may be (RemeshOptions::connectivity).
enum class Connectivity
{
  /// The finishing passes may flip, split and collapse edges for better triangles: the output
  /// has no subdivision hierarchy.
  Free = 0,
  /// The output is the fit.levels-fold 1-to-4 split of the base mesh (the patch fans), and
  /// RemeshResult::hierarchy holds every level; stitching only moves vertices.
  SemiRegular = 1,
};

/// Every setting of the remesher, with its default; the CLI's help and vtkSRRemesher read
/// their defaults from here.
struct RemeshOptions
{
  /// Vertices wanted in the output; 0: `default_target_fraction` of the cleaned input's
  /// vertices. The site count is calibrated to it from the patch layout (exact: V' = V + E per
  /// Loop level) in up to `calibration_rounds` segmentations.
  long target_vertices = 0;
  double default_target_fraction = 0.3;
  /// > 0: exactly this many sites, no calibration (target_vertices is ignored).
  long sites = 0;
  /// Calibration stops when the predicted vertex count is within this fraction of the target.
  double calibration_tolerance = 0.04;
  int calibration_rounds = 3;
  /// A segmentation whose later stages fail (no valid layout, a fit or stitch failure, an
  /// invalid output) is drawn again from the next seed, at most this many times.
  int max_seed_retries = 3;
  /// Second pass for missed tips: when input vertices lie farther than this (fraction of the
  /// bounding-box diagonal) from the first result, sites are pinned at the farthest of them and
  /// stages 3-5 run again (up to `pin_rounds` times); a pinned result is kept when it lowers the
  /// two-sided Hausdorff distance by a tenth. 0 = one pass. Ignored with paper strips.
  double pin_threshold = 0.009;
  int pin_rounds = 2;
  /// Bound on the fit + stitch runs of one call: pinned passes are tried only while the runs so
  /// far (the first pass and its failed seeds included) stay under it. Seed retries are bounded
  /// by max_seed_retries alone (a result beats none).
  int max_full_runs = 3;
  /// A pinned pass is tried only when the first result's two-sided Hausdorff distance is above
  /// this fraction of the diagonal.
  double pin_worthwhile = 0.012;
  /// Resampling before the segmentation: input edges longer than this fraction of the output's
  /// edge length (of equilateral triangles with the target's vertex count over the input's
  /// area) are split, and planar regions flipped to Delaunay, without moving the surface
  /// (mesh/refine.h). The segmentation, patches, fit and stitch then work on that sampling, so
  /// a coarse or sliver input triangulation does not shape the segments. 0 = off; not used
  /// with exact sites or paper strips.
  double sampling_edge_ratio = 2.0;
  /// Free, or SemiRegular: stitching keeps the merged connectivity
  /// (FinishOptions::keep_connectivity), the zero-area repair does not run (a segmentation
  /// whose result has a zero-area triangle is drawn again), and the levels are returned. Not
  /// with paper strips. Default Free.
  Connectivity connectivity = Connectivity::Free;
  /// Refuses (InvalidParameter) runs whose output would have more triangles than this.
  double max_output_triangles = 1e7;
  /// Keep the stage results of the kept pass in RemeshResult::stages, and the mesh after every
  /// stitching pass in RemeshResult::stitch.pass_meshes (for inspection / files).
  bool keep_stages = false;
  /// Worker threads of the fit, the snapping and distance queries and the two finishes (0: all
  /// hardware threads). The output does not depend on it.
  int threads = 0;

  /// The stages' own options. The driver sets segmentation.sites, segmentation.pinned_sites,
  /// segmentation.curvature_density and segmentation.crease_angle (the creases the stitcher
  /// keeps, stitch.features.angle, or 0 without features: they are not curvature to adapt to).
  /// fit.levels is the number of Loop levels; segmentation.seed the first seed.
  CleanOptions clean;
  CurvatureOptions curvature;
  SegmentationOptions segmentation;
  PatchOptions patches;
  FitOptions fit;
  StitchOptions stitch;

  RemeshProgress progress;
  /// Called once the input is cleaned, before the later stages (e.g. to report the cleaning).
  std::function<void(const CleanResult&)> cleaned;
  /// Receives the run's notes as they happen (seed retries, the pinned pass, repairs, a vertex
  /// count far off the target); they are also in RemeshResult::notes.
  std::function<void(const std::string&)> log;
};

/// Wall-clock seconds per stage, summed over every pass that ran.
struct RemeshSeconds
{
  double clean = 0, curvature = 0, sampling = 0, segmentation = 0, patches = 0, fit = 0, stitch = 0;
  double total = 0;
};

/// The process's peak resident memory in MB (getrusage) when each stage last ended. Peaks only
/// grow, so the first stage whose figure reaches the last one is where the peak was reached
/// (diagnostics for the benchmarks; 0 for a stage that did not run).
struct RemeshMemory
{
  double clean = 0, curvature = 0, sampling = 0, segmentation = 0, patches = 0, fit = 0, stitch = 0;
};

/// The stage results of the kept pass (with RemeshOptions::keep_stages).
struct RemeshStages
{
  CurvatureResult curvature;
  TriMesh sampled;                     ///< the surface stages 3-5 ran on (see sampling_edge_ratio)
  Segmentation segmentation;
  PatchLayout layout;
  std::vector<Submesh> submeshes;
};

struct RemeshResult
{
  TriMesh mesh;                  ///< the remeshed surface (valid: check_output_mesh passed)
  std::vector<int> face_segment; ///< segment of each face (-1 for strip and corner faces)
  CleanResult clean;             ///< the cleaned input (stages 3-5 ran on its resampling)
  int sampled_points = 0;        ///< points of the resampled input (= cleaned when no split)
  int sites = 0;                 ///< sites of the kept segmentation request
  int segments = 0;              ///< segments made (sites plus those the disk rule added)
  long target = 0;               ///< vertex target (0 with exact sites)
  int seed = 1;                  ///< seed of the kept segmentation
  int pinned = 0;                ///< sites pinned at missed tips in the kept result
  /// Largest distance of a cleaned-input vertex to the first result, fraction of the diagonal
  /// (0 when pinning is off).
  double missed_before = 0;
  int segmentations = 0;         ///< segmentation + patch layout runs
  int full_runs = 0;             ///< fit + stitch runs (single-pass equivalents of stages 4-5)
  /// The kept pass's stitching counts; its mesh (before the zero-area repair) and face data
  /// only with RemeshOptions::keep_stages.
  StitchResult stitch;
  ZeroAreaRepair zero_area;
  RemeshSeconds seconds;
  RemeshMemory peak_mb;
  std::vector<std::string> notes;
  RemeshStages stages;           ///< filled with RemeshOptions::keep_stages
  /// With Connectivity::SemiRegular: the base mesh and every level, the last one `mesh`.
  SemiRegularHierarchy hierarchy;
};

/// Remeshes `input`. Throws InvalidInput when nothing usable is left after cleaning, when it has
/// over 1000 components, or when most of its triangles have zero area at the scale of its
/// bounding box (stray vertices far from the rest: no output could pass the validity check),
/// InvalidParameter for impossible settings (a target far above what the levels can give, an
/// output over max_output_triangles), ProcessingError when every seed failed (with the last
/// stage's message), Aborted when `progress` asked to stop.
RemeshResult remesh(const TriMesh& input, const RemeshOptions& options = {});

} // namespace srmesh
