// Edge flips that improve badly shaped triangles (a local Delaunay improvement).
#pragma once

#include "mesh/tri_mesh.h"

namespace srmesh
{

class SurfaceProjector;

struct FlipOptions
{
  /// Only triangles whose smallest angle is below this (degrees) are looked at. Default 25.
  double max_min_angle = 25.0;
  /// A flip must raise the smaller of the two triangles' smallest angles by this (degrees).
  /// Default 1.
  double min_gain = 1.0;
  /// Passes over the bad triangles. Default 3.
  int passes = 3;
  /// Extra gain (degrees) a flip needs per unit it adds to the valence deviation sum
  /// |valence - 6| (boundary |valence - 4|) of its four vertices. Default 0 (not used).
  double valence_penalty = 0.0;
  /// When set, a flip may not make the new edge run farther from this surface (largest
  /// distance of its points at 1/4, 1/2, 3/4) than max(`max_error`, the old edge's).
  const SurfaceProjector* surface = nullptr;
  double max_error = 0.0;
  /// At most this many flips in all (worst triangles first); -1: no limit (default).
  int max_flips = -1;
};

/// Flips interior edges of badly shaped triangles, worst triangle first, when the flip raises
/// the smallest angle of the pair: the edge opposite the triangle's largest angle, never
/// creating an interior vertex of valence < 4 (boundary: < 3), a duplicate edge, or a fold (the
/// new triangles face the way the old ones did). Changes the connectivity only where triangles
/// are bad, so regularity is kept almost everywhere. Returns the number of flips.
int flip_bad_edges(TriMesh& mesh, const FlipOptions& options = {});

} // namespace srmesh
