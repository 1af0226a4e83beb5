// Private to src/clean: the steps of clean_mesh (clean.cpp), one concept per file.
//   weld.cpp          exact and tolerance welding of points
//   degenerate.cpp    degenerate and duplicated triangles, cracks left by removed slivers
//   nonmanifold.cpp   face edges glued in pairs, vertices split into one copy per fan
//   orientation.cpp   orientation by breadth-first search over the glued edges
//   components.cpp    components, small ones dropped, the output compacted
// Face-edge ids: 3f + k is the edge from corner k to corner k + 1 of face f; `mate` holds, for
// every face edge, the face edge it is glued to (-1: none).
#pragma once

#include "clean/clean.h"

#include <numeric>
#include <vector>

namespace srmesh
{
namespace clean_internal
{

// Union-find whose root is always the smallest element of a set.
class MinUnionFind
{
public:
  explicit MinUnionFind(int n)
    : parent_(n)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int x)
  {
    while (parent_[x] != x)
    {
      x = parent_[x] = parent_[parent_[x]];
    }
    return x;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a < b)
    {
      parent_[b] = a;
    }
    else if (b < a)
    {
      parent_[a] = b;
    }
  }

private:
  std::vector<int> parent_;
};

/// Whether the glued face edges s and t run the shared edge in the same direction.
inline bool same_direction(const TriMesh& m, int s, int t)
{
  return m.faces[s / 3][s % 3] == m.faces[t / 3][t % 3];
}

// weld.cpp

/// Welds used points with exactly equal coordinates, then (tolerance > 0) points closer than
/// `h`. Returns the representative (smallest index) of every point.
std::vector<int> weld(const std::vector<Vec3>& p, const std::vector<char>& used, double h);

// degenerate.cpp

/// The input's faces on the welded points (`rep`) without those with a repeated corner or of
/// zero area (|(b - a) x (c - a)| <= area_tolerance * L^2, L the face's longest edge); `fmap`
/// gets the input face of each, `sliver_vertex` the corners of the zero-area faces removed.
/// Counts the removals in `r`.
TriMesh remove_degenerate_faces(const TriMesh& in, const std::vector<int>& rep,
  double area_tolerance, std::vector<int>& fmap, std::vector<int>& sliver_vertex, CleanResult& r);

/// Removes every face with the same three corners as an earlier one (whatever their order).
void remove_duplicate_faces(TriMesh& m, std::vector<int>& fmap, CleanResult& r);

/// Closes the cracks that removed zero-area triangles leave (see degenerate.cpp); corners are
/// looked for within `slack` (a length) of an edge's x range.
void close_sliver_cracks(TriMesh& m, std::vector<int>& fmap, std::vector<int> corners,
  double area_tolerance, double slack, CleanResult& r);

// nonmanifold.cpp

/// The gluing of the face edges: the two faces of a manifold edge glued to each other, the
/// faces around a non-manifold edge paired by angle. Counts the non-manifold edges and
/// vertices in `r`.
std::vector<int> glue_face_edges(const TriMesh& m, CleanResult& r);

/// The mesh rebuilt with one vertex per fan of glued corners (flipped faces reversed).
struct FanMesh
{
  TriMesh mesh;
  std::vector<int> copy_of; ///< input vertex of every vertex copy (vertex nv + i)
  std::vector<int> comp;    ///< face components when computed on the way, else empty
  int num_components = -1;  ///< -1: not computed
};

FanMesh split_into_fans(const TriMesh& m, const std::vector<int>& mate,
  const std::vector<char>& flip, bool orient, const CleanResult& r);

// orientation.cpp

/// The faces to flip so that every component glued through `mate` is consistently oriented
/// (to the majority of its faces); glued edges that cannot be made consistent are cut. Without
/// `orient`, no face flips and every inconsistent glued edge is cut.
std::vector<char> orient_faces(
  const TriMesh& m, bool orient, std::vector<int>& mate, CleanResult& r);

// components.cpp

/// Face components through the glued edges; returns their number.
int glued_components(const std::vector<int>& mate, int nf, std::vector<int>& comp);

/// Which components stay: the largest, and those with at least min_faces faces. Records the
/// sizes kept and the removals in `r`.
std::vector<char> kept_components(
  const std::vector<int>& comp, int num_components, int min_faces, CleanResult& r);

/// r.mesh, r.vertex_map and r.face_map from the kept faces of `fans`, vertices in index order
/// (copies after the input's points); counts the vertex copies that survived.
void compact_output(const FanMesh& fans, const std::vector<char>& keep_comp,
  const std::vector<int>& comp, const std::vector<int>& fmap, int nv, CleanResult& r);

} // namespace clean_internal
} // namespace srmesh
