#include "geodesic/fast_marching.h"

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>

namespace srmesh
{
namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// Distance at C of the planar point source S with |SA| = ta, |SB| = tb, in the triangle with
/// |CA| = b, |CB| = a, |AB| = c, when the segment S-C crosses the edge AB; infinity otherwise.
double virtual_source_update(double ta, double tb, double b, double a, double c)
{
  if (c <= 0.0)
  {
    return kInf;
  }
  const double cx = (b * b + c * c - a * a) / (2.0 * c);
  const double cy = std::sqrt(std::max(0.0, b * b - cx * cx));
  const double sx = (ta * ta + c * c - tb * tb) / (2.0 * c);
  const double sy2 = ta * ta - sx * sx;
  if (sy2 < 0.0)
  {
    return kInf;
  }
  const double sy = -std::sqrt(sy2);
  const double denom = cy - sy;
  if (denom <= 0.0)
  {
    return kInf;
  }
  const double t = -sy / denom;
  const double x = sx + t * (cx - sx);
  const double tol = 1e-12 * c;
  if (x < -tol || x > c + tol)
  {
    return kInf;
  }
  const double dx = cx - sx, dy = cy - sy;
  return std::sqrt(dx * dx + dy * dy);
}

} // namespace

FastMarching::FastMarching(const TriMesh& mesh, const Topology& topology)
  : mesh_(mesh)
  , topology_(topology)
{
  const int nf = mesh.num_faces();
  face_.resize(nf);
  for (int f = 0; f < nf; ++f)
  {
    const Face& t = mesh.faces[f];
    face_[f].corner = t;
    face_[f].split = -1;
    for (int k = 0; k < 3; ++k)
    {
      face_[f].length[k] = (mesh.points[t[(k + 1) % 3]] - mesh.points[t[(k + 2) % 3]]).norm();
    }
  }
  // Obtuse corners: unfold the neighbouring triangles into the plane of the face until a vertex
  // lands inside the angle (Kimmel & Sethian, section "obtuse triangles").
  for (int f = 0; f < nf; ++f)
  {
    const Face& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const double lc = face_[f].length[k];           // |AB|, opposite C
      // face_[f].length[j] is the edge opposite corner j: opposite A = corner k+1 is |CB|,
      // opposite B = corner k+2 is |CA|.
      const double la = face_[f].length[(k + 1) % 3]; // |CB|
      const double lb = face_[f].length[(k + 2) % 3]; // |CA|
      if (!(lc * lc > (la * la + lb * lb) * (1.0 + 1e-9)) || la <= 0.0 || lb <= 0.0)
      {
        continue;
      }
      const int c = t[k];
      const int a = t[(k + 1) % 3];
      const int b = t[(k + 2) % 3];
      const double cos_c = (la * la + lb * lb - lc * lc) / (2.0 * la * lb);
      const Eigen::Vector2d a2(lb, 0.0);
      const Eigen::Vector2d b2(la * cos_c, la * std::sqrt(std::max(0.0, 1.0 - cos_c * cos_c)));
      int p = a, q = b, cur = f;
      Eigen::Vector2d p2 = a2, q2 = b2, prev2(0.0, 0.0);
      Split found;
      for (int step = 0; step < 32; ++step)
      {
        const int e = topology_.find_edge(p, q);
        if (e < 0 || topology_.edge_face_count(e) != 2)
        {
          break;
        }
        const std::vector<int> ef = topology_.edge_faces(e);
        const int g = ef[0] == cur ? ef[1] : ef[0];
        if (g == cur)
        {
          break;
        }
        const Face& tg = mesh.faces[g];
        int r = -1;
        for (int j = 0; j < 3; ++j)
        {
          if (tg[j] != p && tg[j] != q)
          {
            r = tg[j];
          }
        }
        if (r < 0 || r == c || r == a || r == b)
        {
          break;
        }
        const double lpr = (mesh.points[r] - mesh.points[p]).norm();
        const double lqr = (mesh.points[r] - mesh.points[q]).norm();
        const Eigen::Vector2d u = q2 - p2;
        const double d = u.norm();
        if (d <= 0.0)
        {
          break;
        }
        const Eigen::Vector2d ud = u / d;
        Eigen::Vector2d n(-ud.y(), ud.x());
        if (n.dot(prev2 - p2) > 0.0)
        {
          n = -n;
        }
        const double x = (lpr * lpr - lqr * lqr + d * d) / (2.0 * d);
        const double y = std::sqrt(std::max(0.0, lpr * lpr - x * x));
        const Eigen::Vector2d r2 = p2 + x * ud + y * n;
        const bool past_a = cross2(a2, r2) > 0.0;
        const bool before_b = cross2(r2, b2) > 0.0;
        if (past_a && before_b)
        {
          found.vertex = r;
          found.to_c = r2.norm();
          found.to_a = (r2 - a2).norm();
          found.to_b = (r2 - b2).norm();
          break;
        }
        if (!past_a)
        {
          prev2 = p2;
          p = r;
          p2 = r2;
        }
        else
        {
          prev2 = q2;
          q = r;
          q2 = r2;
        }
        cur = g;
      }
      if (found.vertex >= 0)
      {
        if (face_[f].split < 0)
        {
          face_[f].split = static_cast<int>(split_.size());
          split_.emplace_back();
        }
        split_[face_[f].split][k] = found;
        ++num_split_;
      }
    }
  }
  // Reverse map: the split corners that use each vertex as their virtual vertex D.
  const int n = mesh.num_vertices();
  user_offset_.assign(n + 1, 0);
  for (int f = 0; f < nf; ++f)
  {
    if (face_[f].split >= 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int d = split_[face_[f].split][k].vertex;
        if (d >= 0)
        {
          ++user_offset_[d + 1];
        }
      }
    }
  }
  for (int v = 0; v < n; ++v)
  {
    user_offset_[v + 1] += user_offset_[v];
  }
  user_.resize(user_offset_[n]);
  std::vector<int> fill(user_offset_.begin(), user_offset_.end() - 1);
  for (int f = 0; f < nf; ++f)
  {
    if (face_[f].split >= 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int d = split_[face_[f].split][k].vertex;
        if (d >= 0)
        {
          user_[fill[d]++] = { f, k };
        }
      }
    }
  }
}

double FastMarching::update(int f, int k, const std::vector<Node>& node, int& label) const
{
  const Face& t = face_[f].corner;
  const int a = t[(k + 1) % 3];
  const int b = t[(k + 2) % 3];
  const double lab = face_[f].length[k];
  const double lcb = face_[f].length[(k + 1) % 3];
  const double lca = face_[f].length[(k + 2) % 3];
  double best = kInf;
  label = -1;
  auto consider = [&](double value, int l)
  {
    if (value < best)
    {
      best = value;
      label = l;
    }
  };
  if (node[a].done)
  {
    consider(node[a].dist + lca, node[a].src);
  }
  if (node[b].done)
  {
    consider(node[b].dist + lcb, node[b].src);
  }
  const Split* s = face_[f].split >= 0 ? &split_[face_[f].split][k] : nullptr;
  if (s && s->vertex >= 0)
  {
    const int d = s->vertex;
    if (node[d].done)
    {
      consider(node[d].dist + s->to_c, node[d].src);
      if (node[a].done && node[a].src == node[d].src)
      {
        consider(virtual_source_update(node[a].dist, node[d].dist, lca, s->to_c, s->to_a), node[a].src);
      }
      if (node[b].done && node[b].src == node[d].src)
      {
        consider(virtual_source_update(node[d].dist, node[b].dist, s->to_c, lcb, s->to_b), node[b].src);
      }
    }
  }
  if (node[a].done && node[b].done && node[a].src == node[b].src)
  {
    consider(virtual_source_update(node[a].dist, node[b].dist, lca, lcb, lab), node[a].src);
  }
  return best;
}

void FastMarching::check_sources(const std::vector<int>& sources) const
{
  const int n = mesh_.num_vertices();
  std::vector<char> seen(n, 0);
  for (int i = 0; i < static_cast<int>(sources.size()); ++i)
  {
    const int v = sources[i];
    if (v < 0 || v >= n || !topology_.is_used(v))
    {
      throw InvalidParameter("fast marching: source " + std::to_string(i) + " (vertex " +
        std::to_string(v) + ") is not a used vertex of the mesh");
    }
    if (seen[v])
    {
      throw InvalidParameter(
        "fast marching: vertex " + std::to_string(v) + " is given twice as a source");
    }
    seen[v] = 1;
  }
}

FastMarchingResult FastMarching::run(const std::vector<int>& sources) const
{
  check_sources(sources);
  const int n = mesh_.num_vertices();
  std::vector<Node> node(n, Node{ kInf, -1, 0 });
  std::vector<Entry> heap;
  heap.reserve(static_cast<std::size_t>(n) + sources.size());
  for (int i = 0; i < static_cast<int>(sources.size()); ++i)
  {
    node[sources[i]].dist = 0.0;
    node[sources[i]].src = i;
    heap.emplace_back(0.0, sources[i]);
  }
  return march(node, heap);
}

FastMarchingResult FastMarching::run_incremental(const FastMarchingResult& previous,
  const std::vector<int>& previous_sources, const std::vector<int>& sources) const
{
  const int n = mesh_.num_vertices();
  if (static_cast<int>(previous.distance.size()) != n ||
    static_cast<int>(previous.source.size()) != n)
  {
    throw InvalidParameter("fast marching: the previous result has " +
      std::to_string(previous.source.size()) + " labels for " + std::to_string(n) + " vertices");
  }
  if (previous_sources.size() > sources.size())
  {
    throw InvalidParameter("fast marching: an incremental run cannot remove sources (" +
      std::to_string(previous_sources.size()) + " before, " + std::to_string(sources.size()) +
      " now)");
  }
  check_sources(sources);
  const int m_prev = static_cast<int>(previous_sources.size());
  std::vector<char> kept(sources.size(), 0);
  for (int i = 0; i < m_prev; ++i)
  {
    kept[i] = sources[i] == previous_sources[i] ? 1 : 0;
  }
  std::vector<Node> node(n, Node{ kInf, -1, 0 });
  for (int v = 0; v < n; ++v)
  {
    const int s = previous.source[v];
    if (s >= m_prev)
    {
      throw InvalidParameter("fast marching: the previous result names source " +
        std::to_string(s) + " of " + std::to_string(m_prev));
    }
    if (s >= 0 && kept[s])
    {
      node[v] = Node{ previous.distance[v], s, 2 };
    }
  }
  std::vector<Entry> heap;
  // Kept vertices of a face that touches a cleared vertex (and the unfolding vertices of its
  // split corners) march again, so the cleared area is reached from its surroundings exactly as
  // a full run reaches it.
  std::vector<char> reopened(n, 0);
  auto reopen = [&](int v)
  {
    if (node[v].done == 2 && !reopened[v])
    {
      reopened[v] = 1;
      node[v].done = 0;
      heap.emplace_back(node[v].dist, v);
    }
  };
  for (int f = 0; f < mesh_.num_faces(); ++f)
  {
    const Face& t = face_[f].corner;
    if (node[t[0]].done == 2 && node[t[1]].done == 2 && node[t[2]].done == 2)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      reopen(t[k]);
      if (face_[f].split >= 0 && split_[face_[f].split][k].vertex >= 0)
      {
        reopen(split_[face_[f].split][k].vertex);
      }
    }
  }
  for (int i = 0; i < static_cast<int>(sources.size()); ++i)
  {
    if (!kept[i])
    {
      node[sources[i]] = Node{ 0.0, i, 0 };
      heap.emplace_back(0.0, sources[i]);
    }
  }
  return march(node, heap);
}

FastMarchingResult FastMarching::march(std::vector<Node>& node, std::vector<Entry>& storage) const
{
  const int n = mesh_.num_vertices();
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap(
    std::greater<Entry>(), std::move(storage));
  auto relax = [&](int f, int k) {
    const int c = face_[f].corner[k];
    if (node[c].done == 1)
    {
      return;
    }
    int label;
    const double value = update(f, k, node, label);
    if (node[c].done == 2)
    {
      // A kept vertex changes owner only for a strictly nearer other source.
      if (label != node[c].src && value < node[c].dist)
      {
        node[c] = Node{ value, label, 0 };
        heap.emplace(value, c);
      }
      return;
    }
    if (value < node[c].dist)
    {
      node[c].dist = value;
      node[c].src = label;
      heap.emplace(value, c);
    }
  };
  while (!heap.empty())
  {
    const auto [d, v] = heap.top();
    heap.pop();
    if (node[v].done != 0 || d > node[v].dist)
    {
      continue;
    }
    node[v].done = 1;
    for (const int* it = topology_.vertex_faces_begin(v); it != topology_.vertex_faces_end(v); ++it)
    {
      for (int k = 0; k < 3; ++k)
      {
        relax(*it, k);
      }
    }
    // Split corners whose virtual vertex D is v.
    for (int u = user_offset_[v]; u < user_offset_[v + 1]; ++u)
    {
      relax(user_[u].first, user_[u].second);
    }
  }
  FastMarchingResult r;
  r.distance.resize(n);
  r.source.resize(n);
  for (int v = 0; v < n; ++v)
  {
    r.distance[v] = node[v].dist;
    r.source[v] = node[v].src;
  }
  return r;
}

FastMarchingResult fast_marching(const TriMesh& mesh, const std::vector<int>& sources)
{
  validate_mesh(mesh);
  const Topology topology(mesh);
  const FastMarching solver(mesh, topology);
  return solver.run(sources);
}

} // namespace srmesh
