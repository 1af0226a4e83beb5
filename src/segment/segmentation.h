// Stage 2: curvature-adapted CVT segmentation (paper 2.1-2.3).
// Lloyd relaxation with density from D = |K| + |H|, then one fast-marching pass from all sites
// labels every vertex with its geodesically nearest site (eq. 6); face and vertex types follow.
#pragma once

#include "mesh/tri_mesh.h"

#include <cstdint>
#include <vector>

namespace srmesh
{

/// How the CVT density rho is made from the curvature density D = |K| + |H| (paper eq. 4).
enum class DensityMode
{
  /// rho = (floor + min(D / mean(D), clamp))^exponent, mean(D) the area-weighted mean of D over
  /// the mesh: scale-free, never zero on planes, bounded on CAD creases (the default).
  Adapted,
  /// rho = D exactly as the paper's eq. 5 (zero on planes: such regions only get the sites
  /// drawn there initially, and flat components have no weight at all).
  Paper,
};

struct SegmentationOptions
{
  /// Number of sites m requested (>= 1, <= number of used vertices). Segments may be added
  /// (never removed) to make every segment a disk; Segmentation::sites has the final list.
  int sites = 0;
  /// Lloyd iterations (>= 0; the paper uses 15).
  int lloyd_iterations = 15;
  /// Seed of the deterministic random initial sites.
  std::uint64_t seed = 1;
  /// Density form (see DensityMode; default Adapted).
  DensityMode density_mode = DensityMode::Adapted;
  /// Adapted mode: floor added to the normalised density (>= 0; default 2).
  double density_floor = 2.0;
  /// Adapted mode: exponent gamma (> 0; default 1). A CVT cell's diameter scales like
  /// rho^(-1/4), so the cell diameter ratio between the flattest and the most curved parts is
  /// at most ((floor + clamp) / floor)^(gamma / 4).
  double density_exponent = 1.0;
  /// Adapted mode: upper clamp of D / mean(D) (> 0; default 20).
  double density_clamp = 20.0;
  /// Optional precomputed curvature density D per vertex (size num_vertices, e.g. the
  /// Curvature_Density array); empty: computed with compute_curvature().
  std::vector<double> curvature_density;
  /// Border clean-up (default true): relabel single vertices where a segment's faces do not
  /// form one fan around a vertex of it (a vertex hanging off the segment, or a pinch), when
  /// the move provably keeps both segments' connectivity and Euler characteristic. Departs from
  /// the pure nearest-site labelling of eq. 6 at segment borders only.
  bool clean_borders = true;
  /// Sharp creases (edges whose two faces' normals differ by more than this, degrees) are not
  /// curvature to adapt to: the curvature density of their vertices is replaced by the mean over
  /// their neighbours off the creases, so sites do not crowd along CAD edges (the stitcher's
  /// feature finish reproduces the creases themselves). Crease lines are connected sharp edges,
  /// at least 12 of them; their vertices and the vertices next to them get the mean density of
  /// the other vertices. Adapted density only. Default 45; 0 disables (paper: D as is).
  double crease_angle = 45.0;
  /// Pinned sites (vertex indices, distinct, used; may be empty, the default): each replaces the
  /// drawn initial site nearest to it on its component (so the number of sites stays
  /// options.sites; a pinned site with no drawn site on its component is added) and never moves
  /// in the Lloyd iterations. The remesher pins sites at the tips its first result missed.
  std::vector<int> pinned_sites;
  /// Cap on the rounds of site insertion that make every segment a disk (>= 1; default 64).
  int max_split_rounds = 64;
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
  std::vector<int> sites;           ///< site vertex of each segment
  std::vector<int> label;           ///< segment of each vertex (-1 for unused vertices)
  std::vector<double> distance;     ///< geodesic distance of each vertex to its own site
  std::vector<int> face_type;       ///< per face: 1, 2 or 3
  std::vector<int> vertex_type;     ///< per vertex: 0 interior, 1 strip, 2 corner
  std::vector<double> density;      ///< per vertex: Curvature_Density D = |K| + |H|
  std::vector<double> lloyd_energy; ///< CVT energy (eq. 3) after each Lloyd iteration
  int lloyd_iterations_done = 0; ///< iterations that moved sites (the rest were at a fixed point)
  int split_rounds = 0;          ///< rounds of site insertion needed for the disk invariant
  /// Wall-clock seconds of the stages (diagnostics for the benchmark).
  double seconds_curvature = 0.0, seconds_lloyd = 0.0, seconds_invariants = 0.0;
};

/// Curvature-adapted CVT segmentation (paper 2.1-2.3): initial sites drawn (deterministically
/// from options.seed) in proportion to density x area, at least one per connected component;
/// Lloyd relaxation (each site moves to the vertex of its region closest to the region's
/// density-weighted centroid; a step that would raise the energy of eq. 3 is rejected and the
/// relaxation stops there); fast-marching labelling from all sites at once (eq. 6); islands
/// reassigned and non-disk segments split by extra sites until the invariants above hold.
/// Throws InvalidParameter (sites < 1, sites > used vertices, iterations < 0, density options
/// out of range), InvalidInput (invalid mesh), ProcessingError (no disk segmentation within
/// max_split_rounds), Aborted.
Segmentation segment_mesh(const TriMesh& mesh, const SegmentationOptions& options);

/// The CVT density rho of every vertex from the curvature density D and the vertex areas,
/// as options.density_mode prescribes (used by segment_mesh; exposed for tests and tools).
std::vector<double> cvt_density(const std::vector<double>& curvature_density,
  const std::vector<double>& vertex_area, const SegmentationOptions& options);

/// Face and vertex types of a labelling (paper 2.3), as documented in Segmentation.
void classify_faces_and_vertices(const TriMesh& mesh, const std::vector<int>& label,
  std::vector<int>& face_type, std::vector<int>& vertex_type);

/// Checks the per-segment invariant: returns, for each segment, whether its vertex-induced
/// subcomplex is connected with Euler characteristic 1.
std::vector<bool> segment_is_disk(
  const TriMesh& mesh, const std::vector<int>& label, int num_segments);

} // namespace srmesh
