// Tangential relaxation that keeps the connectivity: every vertex moves towards the centroid of
// its neighbours within the tangent plane of the input surface, then back onto the input
// surface (interior vertices) or the input's boundary curves (boundary vertices). It improves
// triangle shapes without changing valences, so the semi-regular structure is kept.
#pragma once

#include "mesh/tri_mesh.h"

#include <functional>
#include <vector>

namespace srmesh
{

class SurfaceProjector;

struct RelaxOptions
{
  /// Number of relaxation sweeps (0 disables; default 10).
  int iterations = 10;
  /// Fraction of the way to the tangential target moved per sweep (0, 1]; default 0.5.
  double step = 0.5;
  /// Vertices that must not move (e.g. none by default); size 0 or mesh size.
  std::vector<char> fixed;
  /// When set, a move of vertex v to `to` is made only when accept(v, to) is true (asked before
  /// the move, with the mesh as it is). Default unset.
  std::function<bool(int v, const Vec3& to)> accept;
  ProgressCallback progress;
};

struct RelaxResult
{
  int moves_rejected = 0; ///< moves undone because they would have flipped a triangle
};

/// Relaxes `mesh` in place against `surface`. Boundary vertices of `mesh` slide along the
/// input's boundary. Deterministic (Gauss-Seidel order = vertex order).
RelaxResult relax_on_surface(TriMesh& mesh, const SurfaceProjector& surface,
  const RelaxOptions& options = {});

struct OptimizeOptions
{
  /// Vertices of triangles whose smallest angle is below this (degrees) move. Default 20.
  double max_min_angle = 20.0;
  /// Passes (each stops the pass loop when no vertex moved). Default 4.
  int passes = 4;
};

/// Moves the vertices of triangles whose smallest angle is below `max_min_angle` (degrees) to
/// the position, among candidates between the vertex and the centroid of its neighbours
/// (projected onto the surface; a boundary vertex between its two boundary neighbours, onto
/// the input boundary), that maximises the smallest angle of its triangles; keeps the
/// connectivity. Returns the number of vertices moved.
int optimize_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  const OptimizeOptions& options = {});

} // namespace srmesh
