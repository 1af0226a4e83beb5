#include "mesh/topology.h"

#include <algorithm>
#include <limits>
#include <string>
#include <numeric>

namespace srmesh
{

int find_root(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

Topology::Topology(const TriMesh& mesh)
  : num_vertices_(mesh.num_vertices())
{
  const int nf = mesh.num_faces();
  const int nv = num_vertices_;
  if (nf > std::numeric_limits<int>::max() / 3)
  {
    throw InvalidInput("the mesh has too many triangles (" + std::to_string(nf) + ")");
  }
  // Undirected edges ordered by (a, b) = (min, max), the faces of an edge in generation order
  // (face, corner). The half-edges are bucketed by a (one counting pass; the generation order
  // is kept inside each bucket), then every bucket, a handful of entries, is sorted by b with a
  // stable insertion sort. Same order as a full sort by (a, b, face, corner), in O(F + V) with
  // one pass over 8-byte entries.
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
  {
    const Face& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const int u = t[k], w = t[k == 2 ? 0 : k + 1];
      if (u < 0 || u >= nv || w < 0 || w >= nv)
      {
        throw InvalidInput("triangle " + std::to_string(f) + " has an invalid point index");
      }
      ++start[std::min(u, w) + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  struct Entry
  {
    int b, corner; // corner = 3 face + k
  };
  std::vector<Entry> he(3 * static_cast<std::size_t>(nf));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
    {
      const Face& t = mesh.faces[f];
      for (int k = 0; k < 3; ++k)
      {
        const int u = t[k], w = t[k == 2 ? 0 : k + 1];
        he[fill[std::min(u, w)]++] = { std::max(u, w), 3 * f + k };
      }
    }
  }
  face_edges_.assign(nf, { -1, -1, -1 });
  edge_vertices_.reserve(he.size() / 2 + 16);
  edge_face_.resize(he.size());
  edge_face_offset_.reserve(he.size() / 2 + 17);
  edge_face_offset_.push_back(0);
  int next_face = 0;
  for (int a = 0; a < nv; ++a)
  {
    Entry* first = he.data() + start[a];
    Entry* last = he.data() + start[a + 1];
    for (Entry* i = first + 1; i < last; ++i)
    {
      const Entry x = *i;
      Entry* j = i;
      while (j > first && (j - 1)->b > x.b)
      {
        *j = *(j - 1);
        --j;
      }
      *j = x;
    }
    for (Entry* i = first; i < last;)
    {
      const int e = static_cast<int>(edge_vertices_.size());
      edge_vertices_.push_back({ a, i->b });
      Entry* j = i;
      while (j < last && j->b == i->b)
      {
        face_edges_[j->corner / 3][j->corner % 3] = e;
        edge_face_[next_face++] = j->corner / 3;
        ++j;
      }
      edge_face_offset_.push_back(next_face);
      i = j;
    }
  }
  // Vertex -> faces.
  vf_offset_.assign(nv + 1, 0);
  for (const Face& f : mesh.faces)
  {
    for (int v : f)
    {
      ++vf_offset_[v + 1];
    }
  }
  std::partial_sum(vf_offset_.begin(), vf_offset_.end(), vf_offset_.begin());
  vf_.resize(vf_offset_[nv]);
  {
    std::vector<int> fill(vf_offset_.begin(), vf_offset_.end() - 1);
    for (int f = 0; f < nf; ++f)
    {
      for (int v : mesh.faces[f])
      {
        vf_[fill[v]++] = f;
      }
    }
  }
  // Vertex -> vertices through edges.
  vv_offset_.assign(nv + 1, 0);
  for (const auto& e : edge_vertices_)
  {
    ++vv_offset_[e[0] + 1];
    ++vv_offset_[e[1] + 1];
  }
  std::partial_sum(vv_offset_.begin(), vv_offset_.end(), vv_offset_.begin());
  vv_.resize(vv_offset_[nv]);
  vv_edge_.resize(vv_offset_[nv]);
  {
    std::vector<int> fill(vv_offset_.begin(), vv_offset_.end() - 1);
    for (int e = 0; e < num_edges(); ++e)
    {
      const auto& ev = edge_vertices_[e];
      vv_edge_[fill[ev[0]]] = e;
      vv_[fill[ev[0]]++] = ev[1];
      vv_edge_[fill[ev[1]]] = e;
      vv_[fill[ev[1]]++] = ev[0];
    }
  }
  boundary_vertex_.assign(nv, 0);
  for (int e = 0; e < num_edges(); ++e)
  {
    if (edge_face_count(e) == 1)
    {
      boundary_vertex_[edge_vertices_[e][0]] = 1;
      boundary_vertex_[edge_vertices_[e][1]] = 1;
    }
  }
}

std::vector<int> Topology::edge_faces(int e) const
{
  return std::vector<int>(edge_face_.begin() + edge_face_offset_[e],
    edge_face_.begin() + edge_face_offset_[e + 1]);
}

int Topology::opposite_face(int f, int k) const
{
  const int e = face_edges_[f][k];
  if (edge_face_count(e) != 2)
  {
    return -1;
  }
  const int f0 = edge_face_[edge_face_offset_[e]];
  const int f1 = edge_face_[edge_face_offset_[e] + 1];
  return f0 == f ? f1 : f0;
}

int Topology::find_edge(int a, int b) const
{
  if (a < 0 || a >= num_vertices_)
  {
    return -1;
  }
  for (int i = vv_offset_[a]; i < vv_offset_[a + 1]; ++i)
  {
    if (vv_[i] == b)
    {
      return vv_edge_[i];
    }
  }
  return -1;
}

int Topology::num_boundary_edges() const
{
  int n = 0;
  for (int e = 0; e < num_edges(); ++e)
  {
    n += edge_face_count(e) == 1;
  }
  return n;
}

int Topology::num_nonmanifold_edges() const
{
  int n = 0;
  for (int e = 0; e < num_edges(); ++e)
  {
    n += edge_face_count(e) > 2;
  }
  return n;
}

int Topology::num_nonmanifold_vertices() const
{
  // A vertex is manifold when its faces, linked through the edges at the vertex that have
  // exactly two faces, form one connected fan.
  int bad = 0;
  std::vector<int> parent;
  for (int v = 0; v < num_vertices_; ++v)
  {
    const int n = vertex_face_count(v);
    if (n <= 1)
    {
      continue;
    }
    const int* local = vf_.data() + vf_offset_[v];
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) { return find_root(parent, x); };
    auto index_of = [&](int f) {
      return static_cast<int>(std::find(local, local + n, f) - local);
    };
    int roots = n;
    for (int i = vv_offset_[v]; i < vv_offset_[v + 1]; ++i)
    {
      const int e = vv_edge_[i];
      if (edge_face_count(e) != 2)
      {
        continue;
      }
      const int a = find(index_of(edge_face_[edge_face_offset_[e]]));
      const int b = find(index_of(edge_face_[edge_face_offset_[e] + 1]));
      if (a != b)
      {
        parent[a] = b;
        --roots;
      }
    }
    bad += roots > 1;
  }
  return bad;
}

std::vector<std::vector<int>> Topology::boundary_loops() const
{
  // Walk boundary edges; each boundary vertex of a manifold mesh has exactly two.
  std::vector<char> used(num_edges(), 0);
  std::vector<std::vector<int>> loops;
  for (int e0 = 0; e0 < num_edges(); ++e0)
  {
    if (used[e0] || edge_face_count(e0) != 1)
    {
      continue;
    }
    std::vector<int> loop;
    int e = e0;
    int start = edge_vertices_[e0][0];
    int v = start;
    while (true)
    {
      used[e] = 1;
      loop.push_back(v);
      const auto& ev = edge_vertices_[e];
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (w == start)
      {
        break;
      }
      int next = -1;
      for (int i = vv_offset_[w]; i < vv_offset_[w + 1]; ++i)
      {
        const int c = vv_edge_[i];
        if (!used[c] && edge_face_count(c) == 1)
        {
          next = c;
          break;
        }
      }
      if (next < 0)
      {
        break; // open chain through a non-manifold vertex
      }
      v = w;
      e = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

int Topology::face_components(std::vector<int>& component) const
{
  const int nf = num_faces();
  component.assign(nf, -1);
  int count = 0;
  std::vector<int> stack;
  for (int f0 = 0; f0 < nf; ++f0)
  {
    if (component[f0] >= 0)
    {
      continue;
    }
    component[f0] = count;
    stack.push_back(f0);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int e = face_edges_[f][k];
        for (int i = edge_face_offset_[e]; i < edge_face_offset_[e + 1]; ++i)
        {
          const int g = edge_face_[i];
          if (component[g] < 0)
          {
            component[g] = count;
            stack.push_back(g);
          }
        }
      }
    }
    ++count;
  }
  return count;
}

int Topology::euler_characteristic() const
{
  int used = 0;
  for (int v = 0; v < num_vertices_; ++v)
  {
    used += is_used(v);
  }
  return used - num_edges() + num_faces();
}

bool Topology::is_consistently_oriented(const TriMesh& mesh) const
{
  for (int e = 0; e < num_edges(); ++e)
  {
    if (edge_face_count(e) != 2)
    {
      continue;
    }
    const int a = edge_vertices_[e][0];
    int dir[2];
    for (int i = 0; i < 2; ++i)
    {
      const Face& f = mesh.faces[edge_face_[edge_face_offset_[e] + i]];
      dir[i] = 0;
      for (int k = 0; k < 3; ++k)
      {
        if (f[k] == a && (f[(k + 1) % 3] == edge_vertices_[e][1]))
        {
          dir[i] = 1;
        }
        else if (f[k] == edge_vertices_[e][1] && f[(k + 1) % 3] == a)
        {
          dir[i] = -1;
        }
      }
    }
    if (dir[0] == dir[1])
    {
      return false;
    }
  }
  return true;
}

} // namespace srmesh
