// Stage 1: discrete Gaussian and mean curvature per vertex (Meyer, Desbrun, Schroeder, Barr 2003,
// "Discrete differential-geometry operators for triangulated 2-manifolds", the paper's [35]).
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

struct CurvatureOptions
{
  /// Report progress through this callback (optional).
  ProgressCallback progress;
};

struct CurvatureResult
{
  std::vector<double> gauss;   ///< K = angle deficit / mixed area (boundary: pi - sum of angles)
  std::vector<double> mean;    ///< H = |cotangent Laplacian| / (2 * mixed area) / 2, signed
  std::vector<double> density; ///< D = |K| + |H| (paper eq. 4)
  std::vector<double> area;    ///< mixed Voronoi area of each vertex
};

/// Computes K, H, D and the mixed area at every vertex. Mean curvature is positive where the
/// surface bends away from its normal (a sphere with outward faces has H = +1/r). Unused
/// vertices get zero curvature and zero area. Throws InvalidInput on an invalid mesh.
CurvatureResult compute_curvature(const TriMesh& mesh, const CurvatureOptions& options = {});

/// Mixed Voronoi area of every vertex (Meyer et al., Fig. 4): Voronoi area inside non-obtuse
/// triangles, half/quarter of the triangle area at obtuse ones. Sums to the total area.
std::vector<double> mixed_vertex_areas(const TriMesh& mesh);

} // namespace srmesh
