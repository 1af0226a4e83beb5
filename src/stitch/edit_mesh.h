// The editing mesh of the passes that change the connectivity in place (edge flips, splits,
// collapses).
//
// One small class rather than a halfedge library: the passes visit faces and edges in a fixed
// order (face index, or a sorted candidate list) and their results depend on that order, so
// they keep the indexed face list of TriMesh and edit it in place; a face keeps its index
// through flips, and new faces and vertices are appended. A halfedge structure such as
// OpenMesh renumbers on garbage collection and orders its circulators differently, which would
// change which edges are flipped.
#pragma once

#include "mesh/tri_mesh.h"

#include <cstdint>
#include <vector>

namespace srmesh
{

/// A TriMesh under local edits. Every vertex knows its live faces (in the order they were
/// made theirs: ascending face index until a face is edited); faces may die (kill_face) and be
/// added. Edges are not stored: they are found through the faces of their ends. boundary(v)
/// is whether v lay on a boundary edge (an edge with one face) of the mesh given to the
/// constructor; vertices added later are interior unless add_vertex says otherwise.
class EdgeMesh
{
public:
  explicit EdgeMesh(TriMesh& mesh);

  TriMesh& mesh() { return *mesh_; }
  bool boundary(int v) const { return boundary_[v] != 0; }
  const std::vector<int>& faces_of(int v) const { return vf_[v]; }
  bool used(int v) const { return !vf_[v].empty(); }
  bool alive(int f) const { return alive_[f] != 0; }

  /// The live face with the directed edge a -> b (-1 when none), and its third vertex.
  int directed_face(int a, int b, int* third) const;
  bool has_edge(int a, int b) const;
  /// The distinct neighbours of v, in the order its faces list them.
  void neighbors(int v, std::vector<int>& out) const;
  /// Number of distinct neighbours (= edges) of v.
  int valence(int v) const;
  /// The vertex of face `f` that is neither `a` nor `b` (-1 when there is none).
  int third(int f, int a, int b) const;
  /// The live faces of the edge (a, b) in the order of a's face list: the first two in
  /// `faces`; returns how many there are.
  int edge_faces(int a, int b, int faces[2]) const;
  /// The face `g` across the edge (a, b) of face `f` and its vertex `d` off the edge; false
  /// unless the edge has exactly two faces (a boundary or non-manifold edge) and g a third
  /// vertex.
  bool opposite(int f, int a, int b, int& g, int& d) const;
  /// edge_key of every edge with exactly two faces, ascending.
  std::vector<std::uint64_t> interior_edges() const;

  /// A new vertex; `on_boundary` marks it as a boundary vertex (a split of a boundary edge).
  int add_vertex(const Vec3& p, bool on_boundary = false);
  int add_face(const Face& t);
  void set_face(int f, const Face& t);
  void kill_face(int f);

  /// Flips the edge (a, b) shared by f = (a, b, c) and g = (b, a, d): f becomes (a, d, c) and
  /// g becomes (d, b, c). The caller checks that (c, d) is no edge yet.
  void flip(int f, int g, int a, int b, int c, int d);
  /// Splits the edge (a, b) shared by f = (a, b, c) and g = (b, a, d) at a new vertex m at `p`:
  /// f becomes (a, m, c), g becomes (b, m, d) and (m, b, c), (m, a, d) are appended. Returns m.
  int split(int f, int g, int a, int b, int c, int d, const Vec3& p);

private:
  void erase(int v, int f);

  TriMesh* mesh_;
  std::vector<std::vector<int>> vf_;
  std::vector<char> alive_;
  std::vector<char> boundary_;
};

/// Whether flipping the edge (a, b) of the pair (a, b, c), (b, a, d) to (c, d) is free of
/// folds: both new triangles face the way the pair did and the cosine of the angle between
/// their normals exceeds `min_cos` (0: they only must not face apart).
bool flip_keeps_facing(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd,
  double min_cos = 0.0);

/// The smaller of the smallest angles (degrees) of the pair (a, b, c), (b, a, d) before the
/// flip of (a, b), and of (a, d, c), (d, b, c) after it.
struct FlipAngles
{
  double before = 0;
  double after = 0;
};
FlipAngles flip_angles(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd);

/// Removes the faces f with drop[f] set (faces past the end of `drop` stay), keeping the order
/// of the rest; `face_data` (one entry per face, optional) follows. Points are left as they are.
void remove_faces(TriMesh& mesh, const std::vector<char>& drop, std::vector<int>* face_data);

/// Removes the vertices no face uses, keeping the order of the others, and renumbers the faces.
void remove_unused_vertices(TriMesh& mesh);

} // namespace srmesh
