// Stage 2: curvature-adapted CVT segmentation (paper 2.1-2.3).
// Lloyd relaxation with density from D = |K| + |H|, then one fast-marching pass from all sites
// labels every vertex with its geodesically nearest site (eq. 6); face and vertex types follow.
#pragma once

#include "mesh/tri_mesh.h"

#include <cstdint>
#include <vector>

namespace srmesh
{

struct SegmentationOptions
{
  /// Number of sites m requested (>= 1, <= number of used vertices). Segments may be added
  /// (never removed) to make every segment a disk; Segmentation::sites has the final list.
  int sites = 0;
  /// Lloyd iterations (>= 0; the paper uses 15).
  int lloyd_iterations = 15;
  /// Seed of the deterministic random initial sites.
  std::uint64_t seed = 1;
  // (density parameters: see segmentation.cpp's owner; documented in the README)
  ProgressCallback progress;
};

/// What the later stages consume. Invariants (checked by tests):
/// - label[v] in [0, sites.size()) for every vertex used by a face; label[sites[i]] == i and
///   distance[sites[i]] == 0;
/// - for every segment s, the full subcomplex of the vertices labelled s (those vertices, the
///   edges with both ends in s, the faces with all three corners in s) is connected and has
///   Euler characteristic V - E + F == 1 (a topological disk);
/// - face_type[f] = number of distinct labels on the face's corners (1 interior, 2 strip,
///   3 corner); vertex_type[v] = 2 if v is a corner of a type-3 face, else 1 if v is a corner of
///   a type-2 face, else 0.
struct Segmentation
{
  std::vector<int> sites;            ///< site vertex of each segment
  std::vector<int> label;            ///< segment of each vertex (-1 for unused vertices)
  std::vector<double> distance;      ///< geodesic distance of each vertex to its own site
  std::vector<int> face_type;        ///< per face: 1, 2 or 3
  std::vector<int> vertex_type;      ///< per vertex: 0 interior, 1 strip, 2 corner
  std::vector<double> density;       ///< per vertex: Curvature_Density D = |K| + |H|
  std::vector<double> lloyd_energy;  ///< CVT energy (eq. 3) after each Lloyd iteration
};

} // namespace srmesh
