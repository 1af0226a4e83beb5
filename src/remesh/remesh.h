// Vertex-count prediction for the remesher: the number of sites is chosen so the output has a
// requested number of vertices (apps/remesh_pipeline calibrates with these).
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

/// Vertices of `control` (used ones) after `levels` Loop refinements: V' = V + E, E' = 2E + 3F,
/// F' = 4F per level.
long predicted_refined_vertices(const TriMesh& control, int levels);
/// Vertices of the submeshes when none are shared (the paper's strips keep every submesh's
/// boundary apart): each patch with n sides is a fan of n triangles refined `levels` times.
long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels);

/// First guess of the number of sites for a target vertex count: a closed layout has about
/// 3 control vertices per site, and every Loop level multiplies the vertex count by about 4.
int initial_sites_for_target(long target_vertices, int levels);

} // namespace srmesh

namespace srmesh
{

struct MissedPoints
{
  /// Input vertices farther than the threshold from the output, farthest first, no two closer
  /// than the spacing (Euclidean).
  std::vector<int> vertices;
  /// Largest distance of an input vertex to the output (absolute units).
  double max_distance = 0.0;
};

/// The places where `output` misses `input` (one-sided Hausdorff, input vertices to the output
/// surface): vertices of `input` farther than `threshold` from `output`, greedily thinned to a
/// `spacing`, at most `max_points` of them. The remesher pins segmentation sites there and
/// runs again (thin tips and fingers that the first layout cut off). Throws InvalidParameter
/// for a negative threshold or spacing, ProcessingError when `output` has no triangles.
MissedPoints missed_points(const TriMesh& input, const TriMesh& output, double threshold,
  double spacing, int max_points, int threads = 2);

} // namespace srmesh
