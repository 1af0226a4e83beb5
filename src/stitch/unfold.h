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

} // namespace srmesh
