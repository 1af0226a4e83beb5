// Welding: used points with equal coordinates become one (a sort), then points closer than the
// tolerance (a uniform grid).
#include "clean/clean_internal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace srmesh
{
namespace clean_internal
{

namespace
{

// Used points with exactly equal coordinates welded: the representative (smallest index) of
// every point.
std::vector<int> exact_weld(const std::vector<Vec3>& p, const std::vector<char>& used)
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
  return rep;
}

// Exact representatives closer than h joined (transitively) into the smallest index among
// them; `rep` of every used point follows.
void tolerance_weld(
  const std::vector<Vec3>& p, const std::vector<char>& used, double h, std::vector<int>& rep)
{
  const int n = static_cast<int>(p.size());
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
}

} // namespace

std::vector<int> weld(const std::vector<Vec3>& p, const std::vector<char>& used, double h)
{
  std::vector<int> rep = exact_weld(p, used);
  if (h > 0.0)
  {
    tolerance_weld(p, used, h, rep);
  }
  return rep;
}

} // namespace clean_internal
} // namespace srmesh
