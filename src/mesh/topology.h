// Edge and vertex adjacency of a triangle mesh, built once and shared by every stage.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

/// Root of x in a union-find forest (`parent[r] == r` at roots), halving the path on the way.
int find_root(std::vector<int>& parent, int x);

/// Undirected edges, edge-face and vertex-face incidence, boundary loops and components.
/// Works on any triangle soup (non-manifold edges are counted, not rejected).
class Topology
{
public:
  explicit Topology(const TriMesh& mesh);

  int num_vertices() const { return num_vertices_; }
  int num_faces() const { return static_cast<int>(face_edges_.size()); }
  int num_edges() const { return static_cast<int>(edge_vertices_.size()); }

  /// Vertices {a, b} of edge e with a < b.
  const std::array<int, 2>& edge_vertices(int e) const { return edge_vertices_[e]; }
  /// Edge k of face f joins corners k and (k+1)%3.
  int face_edge(int f, int k) const { return face_edges_[f][k]; }
  /// Faces using edge e (one for a boundary edge, two for a manifold interior edge).
  std::vector<int> edge_faces(int e) const;
  /// The same faces without a copy: [edge_faces_begin(e), edge_faces_end(e)).
  const int* edge_faces_begin(int e) const { return edge_face_.data() + edge_face_offset_[e]; }
  const int* edge_faces_end(int e) const { return edge_face_.data() + edge_face_offset_[e + 1]; }
  int edge_face_count(int e) const { return edge_face_offset_[e + 1] - edge_face_offset_[e]; }
  /// The face across edge k of face f, or -1 on a boundary (or a non-manifold edge).
  int opposite_face(int f, int k) const;
  /// Edge joining a and b, or -1.
  int find_edge(int a, int b) const;

  /// Faces around vertex v (unordered).
  const int* vertex_faces_begin(int v) const { return vf_.data() + vf_offset_[v]; }
  const int* vertex_faces_end(int v) const { return vf_.data() + vf_offset_[v + 1]; }
  int vertex_face_count(int v) const { return vf_offset_[v + 1] - vf_offset_[v]; }
  /// Vertices adjacent to v through an edge (unordered, unique).
  const int* neighbors_begin(int v) const { return vv_.data() + vv_offset_[v]; }
  const int* neighbors_end(int v) const { return vv_.data() + vv_offset_[v + 1]; }
  int valence(int v) const { return vv_offset_[v + 1] - vv_offset_[v]; }

  bool is_boundary_edge(int e) const { return edge_face_count(e) == 1; }
  bool is_boundary_vertex(int v) const { return boundary_vertex_[v] != 0; }
  /// A vertex used by at least one face.
  bool is_used(int v) const { return vertex_face_count(v) > 0; }

  int num_boundary_edges() const;
  int num_nonmanifold_edges() const;
  /// Vertices whose incident faces do not form a single fan (pinched / bow-tie vertices).
  int num_nonmanifold_vertices() const;
  /// Boundary loops as vertex cycles (only for edges with exactly one face). Loops through
  /// non-manifold boundary vertices are split where they touch.
  std::vector<std::vector<int>> boundary_loops() const;
  /// Connected component of every face (through shared edges); returns the component count.
  int face_components(std::vector<int>& component) const;
  /// V - E + F over used vertices.
  int euler_characteristic() const;
  /// Every edge has one or two faces and every vertex a single fan.
  bool is_manifold() const { return num_nonmanifold_edges() == 0 && num_nonmanifold_vertices() == 0; }
  /// Every interior edge is used in opposite directions by its two faces.
  bool is_consistently_oriented(const TriMesh& mesh) const;

private:
  int num_vertices_ = 0;
  std::vector<std::array<int, 2>> edge_vertices_;
  std::vector<std::array<int, 3>> face_edges_;
  std::vector<int> edge_face_offset_, edge_face_;
  std::vector<int> vf_offset_, vf_;
  std::vector<int> vv_offset_, vv_, vv_edge_;
  std::vector<char> boundary_vertex_;
};

} // namespace srmesh
