// The input points a remeshed surface misses (one-sided Hausdorff): where the remesher pins
// segmentation sites for its second pass.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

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
