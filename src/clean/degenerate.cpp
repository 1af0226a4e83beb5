// Degenerate triangles (a repeated corner, zero area) and duplicated triangles removed, and the
// cracks that removed zero-area triangles leave closed again.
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
// Zero area relative to the triangle's own size: |(b - a) x (c - a)| <= tolerance * L^2, L the
// longest edge, i.e. the height over the longest edge is at most tolerance * L. Relative to
// the triangle rather than to the whole mesh's diagonal, so a small but well-shaped part next to
// a far-away one (a sphere and a triangle 1e12 away) is not taken for zero area.
bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c, double tolerance)
{
  const double longest2 =
    std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
  return !((b - a).cross(c - a).norm() > tolerance * longest2);
}
} // namespace

TriMesh remove_degenerate_faces(const TriMesh& in, const std::vector<int>& rep,
  double area_tolerance, std::vector<int>& fmap, std::vector<int>& sliver_vertex, CleanResult& r)
{
  TriMesh m;
  m.points = in.points;
  for (int fi = 0; fi < in.num_faces(); ++fi)
  {
    const Face f = { rep[in.faces[fi][0]], rep[in.faces[fi][1]], rep[in.faces[fi][2]] };
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
    {
      ++r.repeated_index_faces_removed;
      continue;
    }
    if (zero_area(m.points[f[0]], m.points[f[1]], m.points[f[2]], area_tolerance))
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
  return m;
}

// Sorted (smallest, middle, largest corner, index): bucketed by the smallest corner (the index
// order is kept in a bucket), then each bucket, a few faces, by insertion sort. Equal
// neighbours in that order are duplicates; the first (smallest index) is kept.
void remove_duplicate_faces(TriMesh& m, std::vector<int>& fmap, CleanResult& r)
{
  const int nv = m.num_vertices();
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

namespace
{

// The corner of `by_x` (sorted by x, `xs` their x) strictly inside edge (a, b) and on its line
// (|(b - a) x (p - a)| <= area_tolerance * |b - a|^2) that is nearest a, other than c; -1 when
// there is none or when a split there would leave a triangle (a, p, c) or (p, b, c) of zero area.
int corner_inside_edge(const TriMesh& m, const std::vector<int>& by_x,
  const std::vector<double>& xs, double slack, double area_tolerance, int a, int b, int c)
{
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
    if (t > 0.0 && t < 1.0 && ab.cross(ap).norm() <= area_tolerance * ab.squaredNorm() &&
      t < best_t)
    {
      best = p;
      best_t = t;
    }
  }
  if (best < 0)
  {
    return -1;
  }
  const bool zero = zero_area(m.points[a], m.points[best], m.points[c], area_tolerance) ||
    zero_area(m.points[best], m.points[b], m.points[c], area_tolerance);
  return zero ? -1 : best;
}

} // namespace

// A zero-area triangle whose corner lies inside its opposite edge leaves a crack when removed:
// the faces on either side meet the line in different vertices (T-junctions). Such a crack is
// closed by splitting every boundary edge between corners of removed triangles at the corners
// lying on it (|(b - a) x (p - a)| <= area_tolerance * |b - a|^2, strictly between a and b),
// repeated until no edge changes. `slack` widens the x range searched for such corners.
void close_sliver_cracks(TriMesh& m, std::vector<int>& fmap, std::vector<int> corners,
  double area_tolerance, double slack_length, CleanResult& r)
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
  std::sort(by_x.begin(), by_x.end(),
    [&](int u, int w) { return m.points[u][0] < m.points[w][0]; });
  std::vector<double> xs(by_x.size());
  for (std::size_t i = 0; i < by_x.size(); ++i)
  {
    xs[i] = m.points[by_x[i]][0];
  }
  const double slack = slack_length + 1e-300;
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
      const int best = corner_inside_edge(m, by_x, xs, slack, area_tolerance, a, b, c);
      if (best < 0)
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

} // namespace clean_internal
} // namespace srmesh
