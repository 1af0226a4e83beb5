// Error-driven snapping: the last step of stitching. Input points that the remeshed surface
// misses by more than a threshold (narrow grooves, creases, tips smaller than the output's
// edges) pull the nearest output vertex onto themselves, when that keeps every incident
// triangle well shaped and facing the surface. Connectivity is kept.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/relax.h"

#include <vector>

namespace srmesh
{

struct SnapOptions
{
  /// Input vertices farther than this from the output (fraction of the input's bounding-box
  /// diagonal) are candidates. Default 0.008 (0.8 %). 0 disables snapping.
  double threshold = 0.008;
  /// A snap must leave every incident triangle with a smallest angle of at least this
  /// (degrees) or no worse than before. Default 15.
  double min_angle = 15.0;
  /// Output vertices tried per missed point (the hit face's and their neighbours, nearest
  /// first). Default 6.
  int candidates = 6;
  /// Passes (distances are measured again after each). Default 3.
  int passes = 3;
  /// When no candidate can be moved onto a missed point farther than this (fraction of the
  /// diagonal), the nearest one moves part of the way (as far as the angle and turn bounds
  /// allow with a smallest angle of max(min_angle, 20), at least a quarter, and its triangles
  /// within this distance of the input). Default 0.012 (1.2 %; issue 5 allows 1.5 %). 0
  /// disables.
  double partial_threshold = 0.012;
  /// At most this many snaps in all (farthest points first); -1: no limit (default).
  int max_snaps = -1;
  /// Worker threads for the distance queries.
  int threads = 2;
};

struct SnapResult
{
  int snapped = 0;           ///< vertices moved onto an input point
  int rejected = 0;          ///< candidates whose snap would have made bad triangles
  int partial = 0;           ///< of the snapped, moved only part of the way
  double max_distance_before = 0; ///< largest input-vertex distance to the output, before
  double max_distance_after = 0;  ///< and after (absolute units)
  std::vector<char> moved;        ///< per output vertex: snapped
};

/// Moves vertices of `mesh` (which must be oriented like `input`) onto far input vertices.
SnapResult snap_to_missed_points(TriMesh& mesh, const TriMesh& input, const SnapOptions& options = {});

struct FarEdgeOptions
{
  /// Interior edges farther than this from the input surface (largest distance of the points
  /// at 1/4, 1/2 and 3/4 of the edge; fraction of the input's bounding-box diagonal) are
  /// candidates. Default 0.004 (0.4 %). 0 disables.
  double threshold = 0.004;
  /// The other diagonal of the edge's two triangles must be at most this fraction as far.
  /// Default 0.5.
  double max_ratio = 0.5;
  /// Every new triangle (of a flip or a split) needs a smallest angle of at least this
  /// (degrees). Default 15.
  double min_angle = 15.0;
  /// Passes (default 2).
  int passes = 2;
  /// An edge that cannot be flipped (a valence would drop under 4, boundary 3, or the other
  /// diagonal is no closer) is split at the point of the surface nearest its middle, when
  /// the two halves run at least `split_gain` times closer than the edge. Default on, 2.
  bool split = true;
  double split_gain = 2.0;
  /// Flips and splits in all, at most this fraction of the face count (at least 10), the
  /// farthest edges first: keeps the regularity where many edges are far (CAD creases).
  /// Default 0.004.
  double max_operation_fraction = 0.004;
};

struct FarEdgeResult
{
  int flips = 0;
  int splits = 0; ///< each adds one vertex and two faces
};

/// Error-driven flips: an interior edge that cuts across a concave groove or a ridge of the
/// input (a long edge whose middle is far from the surface) is replaced by the other diagonal
/// of its two triangles when that one runs much closer to the surface, keeps the triangles
/// facing the way they did and valences >= 4 (boundary 3); otherwise it may be split (see
/// FarEdgeOptions::split). New faces are appended; `face_data`, when given, is extended with
/// the entry of the face each new one was cut from.
FarEdgeResult flip_far_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const FarEdgeOptions& options = {}, std::vector<int>* face_data = nullptr);

/// Boundary edges that cut across a hole of the input (a chord of a round hole: the edge's middle
/// farther than `threshold` x the input's bounding-box diagonal from the input's boundary). The
/// input rim between the input boundary vertices nearest the edge's ends (the shorter way round)
/// is searched for its vertex farthest from the edge, and
/// - when the triangle's apex already sits there, the triangle goes (it covers part of the hole;
///   the apex joins the boundary: one face and one edge fewer, Euler characteristic and loops
///   kept), unless the apex is on the boundary already;
/// - otherwise the edge is split at that rim vertex, when both halves face the way the triangle
///   did and keep a smallest angle of `min_angle` degrees (the new vertex and face are appended).
/// At most one edge per face and pass, up to `passes` passes; `face_data` follows. Returns the
/// number of splits and triangles dropped.
int split_far_boundary_edges(TriMesh& mesh, const SurfaceProjector& surface,
  double threshold = 0.004, double min_angle = 12.0, int passes = 2,
  std::vector<int>* face_data = nullptr);

} // namespace srmesh
