// Error-driven snapping: input points that the remeshed surface misses by more than a threshold
// (narrow grooves, creases, tips smaller than the output's edges) pull the nearest output vertex
// onto themselves, when that keeps every incident triangle well shaped and facing the surface.
// Connectivity is kept.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

struct SnapOptions
{
  /// Input vertices farther than this from the output (fraction of the input's bounding-box
  /// diagonal) are candidates. Default 0.008 (0.8 %). 0 disables snapping.
  double threshold = 0.008;
  /// ... and farther than this times the mesh's mean edge length: a surface sampled that
  /// coarsely deviates about that much from a curved input anyway, and snapping its vertices
  /// onto every such point turns its triangles into slivers. 0: the diagonal threshold alone.
  double edge_ratio = 0.5;
  /// Refuse a snap that folds one of the vertex's triangles against the input (its normal more
  /// than 90 degrees from that of the input triangle nearest to its centroid; a triangle
  /// folded before may stay so). Default off: on the hard corpus it lowers the folded share
  /// (median 3.0 -> 2.2%) but raises the Hausdorff distance (median 3.7 -> 4.3%), and on the
  /// shared camel head at 30% from 1.2 to 1.6% (docs/remesher.md).
  bool refuse_folds = false;
  /// A snap must leave every incident triangle with a smallest angle of at least this
  /// (degrees) or no worse than before. Default 15.
  double min_angle = 15.0;
  /// Output vertices tried per missed point (the hit face's and their neighbours, nearest
  /// first). Default 6.
  int candidates = 6;
  /// Passes (distances are measured again after each). Default 3.
  int passes = 3;
  /// When no candidate can be moved onto a missed point farther than this (fraction of the
  /// diagonal), the nearest one moves part of the way: as far as `min_angle` and the turn
  /// bound allow, at least a quarter of the way, with its triangles no farther from the input
  /// than max(this, 3/4 of the miss). Default 0.012 (1.2 %; the acceptance target is 1.5 %).
  /// 0 disables.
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
/// The same with the caller's closest-point query of the whole input (`input.mesh()`), so that
/// the stages of one run share one tree.
SnapResult snap_to_missed_points(
  TriMesh& mesh, const ClosestPointQuery& input, const SnapOptions& options = {});

} // namespace srmesh
