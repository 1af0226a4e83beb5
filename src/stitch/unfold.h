// Unfolding: output triangles folded against the input (facing away from the input triangle
// nearest to them) are mostly whole sheets that sit on the wrong side of a thin part, where a
// projection took their vertices to the nearer, opposite-facing side. Their vertices go back
// to the nearest input point that faces the way the output does there. Connectivity is kept.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;

struct UnfoldOptions
{
  /// Rounds (the folded triangles are found again after each). Default 4.
  int rounds = 4;
  /// A move may not leave one of the vertex's triangles with a smallest angle below the smaller
  /// of this and its angle before (degrees). Default 15.
  double min_angle = 15.0;
  /// A move goes at most this many times the vertex's mean edge length. Default 1.
  double max_move = 1.0;
  /// A move towards the centroid of the vertex's neighbours leaves the point where the vertex
  /// was within this many mean edge lengths of its triangles (no tip is cut off). Default 0.25.
  double keep_ratio = 0.25;
};

struct UnfoldResult
{
  int folded_before = 0; ///< triangles folded against the input before the pass
  int folded_after = 0;  ///< and after it
  int moves = 0;         ///< vertex moves kept
};

/// Moves the vertices of the triangles of `mesh` folded against `surface` (folded_triangles()
/// of quality/) onto the nearest surface point among the input triangles facing like the
/// vertex's own normal (ClosestPointQuery::closest_facing). A move is kept only when it lowers
/// the number of folded triangles around the vertex, turns none of them over and keeps their
/// angles (UnfoldOptions::min_angle). Boundary vertices and those set in `fixed` (optional, one
/// entry per vertex) stay. Vertices are visited in ascending order: the result is
/// deterministic.
UnfoldResult unfold_against_input(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed = nullptr, const UnfoldOptions& options = {});

struct FoldFlipOptions
{
  /// A flip may not leave the pair's smallest angle under min(this, before) (degrees).
  /// Default 20.
  double min_angle = 20.0;
  /// The new edge may not run farther than this from the input (fraction of the input's
  /// bounding-box diagonal) unless the old one did. Default 0.004 (see FlipOptions).
  double max_edge_error = 0.004;
  /// Passes over the folded triangles. Default 2; 0 disables.
  int passes = 2;
};

/// The pleats unfold_against_input leaves (two triangles folded against each other over an
/// edge, on a part of the input creased sharper than the output's resolution): the edge of a
/// folded triangle is flipped when fewer of the two new triangles than of the old pair are
/// folded against the input, the new triangles face each other's way, keep the pair's smallest
/// angle at min(FoldFlipOptions::min_angle, before) and their edge near the input. No interior
/// vertex is left with fewer than 4 edges (boundary 3); edges between two `fixed` vertices (the
/// feature finish's line and corner vertices; optional, one entry per vertex) stay. Faces keep
/// their index. Returns the number of flips.
int flip_folded_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed = nullptr, const FoldFlipOptions& options = {});

} // namespace srmesh
