// The disk invariant of the segments (paper 2.2): islands are reassigned, and segments that are
// not disks (or meet fewer than two neighbours) are split by new sites across the handle or
// hole they wrap (a tree-cotree cut), round after round, until every segment is a disk.
#include "segment/segmentation_internal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <utility>

namespace srmesh
{
namespace segmentation_internal
{
namespace
{

/// Gives every vertex that is not connected (through edges inside its segment) to its site the
/// label of a neighbouring segment, growing the segments in order of distance so that each
/// stays connected. `distance` becomes the length of the growth path for those vertices.
void reassign_islands(const TriMesh& mesh, const Topology& topo, const std::vector<int>& sites,
  std::vector<int>& label, std::vector<double>& distance)
{
  const int n = mesh.num_vertices();
  std::vector<char> reached(n, 0);
  std::vector<int> queue;
  queue.reserve(n);
  for (int s : sites)
  {
    reached[s] = 1;
    queue.push_back(s);
  }
  for (std::size_t h = 0; h < queue.size(); ++h)
  {
    const int v = queue[h];
    for (const int* it = topo.neighbors_begin(v); it != topo.neighbors_end(v); ++it)
    {
      if (!reached[*it] && label[*it] == label[v])
      {
        reached[*it] = 1;
        queue.push_back(*it);
      }
    }
  }
  bool any = false;
  for (int v = 0; v < n; ++v)
  {
    if (!reached[v] && topo.is_used(v))
    {
      label[v] = -1;
      distance[v] = kInf;
      any = true;
    }
  }
  if (!any)
  {
    return;
  }
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto relax_from = [&](int v)
  {
    for (const int* it = topo.neighbors_begin(v); it != topo.neighbors_end(v); ++it)
    {
      const int u = *it;
      if (reached[u])
      {
        continue;
      }
      const double d = distance[v] + (mesh.points[u] - mesh.points[v]).norm();
      if (d < distance[u])
      {
        distance[u] = d;
        label[u] = label[v];
        heap.emplace(d, u);
      }
    }
  };
  for (int v = 0; v < n; ++v)
  {
    if (reached[v])
    {
      relax_from(v);
    }
  }
  while (!heap.empty())
  {
    const auto [d, v] = heap.top();
    heap.pop();
    if (reached[v] || d > distance[v])
    {
      continue;
    }
    reached[v] = 1;
    relax_from(v);
  }
  for (int v = 0; v < n; ++v)
  {
    if (topo.is_used(v) && label[v] < 0)
    {
      throw ProcessingError("segmentation: vertex " + std::to_string(v) +
        " is on a connected component without a site");
    }
  }
}

/// Shortest-path trees from the sites of the segments in `bad` inside their segments, all at
/// once (segments do not share vertices): distance `d` and tree parent of every vertex reached.
void segment_shortest_path_trees(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& sites, const std::vector<int>& label, const std::vector<int>& bad,
  std::vector<double>& d, std::vector<int>& parent)
{
  const int n = mesh.num_vertices();
  d.assign(n, std::numeric_limits<double>::infinity());
  parent.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int i : bad)
  {
    d[sites[i]] = 0.0;
    heap.push({0.0, sites[i]});
  }
  while (!heap.empty())
  {
    const auto [dv, v] = heap.top();
    heap.pop();
    if (dv > d[v])
    {
      continue;
    }
    for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
    {
      if (label[*w] != label[v])
      {
        continue;
      }
      const double dw = dv + (mesh.points[*w] - mesh.points[v]).norm();
      if (dw < d[*w])
      {
        d[*w] = dw;
        parent[*w] = v;
        heap.push({dw, *w});
      }
    }
  }
}

/// For each segment in `bad` (a connected segment whose vertex-induced subcomplex is not a
/// disk), the vertex at which a new site cuts its handle or hole: the far end of the shortest
/// non-contractible loop through the site (tree-cotree, Erickson & Whittlesey 2005). A shortest-
/// path tree from the site inside the segment, a dual spanning tree over the segment's faces and
/// one outer node (its boundary) built greedily from the longest loops down; each edge left over
/// closes a non-contractible loop of length d(u) + |uv| + d(v), and the new site goes at the far
/// endpoint of the shortest one. On a thin tube that is the vertex across the tube from the site
/// (the farthest vertex of the segment lies along the tube instead, and cutting there leaves two
/// bands, which are split again and again down to tiny segments). -1 when no loop is found
/// (a disk segment with a single neighbour, or a closed component): the caller falls back.
std::vector<int> handle_cut_vertices(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& sites, const std::vector<int>& label, const std::vector<int>& bad)
{
  const int m = static_cast<int>(sites.size());
  std::vector<int> slot(m, -1);
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    slot[bad[k]] = static_cast<int>(k);
  }
  std::vector<double> d;
  std::vector<int> parent;
  segment_shortest_path_trees(mesh, topo, sites, label, bad, d, parent);
  // Dual nodes: faces inside a bad segment, then one outer node per bad segment.
  const int nf = static_cast<int>(mesh.faces.size());
  auto inside = [&](int f)
  {
    const Face& t = mesh.faces[f];
    return label[t[0]] >= 0 && label[t[0]] == label[t[1]] && label[t[0]] == label[t[2]] &&
      slot[label[t[0]]] >= 0;
  };
  std::vector<int> uf(nf + bad.size());
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](int x) { return find_root(uf, x); };
  struct Candidate
  {
    double weight;
    int e, a, b, segment;
  };
  std::vector<Candidate> edges;
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    const int i = label[ev[0]];
    if (i < 0 || i != label[ev[1]] || slot[i] < 0 || parent[ev[0]] == ev[1] ||
      parent[ev[1]] == ev[0] || !std::isfinite(d[ev[0]]) || !std::isfinite(d[ev[1]]))
    {
      continue;
    }
    int dual[2] = {nf + slot[i], nf + slot[i]};
    int k = 0;
    for (const int* f = topo.edge_faces_begin(e); f != topo.edge_faces_end(e) && k < 2; ++f)
    {
      if (inside(*f))
      {
        dual[k++] = *f;
      }
    }
    const double w = d[ev[0]] + d[ev[1]] + (mesh.points[ev[0]] - mesh.points[ev[1]]).norm();
    edges.push_back({w, e, dual[0], dual[1], i});
  }
  std::stable_sort(edges.begin(), edges.end(),
    [](const Candidate& x, const Candidate& y) { return x.weight > y.weight; });
  std::vector<double> best(bad.size(), std::numeric_limits<double>::infinity());
  std::vector<int> cut(bad.size(), -1);
  for (const Candidate& c : edges)
  {
    const int ra = find(c.a), rb = find(c.b);
    if (ra != rb)
    {
      uf[ra] = rb;
      continue;
    }
    // Left over: closes a non-contractible loop; edges come longest first, keep the last.
    const int k = slot[c.segment];
    const auto& ev = topo.edge_vertices(c.e);
    if (c.weight <= best[k])
    {
      best[k] = c.weight;
      cut[k] = d[ev[0]] >= d[ev[1]] ? ev[0] : ev[1];
    }
  }
  return cut;
}

/// For each vertex on a boundary loop of the mesh, the index of its loop; -1 elsewhere.
std::vector<int> boundary_loop_index(const Topology& topo, int n)
{
  std::vector<int> loop_of(n, -1);
  const std::vector<std::vector<int>> loops = topo.boundary_loops();
  for (std::size_t k = 0; k < loops.size(); ++k)
  {
    for (int v : loops[k])
    {
      loop_of[v] = static_cast<int>(k);
    }
  }
  return loop_of;
}

/// The segments that break the invariant: V - E + F != 1, or fewer than two neighbours in all.
/// Boundary loops count as neighbours (the patch builder closes each by a virtual vertex): a
/// segment needs two neighbours in all to meet a corner. A disk-shaped open component covered
/// by one segment has a single one, its boundary.
std::vector<int> non_disk_segments(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& label, int m, const std::vector<int>& loop_of)
{
  const int n = mesh.num_vertices();
  const SegmentStats s = segment_counts(mesh, topo, label, m);
  std::vector<std::set<int>> neighbours(m);
  for (const Face& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = label[f[k]], b = label[f[(k + 1) % 3]];
      if (a >= 0 && b >= 0 && a != b)
      {
        neighbours[a].insert(b);
        neighbours[b].insert(a);
      }
    }
  }
  std::vector<std::set<int>> loops_touched(m);
  for (int v = 0; v < n; ++v)
  {
    if (label[v] >= 0 && loop_of[v] >= 0)
    {
      loops_touched[label[v]].insert(loop_of[v]);
    }
  }
  std::vector<int> bad;
  for (int i = 0; i < m; ++i)
  {
    if (s.v[i] - s.e[i] + s.f[i] != 1 || neighbours[i].size() + loops_touched[i].size() < 2)
    {
      bad.push_back(i);
    }
  }
  return bad;
}

/// Appends one new site for each segment in `bad`: across the handle or hole it wraps
/// (handle_cut_vertices), or, when it has none (a cap with a single neighbour, a whole
/// component), at its vertex farthest from its site. Returns the number of sites added.
int add_splitting_sites(const TriMesh& mesh, const Topology& topo, const std::vector<int>& label,
  const std::vector<double>& distance, const std::vector<int>& bad, std::vector<int>& sites)
{
  const int n = mesh.num_vertices();
  const int m = static_cast<int>(sites.size());
  std::vector<int> far(m, -1);
  std::vector<double> far_d(m, -1.0);
  for (int v = 0; v < n; ++v)
  {
    const int i = label[v];
    if (i >= 0 && distance[v] > far_d[i])
    {
      far_d[i] = distance[v];
      far[i] = v;
    }
  }
  const std::vector<int> cut = handle_cut_vertices(mesh, topo, sites, label, bad);
  int added = 0;
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    const int i = bad[k];
    const int v = cut[k] >= 0 && cut[k] != sites[i] ? cut[k] : far[i];
    if (v >= 0 && v != sites[i])
    {
      sites.push_back(v);
      ++added;
    }
  }
  return added;
}

} // namespace

SegmentStats segment_counts(
  const TriMesh& mesh, const Topology& topo, const std::vector<int>& label, int m)
{
  SegmentStats s;
  s.v.assign(m, 0);
  s.e.assign(m, 0);
  s.f.assign(m, 0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (label[v] >= 0)
    {
      ++s.v[label[v]];
    }
  }
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    if (label[ev[0]] >= 0 && label[ev[0]] == label[ev[1]])
    {
      ++s.e[label[ev[0]]];
    }
  }
  for (const Face& f : mesh.faces)
  {
    if (label[f[0]] >= 0 && label[f[0]] == label[f[1]] && label[f[0]] == label[f[2]])
    {
      ++s.f[label[f[0]]];
    }
  }
  return s;
}

int make_segments_disks(const TriMesh& mesh, const Topology& topo, const FastMarching& marching,
  const SegmentationOptions& options, std::vector<int>& sites, std::vector<int>& label,
  std::vector<double>& distance)
{
  const std::vector<int> loop_of = boundary_loop_index(topo, mesh.num_vertices());
  for (int round = 0; round < options.max_split_rounds; ++round)
  {
    reassign_islands(mesh, topo, sites, label, distance);
    if (options.clean_borders)
    {
      clean_segment_borders(mesh, topo, sites, label, distance, 8);
    }
    const int m = static_cast<int>(sites.size());
    const std::vector<int> bad = non_disk_segments(mesh, topo, label, m, loop_of);
    if (bad.empty())
    {
      return round;
    }
    if (add_splitting_sites(mesh, topo, label, distance, bad, sites) == 0)
    {
      break;
    }
    FastMarchingResult again = marching.run(sites);
    label = std::move(again.source);
    distance = std::move(again.distance);
    report_progress(options.progress, 0.8 + 0.15 * (round + 1) / options.max_split_rounds);
  }
  throw ProcessingError("segmentation: could not make every segment a topological disk within " +
    std::to_string(options.max_split_rounds) +
    " rounds of site insertion (the mesh may be non-manifold or have components too small "
    "for disk segments)");
}

} // namespace segmentation_internal

std::vector<bool> segment_is_disk(const TriMesh& mesh, const std::vector<int>& label, int m)
{
  const Topology topo(mesh);
  const segmentation_internal::SegmentStats s =
    segmentation_internal::segment_counts(mesh, topo, label, m);
  // Connectivity: union-find over the edges inside each segment.
  const int n = mesh.num_vertices();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) { return find_root(parent, x); };
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    if (label[ev[0]] >= 0 && label[ev[0]] == label[ev[1]])
    {
      const int a = find(ev[0]), b = find(ev[1]);
      if (a != b)
      {
        parent[a] = b;
      }
    }
  }
  std::vector<int> pieces(m, 0);
  for (int v = 0; v < n; ++v)
  {
    if (label[v] >= 0 && label[v] < m && find(v) == v)
    {
      ++pieces[label[v]];
    }
  }
  std::vector<bool> ok(m);
  for (int i = 0; i < m; ++i)
  {
    ok[i] = pieces[i] == 1 && s.v[i] - s.e[i] + s.f[i] == 1;
  }
  return ok;
}

} // namespace srmesh
