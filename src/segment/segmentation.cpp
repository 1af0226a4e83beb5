#include "segment/segmentation.h"

#include "curvature/curvature.h"
#include "geodesic/fast_marching.h"
#include "mesh/topology.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>

namespace srmesh
{
namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_options(const SegmentationOptions& o, int used)
{
  if (o.sites < 1)
  {
    throw InvalidParameter(
      "segmentation: the number of sites must be at least 1 (got " + std::to_string(o.sites) + ")");
  }
  if (o.lloyd_iterations < 0)
  {
    throw InvalidParameter("segmentation: the number of Lloyd iterations must be at least 0 (got " +
      std::to_string(o.lloyd_iterations) + ")");
  }
  if (o.sites > used)
  {
    throw InvalidParameter("segmentation: " + std::to_string(o.sites) +
      " sites requested but the mesh has only " + std::to_string(used) + " used vertices");
  }
  if (o.density_mode == DensityMode::Adapted)
  {
    if (!(o.density_floor >= 0.0) || !std::isfinite(o.density_floor))
    {
      throw InvalidParameter("segmentation: the density floor must be finite and >= 0");
    }
    if (!(o.density_exponent > 0.0) || !std::isfinite(o.density_exponent))
    {
      throw InvalidParameter("segmentation: the density exponent must be finite and > 0");
    }
    if (!(o.density_clamp > 0.0))
    {
      throw InvalidParameter("segmentation: the density clamp must be > 0");
    }
  }
  if (o.max_split_rounds < 1)
  {
    throw InvalidParameter("segmentation: the number of split rounds must be at least 1");
  }
}

/// Vertex-connected components (through faces) of the used vertices; -1 for unused vertices.
int vertex_components(const TriMesh& mesh, std::vector<int>& comp)
{
  const int n = mesh.num_vertices();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) { return find_root(parent, x); };
  std::vector<char> used(n, 0);
  for (const Face& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      used[f[k]] = 1;
      const int a = find(f[k]), b = find(f[(k + 1) % 3]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  comp.assign(n, -1);
  std::vector<int> id(n, -1);
  int count = 0;
  for (int v = 0; v < n; ++v)
  {
    if (used[v])
    {
      const int r = find(v);
      if (id[r] < 0)
      {
        id[r] = count++;
      }
      comp[v] = id[r];
    }
  }
  return count;
}

/// Initial sites: at least one per component, the rest in proportion to the components'
/// weights; within a component drawn without replacement in proportion to the vertex weight
/// (Efraimidis & Spirakis keys), deterministic for a seed.
std::vector<int> initial_sites(const std::vector<Vec3>& mesh_points_,
  const std::vector<double>& weight, const std::vector<double>& area, const std::vector<int>& comp,
  int num_comp, int m, std::uint64_t seed)
{
  const int n = static_cast<int>(weight.size());
  std::vector<double> cw(num_comp, 0.0), ca(num_comp, 0.0);
  std::vector<int> cn(num_comp, 0);
  for (int v = 0; v < n; ++v)
  {
    if (comp[v] >= 0)
    {
      cw[comp[v]] += weight[v];
      ca[comp[v]] += area[v];
      ++cn[comp[v]];
    }
  }
  double total_w = std::accumulate(cw.begin(), cw.end(), 0.0);
  std::vector<double> share(num_comp);
  const double total_a = std::accumulate(ca.begin(), ca.end(), 0.0);
  for (int c = 0; c < num_comp; ++c)
  {
    share[c] = total_w > 0.0 ? m * cw[c] / total_w
                             : (total_a > 0.0 ? m * ca[c] / total_a : double(m) / num_comp);
  }
  std::vector<int> k(num_comp);
  int assigned = 0;
  for (int c = 0; c < num_comp; ++c)
  {
    k[c] = std::min(cn[c], std::max(1, static_cast<int>(std::floor(share[c]))));
    assigned += k[c];
  }
  // Largest remainders for what is left.
  std::vector<int> order(num_comp);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](int a, int b)
    {
      const double ra = share[a] - k[a], rb = share[b] - k[b];
      return ra != rb ? ra > rb : a < b;
    });
  while (assigned < m)
  {
    bool any = false;
    for (int c : order)
    {
      if (assigned >= m)
      {
        break;
      }
      if (k[c] < cn[c])
      {
        ++k[c];
        ++assigned;
        any = true;
      }
    }
    if (!any)
    {
      break;
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<std::vector<std::pair<double, int>>> keys(num_comp);
  for (int v = 0; v < n; ++v)
  {
    const double u = uni(rng);
    if (comp[v] < 0)
    {
      continue;
    }
    // Smaller key first; zero-weight vertices only after every positive-weight vertex.
    const double key = weight[v] > 0.0 ? -std::log(std::max(u, 1e-300)) / weight[v] : kInf;
    keys[comp[v]].emplace_back(key, v);
  }
  // Dart throwing in the weighted random order: a candidate is accepted unless it lies closer
  // to an accepted site than (a fraction of) their expected cell radii, r_v = sqrt(A_v / pi)
  // with A_v = (W_c / k_c) / rho_v the area of a cell of weight W_c / k_c at density rho_v.
  // This spreads the initial sites (pure weighted sampling clumps them, and the vertex-snapped
  // Lloyd iteration freezes before it has spread them). The fraction starts at 1.5 (about
  // the densest random packing) and shrinks by 0.8 per pass until k_c sites are placed.
  std::vector<int> sites;
  for (int c = 0; c < num_comp; ++c)
  {
    auto& kc = keys[c];
    // Ties among zero-weight vertices: keep a deterministic pseudo-random order.
    for (auto& e : kc)
    {
      if (!std::isfinite(e.first))
      {
        e.first = std::numeric_limits<double>::max() * (0.5 + 0.5 * uni(rng));
      }
    }
    std::sort(kc.begin(), kc.end());
    const int want = k[c];
    const double cell_weight = cw[c] > 0.0 ? cw[c] / want : 0.0;
    std::vector<double> radius(kc.size(), 0.0);
    double r_max = 0.0;
    for (std::size_t j = 0; j < kc.size(); ++j)
    {
      const int v = kc[j].second;
      const double rho = area[v] > 0.0 ? weight[v] / area[v] : 0.0;
      radius[j] = (rho > 0.0 && cell_weight > 0.0)
        ? std::sqrt(cell_weight / rho / 3.14159265358979)
        : (ca[c] > 0.0 ? std::sqrt(ca[c] / want / 3.14159265358979) : 0.0);
      r_max = std::max(r_max, radius[j]);
    }
    std::vector<char> taken(kc.size(), 0);
    std::vector<std::pair<Vec3, double>> accepted; // position, radius
    int placed = 0;
    double factor = 1.5;
    for (int pass = 0; placed < want; ++pass)
    {
      const bool last = pass >= 30 || r_max <= 0.0;
      // Uniform grid hash of the accepted sites for this pass.
      const double h = std::max(factor * r_max, 1e-300);
      std::unordered_map<std::int64_t, std::vector<int>> grid;
      auto key_of = [&](long x, long y, long z)
      {
        return (static_cast<std::int64_t>(x) * 73856093) ^
          (static_cast<std::int64_t>(y) * 19349663) ^ (static_cast<std::int64_t>(z) * 83492791);
      };
      auto cell = [&](const Vec3& p, int axis)
      { return static_cast<long>(std::floor(p[axis] / h)); };
      auto insert = [&](int index)
      {
        const Vec3& p = accepted[index].first;
        grid[key_of(cell(p, 0), cell(p, 1), cell(p, 2))].push_back(index);
      };
      for (int i = 0; i < static_cast<int>(accepted.size()); ++i)
      {
        insert(i);
      }
      for (std::size_t j = 0; j < kc.size() && placed < want; ++j)
      {
        if (taken[j])
        {
          continue;
        }
        const int v = kc[j].second;
        const Vec3& p = mesh_points_[v];
        bool ok = true;
        if (!last)
        {
          const long cx = cell(p, 0), cy = cell(p, 1), cz = cell(p, 2);
          for (long dx = -1; dx <= 1 && ok; ++dx)
            for (long dy = -1; dy <= 1 && ok; ++dy)
              for (long dz = -1; dz <= 1 && ok; ++dz)
              {
                auto it = grid.find(key_of(cx + dx, cy + dy, cz + dz));
                if (it == grid.end())
                {
                  continue;
                }
                for (int i : it->second)
                {
                  const double d = 0.5 * factor * (radius[j] + accepted[i].second);
                  if ((accepted[i].first - p).squaredNorm() < d * d)
                  {
                    ok = false;
                    break;
                  }
                }
              }
        }
        if (ok)
        {
          taken[j] = 1;
          accepted.emplace_back(p, radius[j]);
          insert(static_cast<int>(accepted.size()) - 1);
          sites.push_back(v);
          ++placed;
        }
      }
      factor *= 0.8;
    }
  }
  return sites;
}

/// The curvature density with the vertices of sharp crease lines (connected edges whose faces'
/// normals differ by more than `angle` degrees, at least 12 of them) and their neighbours given
/// the mean density of the other vertices.
std::vector<double> crease_free_density(const TriMesh& mesh, const Topology& topo,
  const std::vector<double>& density, double angle)
{
  const int n = mesh.num_vertices();
  std::vector<Vec3> normal(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const Face& t = mesh.faces[f];
    normal[f] = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    const double len = normal[f].norm();
    normal[f] = len > 0.0 ? Vec3(normal[f] / len) : Vec3::Zero();
  }
  const double cos_limit = std::cos(angle * 3.14159265358979323846 / 180.0);
  // Sharp edges, grouped into connected crease lines; only lines of at least kMinEdges edges
  // count (a scan's isolated folded edges and short ridges are curvature to adapt to).
  constexpr int kMinEdges = 12;
  std::vector<int> sharp;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const int* ef = topo.edge_faces_begin(e);
    if (topo.edge_faces_end(e) - ef == 2 && normal[ef[0]].dot(normal[ef[1]]) < cos_limit)
    {
      sharp.push_back(e);
      parent[root(topo.edge_vertices(e)[0])] = root(topo.edge_vertices(e)[1]);
    }
  }
  std::vector<int> line_edges(n, 0);
  for (const int e : sharp)
  {
    ++line_edges[root(topo.edge_vertices(e)[0])];
  }
  std::vector<char> crease(n, 0);
  int creased = 0;
  for (const int e : sharp)
  {
    if (line_edges[root(topo.edge_vertices(e)[0])] >= kMinEdges)
    {
      for (const int v : topo.edge_vertices(e))
      {
        creased += crease[v] ? 0 : 1;
        crease[v] = 1;
      }
    }
  }
  if (creased == 0)
  {
    return density;
  }
  // The zone: crease vertices and their neighbours (whose one-rings see the fold too).
  std::vector<char> zone = crease;
  for (int v = 0; v < n; ++v)
  {
    if (crease[v])
    {
      for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
      {
        zone[*w] = 1;
      }
    }
  }
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < n; ++v)
  {
    if (!zone[v] && topo.is_used(v))
    {
      sum += density[v];
      ++count;
    }
  }
  if (count == 0)
  {
    return density;
  }
  std::vector<double> out = density;
  for (int v = 0; v < n; ++v)
  {
    if (zone[v])
    {
      out[v] = sum / count;
    }
  }
  return out;
}

/// Puts the pinned sites into `sites` (each replaces the nearest unpinned drawn site of its
/// component, or is appended when there is none) and returns the pinned flag of every site.
std::vector<char> pin_sites(const TriMesh& mesh, const std::vector<int>& comp,
  const std::vector<int>& pins, std::vector<int>& sites)
{
  const int n = mesh.num_vertices();
  std::vector<char> pinned(sites.size(), 0);
  std::vector<char> is_pin(n, 0);
  for (std::size_t k = 0; k < pins.size(); ++k)
  {
    const int v = pins[k];
    if (v < 0 || v >= n || comp[v] < 0)
    {
      throw InvalidParameter("segmentation: pinned site " + std::to_string(k) + " (vertex " +
        std::to_string(v) + ") is not a used vertex of the mesh");
    }
    if (is_pin[v])
    {
      throw InvalidParameter(
        "segmentation: vertex " + std::to_string(v) + " is pinned twice");
    }
    is_pin[v] = 1;
  }
  for (const int v : pins)
  {
    int best = -1;
    double best_d = kInf;
    for (std::size_t i = 0; i < sites.size(); ++i)
    {
      if (sites[i] == v)
      {
        best = static_cast<int>(i);
        break;
      }
      const double d = (mesh.points[sites[i]] - mesh.points[v]).squaredNorm();
      if (!pinned[i] && !is_pin[sites[i]] && comp[sites[i]] == comp[v] && d < best_d)
      {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    if (best < 0)
    {
      sites.push_back(v);
      pinned.push_back(1);
    }
    else
    {
      sites[best] = v;
      pinned[best] = 1;
    }
  }
  return pinned;
}

double cvt_energy(const TriMesh& mesh, const std::vector<double>& weight,
  const std::vector<int>& sites, const std::vector<int>& label)
{
  double e = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (label[v] >= 0)
    {
      e += weight[v] * (mesh.points[v] - mesh.points[sites[label[v]]]).squaredNorm();
    }
  }
  return e;
}

/// Lloyd step: each site moves to the vertex of its region closest to the region's weighted
/// centroid (paper 2.1). Regions without weight keep their site.
std::vector<int> lloyd_step(const TriMesh& mesh, const std::vector<double>& weight,
  const std::vector<int>& sites, const std::vector<int>& label)
{
  const int m = static_cast<int>(sites.size());
  std::vector<Vec3> sum(m, Vec3::Zero());
  std::vector<double> w(m, 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (label[v] >= 0)
    {
      sum[label[v]] += weight[v] * mesh.points[v];
      w[label[v]] += weight[v];
    }
  }
  std::vector<Vec3> centroid(m);
  std::vector<double> best(m, kInf);
  std::vector<int> next = sites;
  for (int i = 0; i < m; ++i)
  {
    if (w[i] > 0.0)
    {
      centroid[i] = sum[i] / w[i];
      best[i] = (mesh.points[sites[i]] - centroid[i]).squaredNorm();
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    const int i = label[v];
    if (i >= 0 && w[i] > 0.0)
    {
      const double d = (mesh.points[v] - centroid[i]).squaredNorm();
      if (d < best[i])
      {
        best[i] = d;
        next[i] = v;
      }
    }
  }
  return next;
}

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

/// Local border clean-up by safe single-vertex relabellings. A vertex is *defective* when the
/// faces of its own segment around it do not form exactly one fan (none: it dangles off the
/// segment; two or more: the segment is pinched there) or when an edge of it inside its segment
/// lies on no face of the segment (a bridge between two parts of the segment). Moving a vertex v from segment s to t
/// keeps both subcomplexes connected with unchanged V - E + F when, in v's (manifold) one-ring,
/// the s-neighbours form exactly one arc and the t-neighbours form exactly one arc: removing v
/// from s changes V - E + F by -1 + n_s - f_s = -1 + arcs_s and adding it to t by
/// 1 - n_t + f_t = 1 - arcs_t (n = neighbours, f = faces whose two other corners carry the
/// label), and the arc keeps s's neighbours of v connected. Moves of a defective vertex, or of a
/// neighbour into the defective vertex's segment, are made when they lower the number of
/// defective vertices around them; so the invariant is kept exactly and the loop terminates.
class BorderCleaner
{
public:
  BorderCleaner(const TriMesh& mesh, const Topology& topo, const std::vector<int>& sites,
    std::vector<int>& label, std::vector<double>& distance)
    : mesh_(mesh)
    , topo_(topo)
    , label_(label)
    , distance_(distance)
    , is_site_(mesh.num_vertices(), 0)
    , simple_(mesh.num_vertices(), 0)
  {
    for (int v : sites)
    {
      is_site_[v] = 1;
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      const int nf = topo.vertex_face_count(v);
      const int nv = topo.valence(v);
      bool ok = nf > 0 && (nv == nf || nv == nf + 1);
      for (const int* u = topo.neighbors_begin(v); ok && u != topo.neighbors_end(v); ++u)
      {
        const int e = topo.find_edge(v, *u);
        ok = e >= 0 && topo.edge_face_count(e) <= 2;
      }
      simple_[v] = ok ? 1 : 0;
    }
  }

  int run(int passes)
  {
    int moved_total = 0;
    for (int pass = 0; pass < passes; ++pass)
    {
      int moved = 0;
      for (int v = 0; v < mesh_.num_vertices(); ++v)
      {
        if (label_[v] < 0 || !defective(v))
        {
          continue;
        }
        if (try_move_away(v) || try_pull_neighbour(v))
        {
          ++moved;
        }
      }
      moved_total += moved;
      if (moved == 0)
      {
        break;
      }
    }
    return moved_total;
  }

private:
  /// Number of fans of faces of v's own segment around v (a full ring counts as one).
  int fans(int v) const
  {
    const int s = label_[v];
    int faces = 0, shared = 0;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      faces += own_face(*f, s) ? 1 : 0;
    }
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      const int e = topo_.find_edge(v, *u);
      if (topo_.edge_face_count(e) != 2)
      {
        continue;
      }
      const std::vector<int> ef = topo_.edge_faces(e);
      shared += (own_face(ef[0], s) && own_face(ef[1], s)) ? 1 : 0;
    }
    const int runs = faces - shared;
    return (runs == 0 && faces > 0) ? 1 : runs;
  }
  bool own_face(int f, int s) const
  {
    const Face& t = mesh_.faces[f];
    return label_[t[0]] == s && label_[t[1]] == s && label_[t[2]] == s;
  }
  /// An edge of v inside its segment that lies on no face of the segment (a bridge).
  bool bare_edge(int v) const
  {
    const int s = label_[v];
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != s)
      {
        continue;
      }
      bool on_face = false;
      for (int f : topo_.edge_faces(topo_.find_edge(v, *u)))
      {
        on_face = on_face || own_face(f, s);
      }
      if (!on_face)
      {
        return true;
      }
    }
    return false;
  }
  bool defective(int v) const { return simple_[v] && (fans(v) != 1 || bare_edge(v)); }
  /// Arcs of label x among v's neighbours (0 for none and for a full ring).
  int arcs(int v, int x) const
  {
    int n = 0, f = 0;
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      n += label_[*u] == x ? 1 : 0;
    }
    for (const int* fi = topo_.vertex_faces_begin(v); fi != topo_.vertex_faces_end(v); ++fi)
    {
      const Face& t = mesh_.faces[*fi];
      int c = 0;
      for (int w : t)
      {
        c += (w != v && label_[w] == x) ? 1 : 0;
      }
      f += c == 2 ? 1 : 0;
    }
    return n - f;
  }
  bool safe(int v, int t) const
  {
    return simple_[v] && !is_site_[v] && t >= 0 && t != label_[v] && arcs(v, label_[v]) == 1 &&
      arcs(v, t) == 1;
  }
  int defects_around(int v) const
  {
    int d = defective(v) ? 1 : 0;
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      d += (label_[*u] >= 0 && defective(*u)) ? 1 : 0;
    }
    return d;
  }
  /// Applies v -> t if it lowers the defects around v; returns whether it did.
  bool attempt(int v, int t)
  {
    if (!safe(v, t))
    {
      return false;
    }
    const int before = defects_around(v);
    const int old = label_[v];
    label_[v] = t;
    if (defects_around(v) < before)
    {
      double d = std::numeric_limits<double>::infinity();
      for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
      {
        if (label_[*u] == t)
        {
          d = std::min(d, distance_[*u] + (mesh_.points[*u] - mesh_.points[v]).norm());
        }
      }
      distance_[v] = d;
      return true;
    }
    label_[v] = old;
    return false;
  }
  bool try_move_away(int v)
  {
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != label_[v] && attempt(v, label_[*u]))
      {
        return true;
      }
    }
    return false;
  }
  bool try_pull_neighbour(int v)
  {
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != label_[v] && attempt(*u, label_[v]))
      {
        return true;
      }
    }
    return false;
  }

  const TriMesh& mesh_;
  const Topology& topo_;
  std::vector<int>& label_;
  std::vector<double>& distance_;
  std::vector<char> is_site_;
  std::vector<char> simple_;
};

/// For each segment in `bad` (a connected segment whose vertex-induced subcomplex is not a
/// disk), the vertex at which a new site cuts its handle or hole: the far end of the shortest
/// non-contractible loop through the site (tree-cotree, Erickson & Whittlesey 2005). A shortest-
/// path tree from the site inside the segment, a dual spanning tree over the segment's faces and
/// one outer node (its boundary) built greedily from the longest loops down; each edge left over
/// closes a non-contractible loop of length d(u) + |uv| + d(v), and the new site goes at the far
/// endpoint of the shortest one. On a thin tube that is the vertex across the tube from the site
/// (the farthest vertex of the segment lies along the tube instead, and cutting there leaves two
/// bands: on a thin tube of cow.obj, 12 vertices round, splitting went on down to segments of a
/// single ring vertex, and 41 sites became 110 segments). -1 when no loop is found
/// (a disk segment with a single neighbour, or a closed component): the caller falls back.
std::vector<int> handle_cut_vertices(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& sites, const std::vector<int>& label, const std::vector<int>& bad)
{
  const int n = mesh.num_vertices();
  const int m = static_cast<int>(sites.size());
  std::vector<int> slot(m, -1);
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    slot[bad[k]] = static_cast<int>(k);
  }
  // Shortest-path trees inside the segments, all at once (segments do not share vertices).
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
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

struct SegmentStats
{
  std::vector<int> v, e, f;
};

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

} // namespace

std::vector<double> cvt_density(
  const std::vector<double>& d, const std::vector<double>& area, const SegmentationOptions& options)
{
  const std::size_t n = d.size();
  std::vector<double> rho(n, 0.0);
  if (options.density_mode == DensityMode::Paper)
  {
    for (std::size_t v = 0; v < n; ++v)
    {
      rho[v] = std::isfinite(d[v]) ? std::max(0.0, d[v]) : 0.0;
    }
    return rho;
  }
  double sum_da = 0.0, sum_a = 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (std::isfinite(d[v]) && area[v] > 0.0)
    {
      sum_da += std::abs(d[v]) * area[v];
      sum_a += area[v];
    }
  }
  const double mean = sum_a > 0.0 ? sum_da / sum_a : 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    double x = (mean > 0.0 && std::isfinite(d[v])) ? std::abs(d[v]) / mean : 0.0;
    x = std::min(x, options.density_clamp);
    rho[v] = std::pow(options.density_floor + x, options.density_exponent);
  }
  return rho;
}

void classify_faces_and_vertices(const TriMesh& mesh, const std::vector<int>& label,
  std::vector<int>& face_type, std::vector<int>& vertex_type)
{
  face_type.assign(mesh.num_faces(), 1);
  vertex_type.assign(mesh.num_vertices(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    const Face& t = mesh.faces[f];
    const int a = label[t[0]], b = label[t[1]], c = label[t[2]];
    int distinct = 1 + (b != a) + (c != a && c != b);
    face_type[f] = distinct;
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    if (face_type[f] == 3)
    {
      for (int v : mesh.faces[f])
      {
        vertex_type[v] = 2;
      }
    }
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    if (face_type[f] == 2)
    {
      for (int v : mesh.faces[f])
      {
        vertex_type[v] = std::max(vertex_type[v], 1);
      }
    }
  }
}

std::vector<bool> segment_is_disk(const TriMesh& mesh, const std::vector<int>& label, int m)
{
  const Topology topo(mesh);
  const SegmentStats s = segment_counts(mesh, topo, label, m);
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

Segmentation segment_mesh(const TriMesh& mesh, const SegmentationOptions& options)
{
  validate_mesh(mesh);
  const Topology topo(mesh);
  const int n = mesh.num_vertices();
  int used = 0;
  for (int v = 0; v < n; ++v)
  {
    used += topo.is_used(v) ? 1 : 0;
  }
  check_options(options, used);
  const ProgressCallback& progress = options.progress;
  report_progress(progress, 0.0);

  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t0)
  { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto t0 = Clock::now();
  Segmentation result;
  std::vector<double> area;
  if (options.curvature_density.empty())
  {
    CurvatureResult curv = compute_curvature(mesh);
    result.density = std::move(curv.density);
    area = std::move(curv.area);
  }
  else
  {
    if (static_cast<int>(options.curvature_density.size()) != n)
    {
      throw InvalidParameter("segmentation: the curvature density has " +
        std::to_string(options.curvature_density.size()) + " values for " + std::to_string(n) +
        " vertices");
    }
    result.density = options.curvature_density;
    area = mixed_vertex_areas(mesh);
  }
  report_progress(progress, 0.05);
  result.seconds_curvature = seconds_since(t0);
  t0 = Clock::now();
  const std::vector<double> rho = cvt_density(
    options.crease_angle > 0.0 && options.density_mode == DensityMode::Adapted
      ? crease_free_density(mesh, topo, result.density, options.crease_angle)
                               : result.density,
    area, options);
  std::vector<double> weight(n, 0.0);
  for (int v = 0; v < n; ++v)
  {
    weight[v] = topo.is_used(v) ? area[v] * rho[v] : 0.0;
  }

  std::vector<int> comp;
  const int num_comp = vertex_components(mesh, comp);
  std::vector<int> sites =
    initial_sites(mesh.points, weight, area, comp, num_comp, options.sites, options.seed);
  const std::vector<char> pinned = pin_sites(mesh, comp, options.pinned_sites, sites);

  const FastMarching marching(mesh, topo);
  FastMarchingResult fm = marching.run(sites);
  double energy = cvt_energy(mesh, weight, sites, fm.source);
  const int iterations = options.lloyd_iterations;
  bool stalled = false;
  for (int it = 0; it < iterations; ++it)
  {
    if (!stalled)
    {
      std::vector<int> moved = lloyd_step(mesh, weight, sites, fm.source);
      for (std::size_t i = 0; i < pinned.size(); ++i)
      {
        if (pinned[i])
        {
          moved[i] = sites[i];
        }
      }
      // Sites that move, largest decrease of their region's energy (under the current
      // labelling) first.
      std::vector<std::pair<double, int>> gain;
      {
        std::vector<double> e_old(sites.size(), 0.0), e_new(sites.size(), 0.0);
        for (int v = 0; v < n; ++v)
        {
          const int i = fm.source[v];
          if (i >= 0 && moved[i] != sites[i])
          {
            e_old[i] += weight[v] * (mesh.points[v] - mesh.points[sites[i]]).squaredNorm();
            e_new[i] += weight[v] * (mesh.points[v] - mesh.points[moved[i]]).squaredNorm();
          }
        }
        for (std::size_t i = 0; i < sites.size(); ++i)
        {
          if (moved[i] != sites[i])
          {
            gain.emplace_back(e_new[i] - e_old[i], static_cast<int>(i));
          }
        }
        std::sort(gain.begin(), gain.end());
      }
      // Try all moves; when the geodesic relabelling undoes the Euclidean decrease (eq. 3 is
      // Euclidean, the labels are geodesic), retry with the better half of the moves, a few
      // times, and keep the old state if nothing lowers the energy (monotone by construction).
      bool accepted = false;
      for (std::size_t count = gain.size(); count > 0 && !accepted; count /= 2)
      {
        std::vector<int> next = sites;
        for (std::size_t j = 0; j < count; ++j)
        {
          next[gain[j].second] = moved[gain[j].second];
        }
        // Only the regions of the moved sites are marched again (the number of moves falls
        // quickly: 4644 sites on the 557k-vertex bunny move 3098, 1458, 758, ... 1 times).
        FastMarchingResult fm_next = marching.run_incremental(fm, sites, next);
        const double e_next = cvt_energy(mesh, weight, next, fm_next.source);
        if (e_next <= energy)
        {
          sites = std::move(next);
          fm = std::move(fm_next);
          energy = e_next;
          ++result.lloyd_iterations_done;
          accepted = true;
        }
        if (count < gain.size() / 8)
        {
          break;
        }
      }
      stalled = !accepted;
    }
    result.lloyd_energy.push_back(energy);
    report_progress(progress, 0.05 + 0.75 * (it + 1) / std::max(1, iterations));
  }

  result.seconds_lloyd = seconds_since(t0);
  t0 = Clock::now();
  // Invariants: connected segments whose subcomplex is a disk.
  std::vector<int> label = std::move(fm.source);
  std::vector<double> distance = std::move(fm.distance);
  bool all_disks = false;
  std::vector<int> loop_of(n, -1);
  {
    const std::vector<std::vector<int>> loops = topo.boundary_loops();
    for (std::size_t k = 0; k < loops.size(); ++k)
    {
      for (int v : loops[k])
      {
        loop_of[v] = static_cast<int>(k);
      }
    }
  }
  for (int round = 0; round < options.max_split_rounds; ++round)
  {
    reassign_islands(mesh, topo, sites, label, distance);
    if (options.clean_borders)
    {
      BorderCleaner(mesh, topo, sites, label, distance).run(8);
    }
    const int m = static_cast<int>(sites.size());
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
    // Boundary loops count as neighbours (the patch builder closes each by a virtual vertex):
    // a segment needs two neighbours in all to meet a corner. A disk-shaped open component
    // covered by one segment has a single one, its boundary (truck.obj's small open parts).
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
    result.split_rounds = round;
    if (bad.empty())
    {
      all_disks = true;
      break;
    }
    // Split each non-disk segment by a new site across the handle or hole it wraps
    // (handle_cut_vertices), or, when it has none (a cap with a single neighbour, a whole
    // component), at its vertex farthest from its site.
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
    if (added == 0)
    {
      break;
    }
    FastMarchingResult again = marching.run(sites);
    label = std::move(again.source);
    distance = std::move(again.distance);
    report_progress(progress, 0.8 + 0.15 * (round + 1) / options.max_split_rounds);
  }
  if (!all_disks)
  {
    throw ProcessingError("segmentation: could not make every segment a topological disk within " +
      std::to_string(options.max_split_rounds) +
      " rounds of site insertion (the mesh may be non-manifold or have components too small "
      "for disk segments)");
  }
  for (std::size_t i = 0; i < sites.size(); ++i)
  {
    distance[sites[i]] = 0.0;
  }
  result.sites = std::move(sites);
  result.label = std::move(label);
  result.distance = std::move(distance);
  classify_faces_and_vertices(mesh, result.label, result.face_type, result.vertex_type);
  result.seconds_invariants = seconds_since(t0);
  report_progress(progress, 1.0);
  return result;
}

} // namespace srmesh
