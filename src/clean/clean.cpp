#include "clean/clean.h"

#include "mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace srmesh
{
namespace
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

void check_options(const CleanOptions& o)
{
  if (!(o.weld_tolerance >= 0.0 && o.weld_tolerance <= 0.1))
  {
    throw InvalidParameter(
      "weld tolerance must be in [0, 0.1] (relative to the bounding-box diagonal), got " +
      std::to_string(o.weld_tolerance));
  }
  if (!(o.area_tolerance >= 0.0 && o.area_tolerance <= 1e-2))
  {
    throw InvalidParameter(
      "area tolerance must be in [0, 0.01] (relative to the squared diagonal), got " +
      std::to_string(o.area_tolerance));
  }
  if (o.min_component_faces < 1)
  {
    throw InvalidParameter(
      "minimum component size must be at least 1 triangle, got " +
      std::to_string(o.min_component_faces));
  }
}

// Welds used points with exactly equal coordinates, then (tolerance > 0) points closer than
// `h`. Returns the representative (smallest index) of every point.
std::vector<int> weld(const std::vector<Vec3>& p, const std::vector<char>& used, double h)
{
  const int n = static_cast<int>(p.size());
  std::vector<int> rep(n);
  std::iota(rep.begin(), rep.end(), 0);
  // Sorted by (x, y, z, index), the positions next to their indices (a contiguous sort).
  struct Key
  {
    double x, y, z;
    int v;
  };
  std::vector<Key> order;
  order.reserve(n);
  for (int v = 0; v < n; ++v)
  {
    if (used[v])
    {
      order.push_back({ p[v][0], p[v][1], p[v][2], v });
    }
  }
  std::sort(order.begin(), order.end(), [](const Key& a, const Key& b) {
    if (a.x != b.x)
      return a.x < b.x;
    if (a.y != b.y)
      return a.y < b.y;
    if (a.z != b.z)
      return a.z < b.z;
    return a.v < b.v;
  });
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    if (p[order[i].v] == p[order[i - 1].v])
    {
      rep[order[i].v] = rep[order[i - 1].v];
    }
  }
  if (!(h > 0.0))
  {
    return rep;
  }
  // Tolerance weld among the exact representatives: uniform grid of cell size h, 27 cells.
  MinUnionFind uf(n);
  struct KeyHash
  {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const
    {
      return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, KeyHash> grid;
  for (int v = 0; v < n; ++v)
  {
    if (!used[v] || rep[v] != v)
    {
      continue;
    }
    std::array<std::int64_t, 3> key;
    for (int d = 0; d < 3; ++d)
    {
      key[d] = static_cast<std::int64_t>(std::floor(p[v][d] / h));
    }
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto it = grid.find({ key[0] + dx, key[1] + dy, key[2] + dz });
          if (it == grid.end())
            continue;
          for (int u : it->second)
          {
            if ((p[u] - p[v]).norm() <= h)
            {
              uf.unite(u, v);
            }
          }
        }
    grid[key].push_back(v);
  }
  for (int v = 0; v < n; ++v)
  {
    if (used[v])
    {
      rep[v] = uf.find(rep[v]);
    }
  }
  return rep;
}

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

// A zero-area triangle whose corner lies inside its opposite edge leaves a crack when removed:
// the faces on either side meet the line in different vertices (T-junctions). Such a crack is
// closed by splitting every boundary edge between corners of removed triangles at the corners
// lying on it (|(b - a) x (p - a)| <= area_limit, strictly between a and b), repeated until no
// edge changes (the CGAL test mesh degtri_sliding becomes one sheet again).
void close_sliver_cracks(TriMesh& m, std::vector<int>& fmap, std::vector<int> corners,
  double area_limit, CleanResult& r)
{
  if (corners.empty())
  {
    return;
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  auto is_corner = [&](int v) { return std::binary_search(corners.begin(), corners.end(), v); };
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
      static_cast<std::uint32_t>(std::max(a, b));
  };
  // Corners sorted by x: the candidates for an edge are found by binary search on its x range.
  std::vector<int> by_x = corners;
  std::sort(by_x.begin(), by_x.end(), [&](int u, int w) { return m.points[u][0] < m.points[w][0]; });
  std::vector<double> xs(by_x.size());
  for (std::size_t i = 0; i < by_x.size(); ++i)
  {
    xs[i] = m.points[by_x[i]][0];
  }
  const double slack = std::sqrt(area_limit) + 1e-300;
  std::unordered_map<std::uint64_t, int> count;
  for (const Face& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (is_corner(f[k]) && is_corner(f[(k + 1) % 3]))
      {
        ++count[key(f[k], f[(k + 1) % 3])];
      }
    }
  }
  auto add = [&](int u, int w, int d) {
    if (is_corner(u) && is_corner(w))
    {
      count[key(u, w)] += d;
    }
  };
  // Faces appended by a split are visited too; a split face is checked again on the same edge.
  for (std::size_t fi = 0; fi < m.faces.size(); ++fi)
  {
    for (int k = 0; k < 3;)
    {
      const int a = m.faces[fi][k], b = m.faces[fi][(k + 1) % 3], c = m.faces[fi][(k + 2) % 3];
      if (!is_corner(a) || !is_corner(b) || count[key(a, b)] != 1)
      {
        ++k;
        continue;
      }
      const Vec3 ab = m.points[b] - m.points[a];
      const double x0 = std::min(m.points[a][0], m.points[b][0]) - slack;
      const double x1 = std::max(m.points[a][0], m.points[b][0]) + slack;
      int best = -1;
      double best_t = 2.0;
      for (std::size_t i = std::lower_bound(xs.begin(), xs.end(), x0) - xs.begin();
           i < xs.size() && xs[i] <= x1; ++i)
      {
        const int p = by_x[i];
        if (p == a || p == b || p == c)
        {
          continue;
        }
        const Vec3 ap = m.points[p] - m.points[a];
        const double t = ap.dot(ab) / ab.squaredNorm();
        if (t > 0.0 && t < 1.0 && ab.cross(ap).norm() <= area_limit && t < best_t)
        {
          best = p;
          best_t = t;
        }
      }
      const Vec3 n1 = best < 0 ? Vec3::Zero()
                               : Vec3((m.points[best] - m.points[a]).cross(m.points[c] - m.points[a]));
      const Vec3 n2 = best < 0 ? Vec3::Zero()
                               : Vec3((m.points[b] - m.points[best]).cross(m.points[c] - m.points[best]));
      if (best < 0 || !(n1.norm() > area_limit && n2.norm() > area_limit))
      {
        ++k;
        continue;
      }
      add(a, b, -1);
      add(a, best, 1);
      add(best, b, 1);
      add(best, c, 2);
      m.faces[fi] = { a, best, c };
      m.faces.push_back({ best, b, c });
      fmap.push_back(fmap[fi]);
      ++r.crack_edges_split;
      // edge k of face fi is now (a, best): look at it again
    }
  }
}

} // namespace

CleanResult clean_mesh(const TriMesh& in, const CleanOptions& options)
{
  check_options(options);
  validate_mesh(in);
  CleanResult r;
  r.input_vertices = in.num_vertices();
  r.input_faces = in.num_faces();
  const int nv = in.num_vertices();

  // 1. Unused points.
  std::vector<char> used(nv, 0);
  for (const Face& f : in.faces)
  {
    for (int v : f)
    {
      used[v] = 1;
    }
  }
  std::vector<Vec3> used_points;
  for (int v = 0; v < nv; ++v)
  {
    if (used[v])
    {
      used_points.push_back(in.points[v]);
    }
  }
  r.unused_vertices_removed = nv - static_cast<int>(used_points.size());
  const double diag = bounding_box_diagonal(used_points);
  report_progress(options.progress, 0.05);

  // 2. Weld.
  const std::vector<int> rep = weld(in.points, used, options.weld_tolerance * diag);
  for (int v = 0; v < nv; ++v)
  {
    r.welded_vertices += used[v] && rep[v] != v;
  }
  report_progress(options.progress, 0.2);

  // 3. Degenerate triangles, 4. duplicated triangles.
  TriMesh m;
  m.points = in.points;
  std::vector<int> fmap;
  std::vector<int> sliver_vertex; // corners of the zero-area triangles removed
  const double area_limit = options.area_tolerance * diag * diag;
  for (int fi = 0; fi < in.num_faces(); ++fi)
  {
    const Face f = { rep[in.faces[fi][0]], rep[in.faces[fi][1]], rep[in.faces[fi][2]] };
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
    {
      ++r.repeated_index_faces_removed;
      continue;
    }
    const Vec3 n = (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
    if (!(n.norm() > area_limit))
    {
      ++r.zero_area_faces_removed;
      for (int v : f)
      {
        sliver_vertex.push_back(v);
      }
      continue;
    }
    m.faces.push_back(f);
    fmap.push_back(fi);
  }
  {
    // Sorted (smallest, middle, largest corner, index): bucketed by the smallest corner (the
    // index order is kept in a bucket), then each bucket, a few faces, by insertion sort.
    std::vector<std::array<int, 4>> keys(m.faces.size());
    {
      std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
      for (const Face& f : m.faces)
      {
        ++start[std::min({ f[0], f[1], f[2] }) + 1];
      }
      std::partial_sum(start.begin(), start.end(), start.begin());
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < m.faces.size(); ++i)
      {
        Face s = m.faces[i];
        std::sort(s.begin(), s.end());
        keys[fill[s[0]]++] = { s[0], s[1], s[2], static_cast<int>(i) };
      }
      for (int v = 0; v < nv; ++v)
      {
        std::array<int, 4>* first = keys.data() + start[v];
        std::array<int, 4>* last = keys.data() + start[v + 1];
        for (std::array<int, 4>* i = first + 1; i < last; ++i)
        {
          const std::array<int, 4> x = *i;
          std::array<int, 4>* j = i;
          while (j > first && x < *(j - 1))
          {
            *j = *(j - 1);
            --j;
          }
          *j = x;
        }
      }
    }
    std::vector<char> keep(m.faces.size(), 1);
    for (std::size_t i = 1; i < keys.size(); ++i)
    {
      if (keys[i][0] == keys[i - 1][0] && keys[i][1] == keys[i - 1][1] &&
        keys[i][2] == keys[i - 1][2])
      {
        keep[keys[i][3]] = 0;
        ++r.duplicate_faces_removed;
      }
    }
    std::size_t w = 0;
    for (std::size_t i = 0; i < m.faces.size(); ++i)
    {
      if (keep[i])
      {
        m.faces[w] = m.faces[i];
        fmap[w] = fmap[i];
        ++w;
      }
    }
    m.faces.resize(w);
    fmap.resize(w);
  }
  close_sliver_cracks(m, fmap, sliver_vertex, area_limit, r);
  if (m.faces.empty())
  {
    throw InvalidInput("nothing left after cleaning: all " + std::to_string(r.input_faces) +
      " triangles are degenerate or duplicated (" +
      std::to_string(r.repeated_index_faces_removed) + " with a repeated corner, " +
      std::to_string(r.zero_area_faces_removed) + " of zero area, " +
      std::to_string(r.duplicate_faces_removed) + " duplicated)");
  }
  report_progress(options.progress, 0.35);

  // 5. Gluing: which face edges stay attached to each other.
  const int nf = m.num_faces();
  std::vector<int> mate(3 * static_cast<std::size_t>(nf), -1);
  {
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
  }
  report_progress(options.progress, 0.5);

  // Same direction along the shared edge (face-edge ids s, t glued to each other)?
  auto same_direction = [&](int s, int t) {
    return m.faces[s / 3][s % 3] == m.faces[t / 3][t % 3];
  };
  auto cut = [&](int s) {
    const int t = mate[s];
    mate[s] = -1;
    mate[t] = -1;
    ++r.edges_cut_for_orientation;
  };

  // 6. Orientation by BFS over glued edges; inconsistent non-tree edges are cut.
  std::vector<char> flip(nf, 0);
  if (options.orient)
  {
    std::vector<int> state(nf, -1), queue, members;
    for (int f0 = 0; f0 < nf; ++f0)
    {
      if (state[f0] >= 0)
      {
        continue;
      }
      state[f0] = 0;
      queue.assign(1, f0);
      members.clear();
      for (std::size_t qi = 0; qi < queue.size(); ++qi)
      {
        const int f = queue[qi];
        members.push_back(f);
        for (int k = 0; k < 3; ++k)
        {
          const int s = 3 * f + k, t = mate[s];
          if (t < 0)
          {
            continue;
          }
          const int g = t / 3;
          const int want = state[f] ^ (same_direction(s, t) ? 1 : 0);
          if (state[g] < 0)
          {
            state[g] = want;
            queue.push_back(g);
          }
          else if (state[g] != want)
          {
            cut(s);
          }
        }
      }
      int flipped = 0;
      for (int f : members)
      {
        flipped += state[f];
      }
      const bool invert = 2 * flipped > static_cast<int>(members.size());
      for (int f : members)
      {
        flip[f] = static_cast<char>(state[f] ^ (invert ? 1 : 0));
        r.flipped_faces += flip[f];
      }
    }
  }
  else
  {
    for (int s = 0; s < 3 * nf; ++s)
    {
      if (mate[s] > s && same_direction(s, mate[s]))
      {
        cut(s);
      }
    }
  }
  report_progress(options.progress, 0.6);

  // 7. Vertex copies: corners (3f+i) joined through glued edges form one fan each. A check on
  // the rebuilt mesh detaches faces that still share an edge they are not glued on (possible
  // when a fan closes around and meets the same neighbour twice) until the mesh is manifold.
  // Without non-manifold edges and cuts every glued pair is exactly the pair of faces on an
  // edge, so the rebuilt mesh is manifold and oriented by construction: no check is needed.
  const bool need_check = r.nonmanifold_edges > 0 || r.edges_cut_for_orientation > 0;
  std::vector<int> comp;
  int ncomp = -1;
  TriMesh out;
  std::vector<char> isolated;
  std::vector<int> corner_vertex;
  std::vector<int> copy_of; // new vertex id >= nv -> input vertex
  // Nothing split and every vertex a single fan: every corner keeps its vertex (the classes
  // below would be one per vertex), and no check is needed.
  const bool keep_vertices = !need_check && r.nonmanifold_vertices == 0;
  for (int round = 0;; ++round)
  {
    if (round > 50)
    {
      throw ProcessingError("cleaning could not make the mesh manifold");
    }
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
      break;
    }
    isolated.resize(3 * static_cast<std::size_t>(nf), 0);
    corner_vertex.resize(3 * static_cast<std::size_t>(nf));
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
      if (same_direction(s, t))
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
    if (!need_check)
    {
      break;
    }
    const Topology t(out);
    if (t.is_manifold() && (!options.orient || t.is_consistently_oriented(out)))
    {
      ncomp = t.face_components(comp);
      break;
    }
    // Detach the faces of over-full or unglued-but-shared edges (all but one glued pair).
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
  report_progress(options.progress, 0.8);

  // 8. Components; small ones are dropped, the largest is always kept.
  if (ncomp < 0)
  {
    // Components through glued edges (= shared edges here).
    MinUnionFind uf(nf);
    for (int s = 0; s < 3 * nf; ++s)
    {
      if (mate[s] >= 0)
      {
        uf.unite(s / 3, mate[s] / 3);
      }
    }
    comp.assign(nf, -1);
    std::vector<int> label(nf, -1);
    ncomp = 0;
    for (int f = 0; f < nf; ++f)
    {
      const int root = uf.find(f);
      if (label[root] < 0)
      {
        label[root] = ncomp++;
      }
      comp[f] = label[root];
    }
  }
  std::vector<int> size(ncomp, 0);
  for (int c : comp)
  {
    ++size[c];
  }
  const int largest =
    static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<char> keep_comp(ncomp, 1);
  for (int c = 0; c < ncomp; ++c)
  {
    if (c != largest && size[c] < options.min_component_faces)
    {
      keep_comp[c] = 0;
      ++r.small_components_removed;
      r.small_component_faces_removed += size[c];
    }
    else
    {
      r.component_sizes.push_back(size[c]);
    }
  }
  std::sort(r.component_sizes.begin(), r.component_sizes.end(), std::greater<int>());

  // 9. Compact: vertices in index order (copies after the input's points).
  std::vector<int> new_id(out.points.size(), -1);
  for (int f = 0; f < nf; ++f)
  {
    if (keep_comp[comp[f]])
    {
      for (int v : out.faces[f])
      {
        new_id[v] = 0;
      }
    }
  }
  int next = 0;
  r.mesh.points.reserve(out.points.size());
  r.vertex_map.reserve(out.points.size());
  r.mesh.faces.reserve(nf);
  r.face_map.reserve(nf);
  for (std::size_t v = 0; v < new_id.size(); ++v)
  {
    if (new_id[v] == 0)
    {
      new_id[v] = next++;
      r.mesh.points.push_back(out.points[v]);
      r.vertex_map.push_back(static_cast<int>(v) < nv ? static_cast<int>(v) : copy_of[v - nv]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    if (keep_comp[comp[f]])
    {
      const Face& o = out.faces[f];
      r.mesh.faces.push_back({ new_id[o[0]], new_id[o[1]], new_id[o[2]] });
      r.face_map.push_back(fmap[f]);
    }
  }
  // Copies that survived, minus originals that lost all their faces to a split elsewhere.
  {
    std::vector<char> orig_used(nv, 0);
    int distinct = 0;
    for (int v : r.vertex_map)
    {
      if (!orig_used[v])
      {
        orig_used[v] = 1;
        ++distinct;
      }
    }
    r.vertices_added_by_splitting = static_cast<int>(r.vertex_map.size()) - distinct;
  }
  report_progress(options.progress, 1.0);
  return r;
}

} // namespace srmesh
