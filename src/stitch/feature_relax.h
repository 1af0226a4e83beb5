// Vertex moves that respect the feature constraints: corners stay, line vertices slide along
// their line, smooth vertices move in the tangent plane of, and back onto, their region.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/relaxation.h"

namespace srmesh
{

class SurfaceProjector;
class FeatureProjector;
struct FeatureConstraints;

/// Tangential relaxation that respects `constraints` (`options.iterations` sweeps of
/// `options.step`; `options.fixed` vertices stay; a move `options.accept` refuses is not
/// made): corners stay, line vertices move along
/// their line, smooth vertices move in the tangent plane and back onto their region. A move that
/// flips a triangle is undone. Returns the number of rejected moves.
int relax_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& constraints,
  const RelaxOptions& options);

/// Moves the unpinned vertices of triangles whose smallest angle is below
/// `options.max_min_angle` to the best of a few positions towards their target (as in
/// relax_with_features), between their line neighbours, or towards the apex of an equilateral
/// triangle over their worst triangle's opposite edge. Returns the number of vertices moved.
int optimize_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& constraints,
  const OptimizeOptions& options);

} // namespace srmesh
