// The finishing passes of stitching, run on the merged mesh once it lies on the input: the
// plain finish and the feature-preserving finish, each a fixed list of named passes, and the
// choice between their results. docs/stitching-repair.md lists the passes in order and what
// each guarantees.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/bad_regions.h"
#include "stitch/boundary.h"
#include "stitch/feature_band.h"
#include "stitch/feature_constraints.h"
#include "stitch/feature_flips.h"
#include "stitch/far_edges.h"
#include "stitch/flips.h"
#include "stitch/relaxation.h"
#include "stitch/repair.h"
#include "stitch/normal_fit.h"
#include "stitch/snapping.h"
#include "stitch/unfold.h"

#include <string>
#include <vector>

namespace srmesh
{

class SurfaceProjector;

/// Options of the feature-preserving finish (docs/features.md).
struct FeatureOptions
{
  /// Enable the feature-preserving finish. Default on.
  bool enabled = true;
  /// Dihedral angle (degrees between face normals) above which an input edge is a feature.
  /// Default 45.
  double angle = 45.0;
  /// A feature vertex where its line turns by more than this (degrees) is a corner. Default 60.
  double corner_angle = 60.0;
  /// Which feature lines the output reproduces, and how far its paths may stray.
  ChainOptions chains;
  /// The first flip pass improves triangles whose smallest angle is below
  /// max(this, FinishOptions::flips.max_min_angle) degrees. Default 30.
  double flip_angle = 30.0;
  /// Smooth vertices almost on a line edge join the line (absorb_flat_apexes).
  FlatApexOptions flat_apexes;
  /// A snapped smooth vertex goes back where it was when one of its triangles then has a
  /// smallest angle under this (degrees): it was snapped onto a point next to a line. Default 10.
  double snap_undo_angle = 10.0;
  /// The last constrained vertex moves (optimize_with_features). Default: triangles under 30
  /// degrees, 8 passes.
  OptimizeOptions optimize{ 30.0, 8 };
  /// Local remeshing of the band around the lines (remesh_feature_band); iterations = 0
  /// turns it off.
  FeatureBandOptions band;
};

/// The project's acceptance targets, as score_finish counts them.
struct FinishTargets
{
  double mean_quality = 0.85;     ///< mean shape quality at least this
  double min_angle = 10.0;        ///< smallest angle at least this (degrees)
  double bad_angle = 30.0;        ///< a triangle with a smallest angle under this is bad
  double max_bad_pct = 2.0;       ///< at most this share of bad triangles (%)
  double max_distance_pct = 1.5;  ///< largest input-vertex distance, % of the bbox diagonal
  double min_regular_pct = 70.0;  ///< at least this share of regular vertices (%)
};

/// How the feature-preserving finish is chosen over the plain one (prefer_features).
struct FinishChoice
{
  FinishTargets targets;
  /// On a tie in targets missed, the feature finish wins when its distance is below this
  /// fraction of the plain one's. Default 0.8.
  double distance_win = 0.8;
  /// and loses when its distance is above this fraction of the plain one's. Default 1.1.
  double distance_loss = 1.1;
};

/// Options of both finishes. Every pass's defaults are in its own options struct.
struct FinishOptions
{
  /// Tangential relaxation (connectivity kept). Default: 10 sweeps, step 0.5. Passes that relax
  /// again use half the sweeps (at least one).
  RelaxOptions relax;
  /// The connectivity repairs: flips, vertex moves, far-edge flips and the local repair.
  /// Default on.
  bool flip = true;
  /// Keep the merged mesh's connectivity: only vertex moves (relaxation, snapping, the vertex
  /// moves of the repairs, the degenerate-triangle moves; in the feature finish the moves
  /// onto and along the lines); no flip, split, collapse or removal. The semi-regular output
  /// needs it. Default off.
  bool keep_connectivity = false;
  /// With keep_connectivity, stitch_submeshes runs relax.iterations times this many sweeps: no
  /// flip shapes the triangles, the relaxation alone does (at 30%, 1 level: Qavg of the kitten
  /// 0.887 -> 0.899, face 0.871 -> 0.891, horse 0.889 -> 0.902 from 10 to 30 sweeps;
  /// docs/semi-regular.md). Default 3.
  int keep_connectivity_relax_factor = 3;
  /// The first flip pass; the later flip passes use min(max_min_angle, last_flip_angle).
  FlipOptions flips;
  /// Angle (degrees) of the flip pass after snapping: only the worst triangles, since flips
  /// after snapping cost regularity. Default 10.
  double last_flip_angle = 10.0;
  /// Vertex moves after the last flips (optimize_bad_triangles).
  OptimizeOptions optimize;
  /// Snapping onto input points the surface misses (snap_to_missed_points).
  SnapOptions snap;
  /// With `flip`: error-driven flips of edges far from the input (flip_far_edges).
  FarEdgeOptions far_edges;
  /// With `flip`, in the plain finish: local remeshing around the triangles still bad after
  /// the flips (remesh_bad_regions); the snapped flags follow its renumbering.
  /// `band.iterations` 0 turns it off.
  BadRegionOptions bad_regions;
  /// With `flip`: the local repair of the triangles still bad (repair_bad_triangles). Its
  /// `fixed` is set by the finish (the snapped vertices).
  RepairOptions repair;
  /// With `flip`: after the repair, the points still missed by more than
  /// `snap.partial_threshold` are snapped once more and the repair runs again. Default on.
  bool second_snap = true;
  /// The second snap moves at most max(second_snap_min, vertices / second_snap_vertices)
  /// vertices. Defaults 5 and 200 (0.5 % of the vertices).
  int second_snap_min = 5;
  int second_snap_vertices = 200;
  /// In the repair after the second snap, snapped vertices may shift this fraction of their
  /// mean edge per round in their tangent plane. Default 0.2.
  double second_repair_fixed_radius = 0.2;
  /// Vertices move along their normals to lower the chord error of a coarse mesh
  /// (fit_along_normals; both finishes, vertex moves only, the feature vertices held).
  /// `rounds` 0 disables.
  NormalFitOptions normal_fit;
  /// With keep_connectivity no repair follows the second fit (before the unfolding): its moves
  /// keep every smallest angle at min(max(this, normal_fit.min_angle), before); 20 degrees is
  /// the semi-regular output's target (issue 15). Default 20.
  double keep_connectivity_fit_angle = 20.0;
  /// Triangles folded against the input, on the wrong side of a thin part, move back
  /// (unfold_against_input; both finishes, vertex moves only, the feature vertices held).
  /// `rounds` 0 disables.
  UnfoldOptions unfold;
  /// The pleats left after the unfolding (flip_folded_edges; with `flip`, and not with
  /// keep_connectivity).
  FoldFlipOptions fold_flips;
  /// Slivers over boundary edges (absorb_boundary_apexes).
  BoundaryApexOptions boundary_apexes;
  /// Boundary edges across holes of the input (split_far_boundary_edges).
  HoleChordOptions hole_chords;
  /// Feature lines (sharp creases) of the input are reproduced by output edge chains and the
  /// relaxation keeps to them (the feature-preserving finish). Default on.
  FeatureOptions features;
  /// The choice between the two finishes.
  FinishChoice choice;
  /// Check the invariants (manifold, orientation, Euler characteristic, boundary loops) after
  /// every pass and throw ProcessingError naming the pass that broke one. Always on in Debug
  /// builds. Default off.
  bool check_invariants = false;
  /// Count after every pass the triangles folded against the input (count_folded_against,
  /// PassReport::folded); never changes the mesh. Also on with check_invariants. Default off.
  bool count_folded = false;
  /// Keep a copy of the mesh after every pass in FinishResult::pass_meshes (`srmesh remesh
  /// --keep-stages`). Default off.
  bool keep_pass_meshes = false;
  ProgressCallback progress;
};

/// What one pass did: its name and the number of elements it changed (moves, flips, splits,
/// snaps, triangles dropped; for a relaxation, the moves it rejected), and the triangles of the
/// mesh folded against the input after it.
struct PassReport
{
  std::string name;
  int count = 0;
  /// Triangles folded against the input after the pass (count_folded_against); -1 when not
  /// measured (FinishOptions::count_folded and check_invariants off).
  int folded = -1;
  /// Wall time of the pass (seconds), without the checks and counts made after it.
  double seconds = 0.0;
};

/// A mesh being finished, the segment of each of its faces (which follows face edits) and what
/// the passes did.
struct FinishResult
{
  TriMesh mesh;
  std::vector<int> face_segment;  ///< segment of each face (-1 for strip and corner faces)
  int relax_rejected_moves = 0;
  int flips = 0;                  ///< edges flipped to improve bad triangles
  SnapResult snap;
  RepairResult repair;            ///< the last local repair of bad triangles
  int far_edge_flips = 0;         ///< edges flipped because they ran far from the input
  int far_edge_splits = 0;        ///< and split (one vertex each)
  int normal_fit_moves = 0;       ///< vertex moves along the normals (fit_along_normals)
  int unfold_moves = 0;           ///< vertices moved back from the wrong side (unfold_against_input)
  int fold_flips = 0;             ///< edges of folded triangles flipped (flip_folded_edges)
  int unprojected_fixes = 0;      ///< vertices moved off the surface to undo a zero-area triangle
  int feature_chains = 0;         ///< input feature lines reproduced by an output edge chain
  int feature_chains_skipped = 0; ///< feature lines too short or without an output path
  int feature_vertices = 0;       ///< output vertices on feature lines (corners included)
  bool features_used = false;     ///< the feature-preserving finish was kept (prefer_features)
  int band_splits = 0;            ///< feature band remeshing (remesh_feature_band): edge splits,
  int band_collapses = 0;         ///< collapses
  int band_flips = 0;             ///< and valence flips
  int boundary_apexes = 0;        ///< slivers over boundary edges dropped (absorb_boundary_apexes)
  int boundary_splits = 0;        ///< chords across holes split or dropped (split_far_boundary_edges)
  std::vector<PassReport> passes; ///< every pass run, in order
  /// With FinishOptions::keep_pass_meshes: the mesh after each of `passes`, in order.
  std::vector<TriMesh> pass_meshes;
  int invariant_checks = 0;       ///< passes after which the invariants were checked
};

/// The plain finish of `r.mesh` (already projected onto the projector's surface, the input):
/// relax, flip, relax, snap, relax around the snaps, the last flips and vertex moves, far-edge
/// flips, the local repair, the second snap and repair, the unfolding, the boundary passes and
/// the zero-area safety net.
void finish_plain(
  FinishResult& r, const SurfaceProjector& projector, const FinishOptions& options);

/// The same passes with feature constraints (constrained relaxation, the feature band, flips
/// that never cut a line, the local repair without flips, the unfolding with the feature
/// vertices held). Returns false and leaves `r.mesh`
/// untouched when the finish is off or `input` has no feature line the output can follow
/// (`r.feature_chains` and `r.feature_chains_skipped` are set all the same).
bool finish_with_features(FinishResult& r, const TriMesh& input, const SurfaceProjector& projector,
  const FinishOptions& options);

/// How good a finished mesh is, in the terms of the acceptance targets: mean shape quality,
/// smallest angle, share of bad triangles, largest distance from an input vertex to the mesh
/// (% of the input's bounding-box diagonal) and regular vertices; `failures` counts the
/// targets missed.
struct FinishScore
{
  double mean_quality = 0;
  double min_angle = 0;
  double pct_under_30 = 0;        ///< share of triangles under FinishTargets::bad_angle (%)
  double max_distance_pct = 0;
  double regular_pct = 0;
  int failures = 0;
};
FinishScore score_finish(const TriMesh& input, const TriMesh& mesh,
  const FinishTargets& targets = {});

/// The feature-preserving finish is kept over the plain one when it misses fewer targets; on a
/// tie when its distance is below `distance_win` x the plain one's, not when it is above
/// `distance_loss` x, else when its mean quality is not lower.
bool prefer_features(const FinishScore& feat, const FinishScore& plain,
  const FinishChoice& choice = {});

} // namespace srmesh
