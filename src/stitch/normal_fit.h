// Fitting along the normals: a coarse mesh whose vertices all lie on a curved input cuts under
// its convex parts and over its concave ones by the sagitta of its chords. Moving the vertices
// along their normals to minimise the squared distance between the two surfaces, both ways,
// halves that error without moving them in the tangent plane, so the triangles keep their
// shapes. Connectivity is kept.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;

struct NormalFitOptions
{
  /// Rounds (each measures both distances again). 0 disables. Default 2.
  int rounds = 2;
  /// Weight of the output's distance to the input against the input's distance to the
  /// output (both integrated over area). Default 1.
  double output_weight = 1.0;
  /// A vertex moves at most this many times its mean edge length per round. Default 0.25.
  double max_move = 0.25;
  /// Offsets under this many times the vertex's mean edge length are not applied: the mesh is
  /// fine enough there. Default 0.01.
  double min_move = 0.01;
  /// A move may not leave one of the vertex's triangles with a smallest angle below the smaller
  /// of this and its angle before (degrees). Default 15.
  double min_angle = 15.0;
  /// Worker threads for the distance queries (the result does not depend on it). Default 1.
  int threads = 1;
};

struct NormalFitResult
{
  int moves = 0;    ///< vertex moves kept, over all rounds
  int refused = 0;  ///< moves refused (a triangle would fold, turn or get a small angle)
};

/// Moves the vertices of `mesh` along their normals towards the minimum of
///   sum over input samples p of  a_p d(p, mesh)^2  +  output_weight * sum over vertices v of
///   A_v d(v, input)^2.
/// Per round, every vertex's offset is the weighted mean of the residuals that pull it: those
/// of the input samples (the input's vertices and the centroids of its triangles larger than an
/// eighth of the output's mean triangle, each weighted by the input area it stands for) whose
/// nearest output triangle has the vertex as a corner, along that triangle's normal and by
/// barycentric weight; and its own distance to the input (weight: output_weight times a third
/// of its triangles' area). Offsets under `min_move` are skipped, larger ones clamped to
/// `max_move`. A move is kept only when none of the vertex's triangles turns by more than 60
/// degrees, falls under min(min_angle, its angle before) or folds against the input (unless it
/// was folded before); else half the move is tried. Boundary vertices and those set in `fixed`
/// (optional, one entry per vertex) stay. Deterministic: the residuals are summed in input
/// order and the moves applied in vertex order.
NormalFitResult fit_along_normals(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed = nullptr, const NormalFitOptions& options = {});

} // namespace srmesh
