// Connectivity changes that respect the feature constraints: edge flips that never cut a
// feature line, and smooth vertices lying on a line made line vertices.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/flips.h"

namespace srmesh
{

class FeatureProjector;
struct FeatureConstraints;

/// Next to a feature line a flip's two new triangles must be this flat (cosine between their
/// normals), so no edge is flipped across a crease.
constexpr double kNearLineFlatness = 0.7;

/// Edge flips that improve triangles whose smallest angle is below `options.max_min_angle`
/// degrees (by `options.min_gain`, up to `options.passes` passes); never flips a line edge,
/// never lets an interior smooth vertex drop under valence 4 (boundary or constrained: 3), and
/// next to a line only flips pairs that are nearly flat. Returns the number of flips.
int flip_with_features(TriMesh& mesh, const FeatureConstraints& constraints,
  const FlipOptions& options = {});

struct FlatApexOptions
{
  /// A smooth vertex whose angle in a triangle over a line edge exceeds this (degrees) joins
  /// the line. Default 130.
  double min_apex_angle = 130.0;
};

/// A smooth vertex whose angle in a triangle over a line edge (a, b) exceeds
/// `options.min_apex_angle` degrees lies almost on the line: the edge is flipped away and the
/// vertex joins the line between a and b. Returns the number of such vertices.
int absorb_flat_apexes(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
  const FlatApexOptions& options = {});

} // namespace srmesh
