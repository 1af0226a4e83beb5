// Private to src/segment: the steps of segment_mesh (segmentation.cpp), one concept per file.
//   density.cpp         the CVT density rho and the crease-free curvature density
//   sites.cpp           components, initial sites (weighted dart throwing), pinned sites
//   lloyd.cpp           CVT energy and the monotone Lloyd relaxation
//   disk_invariant.cpp  islands, the disk check, splitting by tree-cotree handle cuts
//   border_cleaner.cpp  safe single-vertex relabellings at segment borders
//   face_types.cpp      face and vertex types of a labelling
#pragma once

#include "geodesic/fast_marching.h"
#include "mesh/topology.h"
#include "segment/segmentation.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace srmesh
{
namespace segmentation_internal
{

constexpr double kInf = std::numeric_limits<double>::infinity();

// density.cpp

/// The curvature density with the vertices of sharp crease lines (connected edges whose faces'
/// normals differ by more than `angle` degrees, at least 12 of them) and their neighbours given
/// the mean density of the other vertices.
std::vector<double> crease_free_density(const TriMesh& mesh, const Topology& topo,
  const std::vector<double>& density, double angle);

// sites.cpp

/// Vertex-connected components (through faces) of the used vertices; -1 for unused vertices.
int vertex_components(const TriMesh& mesh, std::vector<int>& comp);

/// Initial sites: at least one per component, the rest in proportion to the components'
/// weights; within a component drawn without replacement in proportion to the vertex weight
/// (Efraimidis & Spirakis keys), deterministic for a seed.
std::vector<int> initial_sites(const std::vector<Vec3>& points, const std::vector<double>& weight,
  const std::vector<double>& area, const std::vector<int>& comp, int num_comp, int m,
  std::uint64_t seed);

/// Puts the pinned sites into `sites` (each replaces the nearest unpinned drawn site of its
/// component, or is appended when there is none) and returns the pinned flag of every site.
std::vector<char> pin_sites(const TriMesh& mesh, const std::vector<int>& comp,
  const std::vector<int>& pins, std::vector<int>& sites);

// lloyd.cpp

/// CVT energy of eq. 3: sum over vertices of weight x squared distance to the own site.
double cvt_energy(const TriMesh& mesh, const std::vector<double>& weight,
  const std::vector<int>& sites, const std::vector<int>& label);

/// Lloyd relaxation (paper 2.1) of `sites` under the vertex weights, pinned sites fixed; a step
/// that would raise the energy is rejected and the relaxation stops there. Records the energy
/// after each iteration and the iterations that moved sites in `result`; returns the labelling
/// (fast marching from the final sites).
FastMarchingResult lloyd_relaxation(const TriMesh& mesh, const FastMarching& marching,
  const std::vector<double>& weight, const std::vector<char>& pinned,
  const SegmentationOptions& options, std::vector<int>& sites, Segmentation& result);

// disk_invariant.cpp

/// Vertices, edges and faces of the subcomplex of each segment.
struct SegmentStats
{
  std::vector<int> v, e, f;
};

SegmentStats segment_counts(
  const TriMesh& mesh, const Topology& topo, const std::vector<int>& label, int m);

/// Adds sites until every segment is a connected disk with at least two neighbours (boundary
/// loops count), relabelling by fast marching after each round; `label` and `distance` are
/// the final labelling. Returns the number of rounds of site insertion. Throws ProcessingError
/// when options.max_split_rounds rounds do not suffice.
int make_segments_disks(const TriMesh& mesh, const Topology& topo, const FastMarching& marching,
  const SegmentationOptions& options, std::vector<int>& sites, std::vector<int>& label,
  std::vector<double>& distance);

// border_cleaner.cpp

/// Border clean-up by safe single-vertex relabellings (see SegmentationOptions::clean_borders),
/// at most `passes` sweeps over the vertices; returns the number of vertices moved.
int clean_segment_borders(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& sites, std::vector<int>& label, std::vector<double>& distance,
  int passes);

} // namespace segmentation_internal
} // namespace srmesh
