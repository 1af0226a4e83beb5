// The editing mesh of the passes that flip and split edges in place.
//
// One small class rather than a halfedge library: the flip and split passes visit faces and
// edges in a fixed order (face index, or a sorted candidate list) and their results depend on
// that order, so they keep the indexed face list of TriMesh and edit it in place. A halfedge
// structure (e.g. OpenMesh) would renumber and reorder on garbage collection and so change
// which edges are flipped.
#pragma once

#include "mesh/tri_mesh.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace srmesh
{

/// A TriMesh under edge flips and splits. Keeps, for every edge (edge_key), its faces {f, g}
/// (g = -1 on a boundary edge, -2 when three or more faces use it: such an edge is never
/// edited), the valence (number of distinct edges) of every vertex and whether it lies on a
/// boundary edge. The boundary flags are those of the mesh given to the constructor (flips and
/// splits of interior edges do not change them).
class EdgeMesh
{
public:
  explicit EdgeMesh(TriMesh& mesh);

  TriMesh& mesh() { return *mesh_; }
  int valence(int v) const { return valence_[v]; }
  bool on_boundary(int v) const { return on_boundary_[v] != 0; }
  bool has_edge(int a, int b) const;
  /// Every edge -> its faces (see the class comment).
  const std::unordered_map<std::uint64_t, std::array<int, 2>>& edges() const { return edge_faces_; }

  /// The vertex of face `f` that is neither `a` nor `b` (-1 when there is none).
  int third(int f, int a, int b) const;
  /// The face `g` across the interior edge (a, b) of face `f` and its vertex `d` off the edge;
  /// false on a boundary or non-manifold edge, or when g has no third vertex.
  bool opposite(int f, int a, int b, int& g, int& d) const;

  /// Flips the edge (a, b) shared by f = (a, b, c) and g = (b, a, d): f becomes (a, d, c) and
  /// g becomes (d, b, c). The caller checks that (c, d) is no edge yet.
  void flip(int f, int g, int a, int b, int c, int d);
  /// Splits the interior edge (a, b) shared by f = (a, b, c) and g = (b, a, d) at a new vertex
  /// at `p`: f becomes (a, m, c), g becomes (b, m, d) and (m, b, c), (m, a, d) are appended.
  /// Returns m.
  int split(int f, int g, int a, int b, int c, int d, const Vec3& p);

private:
  void replace_face(int a, int b, int from, int to);
  void add_edge_face(int a, int b, int f);

  TriMesh* mesh_;
  std::unordered_map<std::uint64_t, std::array<int, 2>> edge_faces_;
  std::vector<int> valence_;
  std::vector<char> on_boundary_;
};

/// Removes the faces f with drop[f] set (faces past the end of `drop` stay), keeping the order
/// of the rest; `face_data` (one entry per face, optional) follows. Points are left as they are.
void remove_faces(TriMesh& mesh, const std::vector<char>& drop, std::vector<int>* face_data);

/// Removes the vertices no face uses, keeping the order of the others, and renumbers the faces.
void remove_unused_vertices(TriMesh& mesh);

} // namespace srmesh
