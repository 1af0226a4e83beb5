// Where the Lloyd relaxation starts: the connected components, the initial sites drawn in
// proportion to density x area and spread by dart throwing, and the pinned sites.
#include "segment/segmentation_internal.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <unordered_map>
#include <utility>

namespace srmesh
{
namespace segmentation_internal
{
namespace
{

/// Weight, area and used-vertex count of each component.
struct ComponentTotals
{
  std::vector<double> weight, area;
  std::vector<int> vertices;
};

ComponentTotals component_totals(const std::vector<double>& weight,
  const std::vector<double>& area, const std::vector<int>& comp, int num_comp)
{
  const int n = static_cast<int>(weight.size());
  ComponentTotals t;
  t.weight.assign(num_comp, 0.0);
  t.area.assign(num_comp, 0.0);
  t.vertices.assign(num_comp, 0);
  for (int v = 0; v < n; ++v)
  {
    if (comp[v] >= 0)
    {
      t.weight[comp[v]] += weight[v];
      t.area[comp[v]] += area[v];
      ++t.vertices[comp[v]];
    }
  }
  return t;
}

/// Number of sites of each component: at least one, the rest in proportion to the components'
/// weights (their areas when nothing has weight) by largest remainders, never more than the
/// component's vertices.
std::vector<int> sites_per_component(const ComponentTotals& t, int m)
{
  const std::vector<double>& cw = t.weight;
  const std::vector<double>& ca = t.area;
  const std::vector<int>& cn = t.vertices;
  const int num_comp = static_cast<int>(cw.size());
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
  return k;
}

using Keys = std::vector<std::pair<double, int>>; // (key, vertex), smallest key first

/// The vertices of each component in weighted random order (Efraimidis & Spirakis keys
/// -log(u) / w). Zero-weight vertices come after every positive-weight vertex, in a
/// deterministic pseudo-random order. One draw per vertex, then one per zero-weight vertex in
/// component order, so the order depends on the seed only.
std::vector<Keys> weighted_random_order(const std::vector<double>& weight,
  const std::vector<int>& comp, int num_comp, std::uint64_t seed)
{
  const int n = static_cast<int>(weight.size());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Keys> keys(num_comp);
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
  for (Keys& kc : keys)
  {
    // Ties among zero-weight vertices: keep a deterministic pseudo-random order.
    for (auto& e : kc)
    {
      if (!std::isfinite(e.first))
      {
        e.first = std::numeric_limits<double>::max() * (0.5 + 0.5 * uni(rng));
      }
    }
    std::sort(kc.begin(), kc.end());
  }
  return keys;
}

/// Dart throwing in the weighted random order `kc` of one component: a candidate is accepted
/// unless it lies closer to an accepted site than (a fraction of) their expected cell radii,
/// r_v = sqrt(A_v / pi) with A_v = (W_c / k_c) / rho_v the area of a cell of weight W_c / k_c at
/// density rho_v. This spreads the initial sites (pure weighted sampling clumps them, and the
/// vertex-snapped Lloyd iteration freezes before it has spread them). The fraction starts at
/// 1.5 (about the densest random packing) and shrinks by 0.8 per pass until `want` sites are
/// placed; they are appended to `sites`.
void throw_darts(const std::vector<Vec3>& points, const std::vector<double>& weight,
  const std::vector<double>& area, const Keys& kc, int want, double component_weight,
  double component_area, std::vector<int>& sites)
{
  const double cell_weight = component_weight > 0.0 ? component_weight / want : 0.0;
  std::vector<double> radius(kc.size(), 0.0);
  double r_max = 0.0;
  for (std::size_t j = 0; j < kc.size(); ++j)
  {
    const int v = kc[j].second;
    const double rho = area[v] > 0.0 ? weight[v] / area[v] : 0.0;
    radius[j] = (rho > 0.0 && cell_weight > 0.0)
      ? std::sqrt(cell_weight / rho / 3.14159265358979)
      : (component_area > 0.0 ? std::sqrt(component_area / want / 3.14159265358979) : 0.0);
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
      const Vec3& p = points[v];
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

} // namespace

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

std::vector<int> initial_sites(const std::vector<Vec3>& points, const std::vector<double>& weight,
  const std::vector<double>& area, const std::vector<int>& comp, int num_comp, int m,
  std::uint64_t seed)
{
  const ComponentTotals totals = component_totals(weight, area, comp, num_comp);
  const std::vector<int> k = sites_per_component(totals, m);
  const std::vector<Keys> keys = weighted_random_order(weight, comp, num_comp, seed);
  std::vector<int> sites;
  for (int c = 0; c < num_comp; ++c)
  {
    throw_darts(points, weight, area, keys[c], k[c], totals.weight[c], totals.area[c], sites);
  }
  return sites;
}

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

} // namespace segmentation_internal
} // namespace srmesh
