// Error-driven flips and splits of interior edges that cut across grooves and ridges of the
// input.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;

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

} // namespace srmesh
