// The remesher as a VTK pipeline (clean -> curvature -> segmentation -> patches -> fit ->
// stitch), shared by `srmesh remesh`, `srmesh compare` and the benchmarks.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;
class vtkSRClean;
class vtkSRCurvature;
class vtkSRPatchBuilder;
class vtkSRSegmentation;
class vtkSRStitcher;
class vtkSRSubdivisionFit;

namespace srmesh
{
namespace cli
{

struct RemeshSettings
{
  long target_vertices = 0; ///< 0: 30% of the cleaned input's vertices (unless sites > 0)
  long sites = 0;           ///< > 0: exactly this many sites, no calibration
  int levels = 1;
  int lloyd_iterations = 15;
  int seed = 1;
  bool paper_strips = false;
  int relax_iterations = 10;
  double snap_threshold = 0.008; ///< fraction of the bbox diagonal; 0 = no snapping
  bool repair = true;            ///< flips + last repairs of bad triangles
  bool features = true;          ///< keep sharp creases (stitch/features.h)
  double feature_angle = 45.0;   ///< dihedral angle of a feature edge, degrees
  /// Second pass for missed tips: when input vertices lie farther than this (fraction of the
  /// bbox diagonal) from the first result, sites are pinned at the farthest of them and the
  /// segmentation and later stages run again; the second result is kept when its one-sided
  /// Hausdorff distance is smaller and its vertex count still on target. 0 = one pass.
  double pin_threshold = 0.009;
  /// The filters' outputs must belong to the kept result (write_stages() will be called): a
  /// rejected pinned pass is then undone by running the kept settings again; otherwise only
  /// the kept result is (the default, cheaper).
  bool keep_stages = false;
  double density_floor = -1, density_exponent = -1, density_clamp = -1; ///< < 0: default
  bool progress_bars = false; ///< per-stage bars on stderr
  bool report = true;         ///< cleaning report and warnings on stderr
};

/// The filters of one run, kept so every stage's output can be inspected or written.
struct RemeshPipeline
{
  vtkSmartPointer<vtkSRClean> clean;
  vtkSmartPointer<vtkSRCurvature> curvature;
  vtkSmartPointer<vtkSRSegmentation> segmentation;
  vtkSmartPointer<vtkSRPatchBuilder> patches;
  vtkSmartPointer<vtkSRSubdivisionFit> fit;
  vtkSmartPointer<vtkSRStitcher> stitcher;
  /// The stitcher's output after the zero-area repair (null until the run is done).
  vtkSmartPointer<vtkPolyData> final_mesh;
  int sites = 0;          ///< sites of the final segmentation request
  int segments = 0;       ///< segments made (sites plus those added for disk segments)
  long target = 0;        ///< vertex target of the calibration (0 with exactly `sites`)
  int pinned = 0;         ///< sites pinned at missed tips in the kept result (0: first pass kept)
  double missed_before = 0; ///< largest distance of a cleaned-input vertex to the first pass's
                            ///< result, fraction of the diagonal (0 when pinning is off)
  double seconds = 0;     ///< wall time of the whole run
  double stage_seconds[6] = { 0, 0, 0, 0, 0, 0 }; ///< clean, curvature, segmentation (all
                                                  ///< runs), patches, fit, stitch
  vtkPolyData* result() const;
};

/// Runs the whole remesher on `input`. Throws Failure (usage errors for impossible settings,
/// processing errors with the failing filter's message).
RemeshPipeline run_remesh(vtkPolyData* input, const RemeshSettings& settings);

/// Repairs the zero-area triangles (2A <= 1e-12 diag^2) a stitched mesh can keep, without
/// changing the surface: an interior one by flipping its longest edge, one on the boundary by
/// removing it (its apex joins the boundary) or, for a flat ear, with its tip (points
/// renumbered). Returns `in` itself when nothing was repaired. `flipped` and `removed` count.
vtkSmartPointer<vtkPolyData> repair_zero_area(vtkPolyData* in, int& flipped, int& removed);

/// Writes clean.vtp, curvature.vtp, segments.vtp, patches.vtp, submeshes.vtp, remeshed.vtp.
void write_stages(const RemeshPipeline& p, const std::string& directory);

} // namespace cli
} // namespace srmesh
