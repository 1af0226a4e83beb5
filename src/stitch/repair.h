// Local repair of badly shaped triangles by vertex moves and valence-aware flips, and the
// safety net for triangles of zero area.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;

struct RepairOptions
{
  /// Triangles whose smallest angle is below this (degrees) are repaired. Default 30 (the
  /// acceptance targets count the triangles under 30 degrees).
  double target_angle = 30.0;
  /// Rounds of (vertex moves, then valence-aware flips). Default 6.
  int rounds = 6;
  /// Edge flips between the vertex moves. A flip must raise the smaller smallest angle of
  /// the pair by `flip_gain` degrees plus `valence_penalty` degrees per unit it adds to the
  /// valence deviation sum |valence - 6| (boundary: |valence - 4|) of its four vertices, so
  /// flips among regular vertices are only taken for very bad triangles. Defaults 1 and 6.
  bool flips = true;
  double flip_gain = 1.0;
  double valence_penalty = 6.0;
  /// Vertices that must not move (e.g. snapped onto missed input points); size 0 or mesh size.
  std::vector<char> fixed;
  /// When > 0, a `fixed` vertex may still shift this far (fraction of its mean edge length)
  /// per round in the tangent plane, without projection onto the surface. Default 0.
  double fixed_radius = 0.0;
  /// Flips may not make an edge run farther than this from the input (fraction of the
  /// input's bounding-box diagonal) unless the old one did. Default 0.004 (see FlipOptions).
  double max_edge_error = 0.004;
  /// When a triangle is still under this (degrees) after the rounds, more rounds follow with
  /// `fixed` ignored, no valence penalty and no edge-error bound, towards min(target,
  /// floor + 5). Default 12 (the acceptance target is 10). 0 disables.
  double floor_angle = 12.0;
  /// Flips in all, at most this fraction of the vertex count (at least 10): a mesh with many
  /// bad triangles (CAD creases) keeps its regularity. Default 0.01.
  double max_flip_fraction = 0.01;
  /// Vertices whose triangles' normals differ by more than this (degrees) lie on a sharp
  /// crease and are not moved. Default 60; 0 disables.
  double crease_angle = 60.0;
};

struct RepairResult
{
  int moves = 0;        ///< accepted vertex moves
  int flips = 0;        ///< edges flipped
  int bad_before = 0;   ///< triangles under target_angle before
  int bad_after = 0;    ///< and after
  double min_angle_before = 180.0;
  double min_angle_after = 180.0;
  bool floor_rounds_used = false; ///< the last-resort rounds ran
  /// The repair left more triangles under the target and no better smallest angle, so the
  /// mesh is as it was (moves and flips 0).
  bool undone = false;
};

/// Local repair of badly shaped triangles: every vertex of a
/// triangle whose smallest angle is below `target_angle` moves, by a pattern search in the
/// tangent plane of the input surface (boundary vertices: along the input boundary), to the
/// position that minimises sum max(0, target - smallest angle)^2 over its triangles without
/// lowering their smallest angle or folding a triangle against the surface; rounds of moves
/// alternate with valence-aware flips (see RepairOptions). The moved vertex is projected onto
/// the input, so the approximation error hardly changes. When the whole repair leaves more
/// triangles under `target_angle` and no better smallest angle than it found, the mesh is put
/// back as it was (RepairResult::undone). Deterministic.
RepairResult repair_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options = {});

/// Moves an interior vertex of every zero-area triangle (2 x area <= 1e-10 diag^2) to the
/// centroid of its neighbours, projected onto `surface` when given and when that leaves its
/// triangles a non-zero area; returns the number of moves.
int fix_degenerate_triangles(TriMesh& mesh, const SurfaceProjector* surface = nullptr);

} // namespace srmesh
