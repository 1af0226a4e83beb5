// Cleaning stage: turns a dirty triangle soup into a manifold, consistently oriented mesh
// without unused vertices, degenerate or duplicated triangles. Runs before remeshing.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

struct CleanOptions
{
  /// Vertices closer than `weld_tolerance` * (bounding-box diagonal) are welded into one
  /// (the lowest input index keeps its position; chains are welded transitively).
  /// 0 (default) welds only exactly equal positions. Range [0, 0.1].
  double weld_tolerance = 0.0;
  /// A triangle is degenerate (zero area) when |(b - a) x (c - a)| <= area_tolerance * L^2, L
  /// its own longest edge (its height over that edge is at most area_tolerance * L). Relative
  /// to the triangle, not to the mesh's diagonal, so small parts of a large scene are kept; L
  /// is at most the diagonal, so this removes no triangle the old diag^2 rule kept. Default
  /// 1e-12. Range [0, 1e-2].
  double area_tolerance = 1e-12;
  /// Connected components (through shared edges, after splitting) with fewer triangles than
  /// this are dropped, except that the largest component is always kept. Default 10 (fewer
  /// triangles than that cannot make one remeshing patch). 1 keeps everything. Range >= 1.
  int min_component_faces = 10;
  /// Orient every component consistently (flipping faces against the majority of the
  /// component). Default true. When false, faces keep their corner order and inconsistent
  /// edges are still cut (split) so the output is manifold.
  bool orient = true;
  ProgressCallback progress;
};

/// What clean_mesh did, step by step (every count refers to the step named).
struct CleanResult
{
  TriMesh mesh;
  /// Output vertex -> input point index (a split vertex maps to the input point it copies).
  std::vector<int> vertex_map;
  /// Output triangle -> input triangle index.
  std::vector<int> face_map;

  int input_vertices = 0;
  int input_faces = 0;
  /// Input points referenced by no triangle (dropped first).
  int unused_vertices_removed = 0;
  /// Used points merged into another one with the same (or a close) position.
  int welded_vertices = 0;
  /// Triangles with a repeated corner (after welding) removed.
  int repeated_index_faces_removed = 0;
  /// Triangles of (relative) zero area removed.
  int zero_area_faces_removed = 0;
  /// Boundary edges split at a corner of a removed zero-area triangle lying on them, to close
  /// the crack the removal leaves (each split adds one triangle).
  int crack_edges_split = 0;
  /// Triangles with the same three vertices as an earlier one (either orientation) removed.
  int duplicate_faces_removed = 0;
  /// Edges with more than two triangles found (after the steps above); each was split.
  int nonmanifold_edges = 0;
  /// Vertices whose triangles formed more than one fan (after the steps above), counted by
  /// Topology::num_nonmanifold_vertices (endpoints of non-manifold edges included).
  int nonmanifold_vertices = 0;
  /// Vertex copies created by splitting non-manifold edges / vertices and cut edges.
  int vertices_added_by_splitting = 0;
  /// Interior edges cut because the two faces could not be oriented consistently (Moebius-like
  /// components).
  int edges_cut_for_orientation = 0;
  /// Triangles whose corner order was reversed to orient their component consistently.
  int flipped_faces = 0;
  /// Components dropped by the min_component_faces rule and their triangles.
  int small_components_removed = 0;
  int small_component_faces_removed = 0;
  /// Triangle count of every kept component, largest first.
  std::vector<int> component_sizes;

  int num_components() const { return static_cast<int>(component_sizes.size()); }
  int degenerate_faces_removed() const
  {
    return repeated_index_faces_removed + zero_area_faces_removed;
  }
};

/// Cleans `in`. Steps, in this order: drop unused points; weld duplicated positions; drop
/// triangles with a repeated corner and zero-area triangles (closing the crack a removed sliver
/// leaves by splitting the edges its corners lie on); drop duplicated triangles; split
/// non-manifold edges (faces around such an edge are sorted by angle and glued in consistently
/// oriented pairs, the others become boundary) and non-manifold vertices (one copy per fan);
/// orient each component by BFS to the majority orientation; drop small components; compact.
/// The result is manifold and consistently oriented (Topology::is_manifold(),
/// is_consistently_oriented()). Throws InvalidInput for an invalid mesh (validate_mesh) and when
/// nothing is left ("nothing left after cleaning: ..."), InvalidParameter for bad options.
CleanResult clean_mesh(const TriMesh& in, const CleanOptions& options = {});

} // namespace srmesh
