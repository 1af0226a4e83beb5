// Geodesic distance by fast marching on a triangle mesh (Kimmel & Sethian 1998, "Computing
// geodesic paths on manifolds", PNAS 95), multi-source: one O(n log n) pass from all sources
// gives every vertex its distance to, and the index of, its nearest source (paper 2.2, eq. 6).
#pragma once

#include "mesh/topology.h"
#include "mesh/tri_mesh.h"

#include <limits>
#include <utility>
#include <vector>

namespace srmesh
{

struct FastMarchingResult
{
  /// Approximate geodesic distance of each vertex to its nearest source (infinity when the
  /// vertex is not reachable from any source, e.g. unused or on a component without source).
  std::vector<double> distance;
  /// Index (into the source list) of the nearest source of each vertex, -1 when unreachable.
  std::vector<int> source;
};

/// Reusable fast-marching solver: the per-face geometry (edge lengths, the virtual vertices that
/// split obtuse angles) is computed once in the constructor; run() may be called many times
/// (the Lloyd iterations do) and is thread-safe.
///
/// Update rule of a vertex C of a triangle (C, A, B) with both A and B accepted and reached
/// from the same source: the triangle is laid flat, a virtual point source S is placed on the
/// far side of AB with |SA| = T(A) and |SB| = T(B), and T(C) = |SC| when the segment SC crosses
/// AB (the characteristic enters through the triangle); otherwise, and across the border of two
/// sources' regions, the edge updates T(A) + |AC|, T(B) + |BC| are used. This is exact for a
/// point source on a plane. Obtuse angles at C are split as Kimmel & Sethian prescribe: the
/// neighbouring triangles are unfolded into the plane of (C, A, B) until a vertex D falls inside
/// the angle at C, and C is updated from the two virtual triangles (C, A, D) and (C, D, B).
class FastMarching
{
public:
  FastMarching(const TriMesh& mesh, const Topology& topology);

  /// Distances from all `sources` (vertex indices, distinct, used) at once. Throws
  /// InvalidParameter for an out-of-range, unused or repeated source.
  FastMarchingResult run(const std::vector<int>& sources) const;

  /// The result of run(sources), computed from the result `previous` of an earlier run with
  /// `previous_sources`: source i keeps its region when sources[i] == previous_sources[i]
  /// (i < previous_sources.size()); the regions of moved sources are cleared and marched
  /// again from the new sources and the surrounding kept regions, and a kept vertex changes
  /// owner only when a moved or new source reaches it with a strictly smaller distance. The work
  /// is proportional to the area that changes, not to the mesh (the Lloyd iterations move
  /// fewer and fewer sites). Labels agree with run(sources) except at near-ties of two sources,
  /// distances up to rounding (tests/geodesic_test.cpp measures both). Throws like run(), and
  /// InvalidParameter when `previous` does not match the mesh or `previous_sources`.
  FastMarchingResult run_incremental(const FastMarchingResult& previous,
    const std::vector<int>& previous_sources, const std::vector<int>& sources) const;

  /// Number of obtuse face corners that were split by unfolding (for diagnostics).
  int num_split_corners() const { return num_split_; }

private:
  struct Split
  {
    int vertex = -1;   ///< D, or -1 when the corner is not split
    double to_c = 0.0; ///< |C D'| in the unfolded plane
    double to_a = 0.0; ///< |A D'|
    double to_b = 0.0; ///< |B D'|
  };
  /// Per-vertex state of one run, interleaved so an update touches one cache line per vertex.
  struct Node
  {
    double dist;
    int src;
    int done; ///< 0 open, 1 accepted, 2 kept from a previous run (accepted, may be re-owned)
  };
  using Entry = std::pair<double, int>;
  double update(int f, int k, const std::vector<Node>& node, int& label) const;
  void check_sources(const std::vector<int>& sources) const;
  /// Marches from the open entries of `heap` until it is empty; fills the result.
  FastMarchingResult march(std::vector<Node>& node, std::vector<Entry>& heap) const;

  const TriMesh& mesh_;
  const Topology& topology_;
  /// What an update reads of a face, in one record: its corners, the index of its split corners
  /// in split_ (-1: no obtuse angle) and its edge lengths |v1 v2|, |v2 v0|, |v0 v1|.
  struct FaceRecord
  {
    Face corner;
    int split;
    double length[3];
  };
  std::vector<FaceRecord> face_;
  std::vector<std::array<Split, 3>> split_; ///< per split face, per corner
  std::vector<int> user_offset_;            ///< per vertex D: CSR into user_
  std::vector<std::pair<int, int>> user_;   ///< (face, corner) split through D
  int num_split_ = 0;
};

/// Convenience: builds the topology and the solver and runs once.
FastMarchingResult fast_marching(const TriMesh& mesh, const std::vector<int>& sources);

} // namespace srmesh
