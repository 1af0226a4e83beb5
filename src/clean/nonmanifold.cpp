// Non-manifold edges and vertices split: face edges are glued in pairs (by angle around a
// non-manifold edge), then the corners joined through glued edges form fans and every fan gets
// its own copy of the vertex.
#include "clean/clean_internal.h"

#include "mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace srmesh
{
namespace clean_internal
{
namespace
{

// The slot k of face f whose edge (corner k -> corner k+1) is the undirected edge {a, b}.
int edge_slot(const Face& f, int a, int b)
{
  for (int k = 0; k < 3; ++k)
  {
    const int u = f[k], w = f[(k + 1) % 3];
    if ((u == a && w == b) || (u == b && w == a))
    {
      return k;
    }
  }
  return -1;
}

// Pairs the faces around a non-manifold edge {a, b}: sorted by their angle around the edge,
// neighbours are glued two by two, choosing the cyclic offset that makes the most pairs
// consistently oriented, preferring pairs whose wedge lies behind both faces (the inside of a
// solid when the input is oriented outward). Writes the pairs into `mate` (face-edge ids 3f+k).
void pair_around_edge(const TriMesh& m, int a, int b, const std::vector<int>& faces,
  std::vector<int>& mate)
{
  const int n = static_cast<int>(faces.size());
  const Vec3 pa = m.points[a];
  Vec3 d = m.points[b] - pa;
  d.normalize();
  std::vector<double> angle(n);
  std::vector<int> slot(n), dir(n);
  Vec3 u0 = Vec3::Zero(), v0 = Vec3::Zero();
  for (int i = 0; i < n; ++i)
  {
    const Face& f = m.faces[faces[i]];
    slot[i] = edge_slot(f, a, b);
    dir[i] = f[slot[i]] == a ? 1 : -1;
    Vec3 w = m.points[f[(slot[i] + 2) % 3]] - pa;
    w -= d * d.dot(w);
    if (u0.squaredNorm() == 0.0 && w.squaredNorm() > 0.0)
    {
      u0 = w.normalized();
      v0 = d.cross(u0);
    }
    const double t = std::atan2(w.dot(v0), w.dot(u0));
    angle[i] = std::isfinite(t) ? t : 0.0; // a sliver along the edge (area tolerance 0)
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](int x, int y) { return angle[x] < angle[y]; });
  int best = 0, best_score = -1;
  for (int off = 0; off < n; ++off)
  {
    int score = 0;
    for (int i = 0; i + 1 < n; i += 2)
    {
      const int f = order[(off + i) % n], g = order[(off + i + 1) % n];
      score += (dir[f] != dir[g]) + 2 * (dir[f] == -1 && dir[g] == 1);
    }
    if (score > best_score)
    {
      best_score = score;
      best = off;
    }
  }
  for (int i = 0; i + 1 < n; i += 2)
  {
    const int f = order[(best + i) % n], g = order[(best + i + 1) % n];
    mate[3 * faces[f] + slot[f]] = 3 * faces[g] + slot[g];
    mate[3 * faces[g] + slot[g]] = 3 * faces[f] + slot[f];
  }
}

// Links the corners (3f+i) joined through glued edges (a glued edge whose corners are not
// isolated) and gives every class a vertex: the first class of a vertex keeps it, the others
// get copies (vertex nv + i, copy of copy_of[i]). Writes the vertex of every corner.
void fan_vertices(const TriMesh& m, const std::vector<int>& mate,
  const std::vector<char>& isolated, std::vector<int>& corner_vertex, std::vector<int>& copy_of)
{
  const int nv = m.num_vertices();
  const int nf = m.num_faces();
  MinUnionFind uf(3 * nf);
  for (int s = 0; s < 3 * nf; ++s)
  {
    const int t = mate[s];
    if (t < s)
    {
      continue;
    }
    const int f = s / 3, k = s % 3, g = t / 3, j = t % 3;
    int pairs[2][2];
    if (same_direction(m, s, t))
    {
      pairs[0][0] = 3 * f + k;
      pairs[0][1] = 3 * g + j;
      pairs[1][0] = 3 * f + (k + 1) % 3;
      pairs[1][1] = 3 * g + (j + 1) % 3;
    }
    else
    {
      pairs[0][0] = 3 * f + k;
      pairs[0][1] = 3 * g + (j + 1) % 3;
      pairs[1][0] = 3 * f + (k + 1) % 3;
      pairs[1][1] = 3 * g + j;
    }
    // A glued edge is kept whole or not at all, so every fan is linked by real edges.
    if (isolated[pairs[0][0]] || isolated[pairs[0][1]] || isolated[pairs[1][0]] ||
      isolated[pairs[1][1]])
    {
      continue;
    }
    uf.unite(pairs[0][0], pairs[0][1]);
    uf.unite(pairs[1][0], pairs[1][1]);
  }
  std::vector<int> class_id(3 * static_cast<std::size_t>(nf), -1);
  std::vector<char> taken(nv, 0);
  copy_of.clear();
  for (int c = 0; c < 3 * nf; ++c)
  {
    const int root = uf.find(c);
    if (class_id[root] < 0)
    {
      const int v = m.faces[c / 3][c % 3];
      if (!taken[v])
      {
        taken[v] = 1;
        class_id[root] = v;
      }
      else
      {
        class_id[root] = nv + static_cast<int>(copy_of.size());
        copy_of.push_back(v);
      }
    }
    corner_vertex[c] = class_id[root];
  }
}

// The mesh of the corner vertices, flipped faces reversed.
void build_fan_mesh(const TriMesh& m, const std::vector<char>& flip,
  const std::vector<int>& corner_vertex, const std::vector<int>& copy_of, TriMesh& out)
{
  const int nf = m.num_faces();
  out.points = m.points;
  for (int v : copy_of)
  {
    out.points.push_back(m.points[v]);
  }
  out.faces.resize(nf);
  for (int f = 0; f < nf; ++f)
  {
    out.faces[f] = { corner_vertex[3 * f], corner_vertex[3 * f + 1], corner_vertex[3 * f + 2] };
    if (flip[f])
    {
      std::swap(out.faces[f][1], out.faces[f][2]);
    }
  }
}

// Detaches the faces of over-full or unglued-but-shared edges of the rebuilt mesh `t` (all but
// one glued pair) by isolating their corners on the edge.
void detach_shared_edges(const Topology& t, const std::vector<int>& mate,
  const std::vector<int>& corner_vertex, std::vector<char>& isolated)
{
  for (int e = 0; e < t.num_edges(); ++e)
  {
    const int n = t.edge_face_count(e);
    if (n < 2)
    {
      continue;
    }
    const std::vector<int> faces = t.edge_faces(e);
    const auto& ev = t.edge_vertices(e);
    int keep0 = -1, keep1 = -1;
    for (int f : faces)
    {
      for (int kk = 0; kk < 3; ++kk)
      {
        const int s = 3 * f + kk;
        if (mate[s] >= 0 && std::find(faces.begin(), faces.end(), mate[s] / 3) != faces.end())
        {
          const int a = corner_vertex[s], b = corner_vertex[3 * f + (kk + 1) % 3];
          if ((a == ev[0] && b == ev[1]) || (a == ev[1] && b == ev[0]))
          {
            keep0 = f;
            keep1 = mate[s] / 3;
          }
        }
      }
      if (keep0 >= 0)
      {
        break;
      }
    }
    if (n == 2 && keep0 >= 0)
    {
      continue; // a glued pair, consistent by construction
    }
    for (int i = 0; i < n; ++i)
    {
      const int f = faces[i];
      if (f == keep0 || f == keep1 || (keep0 < 0 && i == 0))
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        const int v = corner_vertex[3 * f + c];
        if (v == ev[0] || v == ev[1])
        {
          isolated[3 * f + c] = 1;
        }
      }
    }
  }
}

} // namespace

std::vector<int> glue_face_edges(const TriMesh& m, CleanResult& r)
{
  const int nf = m.num_faces();
  std::vector<int> mate(3 * static_cast<std::size_t>(nf), -1);
  const Topology topo(m);
  r.nonmanifold_edges = topo.num_nonmanifold_edges();
  r.nonmanifold_vertices = topo.num_nonmanifold_vertices();
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const int n = topo.edge_face_count(e);
    if (n < 2)
    {
      continue;
    }
    const auto& ev = topo.edge_vertices(e);
    if (n == 2)
    {
      const int* faces = topo.edge_faces_begin(e);
      const int s0 = 3 * faces[0] + edge_slot(m.faces[faces[0]], ev[0], ev[1]);
      const int s1 = 3 * faces[1] + edge_slot(m.faces[faces[1]], ev[0], ev[1]);
      mate[s0] = s1;
      mate[s1] = s0;
    }
    else
    {
      pair_around_edge(m, ev[0], ev[1], topo.edge_faces(e), mate);
    }
  }
  return mate;
}

// Corners (3f+i) joined through glued edges form one fan each. A check on the rebuilt mesh
// detaches faces that still share an edge they are not glued on (possible when a fan closes
// around and meets the same neighbour twice) until the mesh is manifold. Without non-manifold
// edges and cuts every glued pair is exactly the pair of faces on an edge, so the rebuilt mesh
// is manifold and oriented by construction: no check is needed. With nothing split and every
// vertex a single fan, every corner keeps its vertex (the classes would be one per vertex).
FanMesh split_into_fans(const TriMesh& m, const std::vector<int>& mate,
  const std::vector<char>& flip, bool orient, const CleanResult& r)
{
  const int nf = m.num_faces();
  const bool need_check = r.nonmanifold_edges > 0 || r.edges_cut_for_orientation > 0;
  const bool keep_vertices = !need_check && r.nonmanifold_vertices == 0;
  FanMesh fans;
  TriMesh& out = fans.mesh;
  if (keep_vertices)
  {
    out.points = m.points;
    out.faces = m.faces;
    for (int f = 0; f < nf; ++f)
    {
      if (flip[f])
      {
        std::swap(out.faces[f][1], out.faces[f][2]);
      }
    }
    return fans;
  }
  std::vector<char> isolated(3 * static_cast<std::size_t>(nf), 0);
  std::vector<int> corner_vertex(3 * static_cast<std::size_t>(nf));
  for (int round = 0;; ++round)
  {
    if (round > 50)
    {
      throw ProcessingError("cleaning could not make the mesh manifold");
    }
    fan_vertices(m, mate, isolated, corner_vertex, fans.copy_of);
    build_fan_mesh(m, flip, corner_vertex, fans.copy_of, out);
    if (!need_check)
    {
      return fans;
    }
    const Topology t(out);
    if (t.is_manifold() && (!orient || t.is_consistently_oriented(out)))
    {
      fans.num_components = t.face_components(fans.comp);
      return fans;
    }
    detach_shared_edges(t, mate, corner_vertex, isolated);
  }
}

} // namespace clean_internal
} // namespace srmesh
