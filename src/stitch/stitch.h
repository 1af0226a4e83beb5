// Stage 5: stitching the fitted submeshes into one mesh (paper section 4).
#pragma once

#include "patch/patch_layout.h"
#include "stitch/features.h"
#include "stitch/relax.h"
#include "stitch/snap.h"

#include <vector>

namespace srmesh
{

enum class StitchMode
{
  /// Both submesh boundaries of a shared arc are brought onto their mid-curve and the matched
  /// vertices merged (the layout is conforming, so every strip has L1 == L2 and the Q/R rule
  /// degenerates to merging). Watertight, no strip triangles: the default.
  MergeMidCurve = 0,
  /// The paper's letter: submesh boundaries stay apart; each strip S1S2S3S4 is triangulated by
  /// the Q/R rule (direct, between and remained faces, eq. 9-10) and the holes left at the
  /// corners are closed by corner faces. Kept for comparison: it makes slivers (README).
  PaperStrips = 1,
};

struct StitchOptions
{
  StitchMode mode = StitchMode::MergeMidCurve;
  /// Project every vertex of the result onto the input surface (boundary vertices onto the
  /// input boundary) before relaxing. Default on.
  bool project = true;
  /// Final tangential relaxation (connectivity kept). Default: 10 sweeps, step 0.5.
  RelaxOptions relax;
  /// After relaxing, flip the edges of badly shaped triangles (see flip_bad_edges) and relax
  /// again with `relax.iterations / 2` sweeps. Default on.
  bool flip = true;
  FlipOptions flips;
  /// Last: snap vertices onto input points the surface misses (see snap_to_missed_points).
  SnapOptions snap;
  /// With `flip`: error-driven flips of edges far from the input (see flip_far_edges).
  FarEdgeOptions far_edges;
  /// With `flip`: after the repair, snap the points still missed by more than
  /// `snap.partial_threshold` once more (at most 0.5 % of the vertices) and repair again.
  /// Default on.
  bool second_snap = true;
  /// Feature lines (sharp creases) of the input are reproduced by output edge chains and the
  /// relaxation keeps to them (see stitch/features.h, docs/features.md). Default on.
  FeatureOptions features;
  ProgressCallback progress;
};

struct StitchResult
{
  TriMesh mesh;
  std::vector<int> face_segment;  ///< segment of each face (-1 for strip and corner faces)
  int merged_vertices = 0;        ///< submesh vertices merged with a neighbour's
  int strip_faces = 0;            ///< faces made by the Q/R rule
  int corner_faces = 0;           ///< faces closing the holes at corners
  int relax_rejected_moves = 0;
  int flips = 0;                  ///< edges flipped to improve bad triangles
  SnapResult snap;
  RepairResult repair;            ///< the last local repair of bad triangles
  int far_edge_flips = 0;         ///< edges flipped because they ran far from the input
  int far_edge_splits = 0;        ///< and split (one vertex each)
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
};

/// Triangulates the strip between polyline `a` (a submesh boundary, S1 -> S2) and polyline `b`
/// (the neighbour's boundary, with b[0] at the S1 end) by the paper's Q/R rule:
/// Q = floor(max(L1,L2) / min(L1,L2)), R = max mod min (L = vertex counts); every vertex of the
/// shorter side heads Q "direct" faces on successive edges of the longer side, "between" faces
/// fill the gaps, the last vertex heads the R - 1 "remained" faces. Every edge of both sides is
/// used by exactly one triangle, (L1 - 1) + (L2 - 1) triangles in all. Triangles use the edges
/// of `a` in the direction b -> ... (a[i+1], a[i]) i.e. opposite to a's own direction, so a strip
/// glues to a submesh that runs a[i] -> a[i+1].
std::vector<Face> qr_strip(const std::vector<int>& a, const std::vector<int>& b);

/// Moves an interior vertex of every zero-area triangle (2 x area <= 1e-10 diag^2) to the
/// centroid of its neighbours, projected onto `surface` when given and when that leaves its
/// triangles a non-zero area; returns the number of moves.
int fix_degenerate_triangles(TriMesh& mesh, const SurfaceProjector* surface = nullptr);

/// Merges the submeshes into one mesh with the input's topology. Throws ProcessingError when
/// the submeshes do not fit together (never returns a broken mesh).
StitchResult stitch_submeshes(const TriMesh& input, const PatchLayout& layout,
  const std::vector<Submesh>& submeshes, const StitchOptions& options = {});

} // namespace srmesh
