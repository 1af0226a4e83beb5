#include "remesh/hierarchy.h"

#include "mesh/tri_mesh.h"

#include <algorithm>
#include <map>
#include <set>
#include <iterator>
#include <unordered_map>

namespace srmesh
{

namespace
{

// A triangle with its smallest id first, orientation kept.
std::array<int, 3> canonical(int a, int b, int c)
{
  if (b < a && b < c)
  {
    return { b, c, a };
  }
  if (c < a && c < b)
  {
    return { c, a, b };
  }
  return { a, b, c };
}

// The level at which a point of this coordinate appears: every weight is a multiple of
// 2^(L - level), not all of 2^(L - level + 1).
int level_of(const BaseCoordinate& b, int levels)
{
  int level = 0;
  for (int j = 0; j < 3; ++j)
  {
    if (b.vertex[j] >= 0)
    {
      int w = b.weight[j], z = 0;
      while (z < levels && w % 2 == 0)
      {
        w /= 2;
        ++z;
      }
      level = std::max(level, levels - z);
    }
  }
  return level;
}

struct CoordinateHash
{
  std::size_t operator()(const BaseCoordinate& b) const
  {
    std::size_t h = static_cast<std::size_t>(b.segment) * 0x9e3779b97f4a7c15ULL;
    for (int j = 0; j < 3; ++j)
    {
      h = (h ^ static_cast<std::size_t>(b.vertex[j] + 1)) * 0x100000001b3ULL;
      h = (h ^ static_cast<std::size_t>(b.weight[j])) * 0x100000001b3ULL;
    }
    return h;
  }
};

// The triangles as sorted canonical triples (a multiset, compared with ==).
std::vector<std::array<int, 3>> sorted_triangles(const std::vector<Face>& faces,
  const std::vector<int>* renumber = nullptr)
{
  std::vector<std::array<int, 3>> t;
  t.reserve(faces.size());
  for (const Face& f : faces)
  {
    t.push_back(renumber
        ? canonical((*renumber)[f[0]], (*renumber)[f[1]], (*renumber)[f[2]])
        : canonical(f[0], f[1], f[2]));
  }
  std::sort(t.begin(), t.end());
  return t;
}

std::string describe(const BaseCoordinate& b)
{
  std::string s;
  for (int j = 0; j < 3 && b.vertex[j] >= 0; ++j)
  {
    s += (s.empty() ? "" : " + ") + std::to_string(b.weight[j]) + " * base vertex " +
      std::to_string(b.vertex[j]);
  }
  return s;
}

} // namespace

SemiRegularHierarchy build_hierarchy(const TriMesh& mesh, const std::vector<BaseCoordinate>& base,
  const PatchLayout& layout, int levels)
{
  const int nv = mesh.num_vertices();
  if (static_cast<int>(base.size()) != nv)
  {
    throw ProcessingError("hierarchy: the mesh has " + std::to_string(nv) +
      " vertices and " + std::to_string(base.size()) + " base coordinates");
  }
  const int N = 1 << levels;

  // 1. Every vertex by its place on the base mesh, and its level.
  std::unordered_map<BaseCoordinate, int, CoordinateHash> vertex_at;
  vertex_at.reserve(nv);
  std::vector<int> level(nv);
  for (int v = 0; v < nv; ++v)
  {
    if (base[v].vertex[0] < 0)
    {
      throw ProcessingError("hierarchy: vertex " + std::to_string(v) + " has no base coordinate");
    }
    if (!vertex_at.emplace(base[v], v).second)
    {
      throw ProcessingError("hierarchy: two vertices at " + describe(base[v]));
    }
    level[v] = level_of(base[v], levels);
  }

  // 2. Coarser levels first: level k is a prefix of level k + 1.
  std::vector<int> order(nv);
  for (int v = 0; v < nv; ++v)
  {
    order[v] = v;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return level[a] < level[b]; });
  SemiRegularHierarchy h;
  h.new_id.assign(nv, -1);
  std::vector<int> count(levels + 1, 0);
  for (int i = 0; i < nv; ++i)
  {
    h.new_id[order[i]] = i;
    ++count[level[order[i]]];
  }
  for (int k = 1; k <= levels; ++k)
  {
    count[k] += count[k - 1];
  }
  const auto id_at = [&](const BaseCoordinate& b) {
    const auto it = vertex_at.find(b);
    if (it == vertex_at.end())
    {
      throw ProcessingError("hierarchy: no vertex at " + describe(b));
    }
    return h.new_id[it->second];
  };

  // 3. Level k: the lattice of step 2^(L-k) on every base triangle (centre, corner0, corner1).
  h.levels.resize(levels + 1);
  h.parent_edge.resize(levels + 1);
  for (int k = 0; k <= levels; ++k)
  {
    TriMesh& m = h.levels[k];
    m.points.resize(count[k]);
    for (int i = 0; i < count[k]; ++i)
    {
      m.points[i] = mesh.points[order[i]];
    }
    const int s = 1 << (levels - k);
    for (std::size_t p = 0; p < layout.patches.size(); ++p)
    {
      for (const PatchSide& side : layout.patches[p].sides)
      {
        const std::array<int, 3> abc{ { layout.center_vertex(static_cast<int>(p)),
          layout.corner_vertex(side.corner0), layout.corner_vertex(side.corner1) } };
        const auto at = [&](int i, int j) {
          return id_at(make_base_coordinate(abc, { { N - i - j, i, j } }, static_cast<int>(p)));
        };
        for (int i = 0; i + s <= N; i += s)
        {
          for (int j = 0; i + j + s <= N; j += s)
          {
            m.faces.push_back({ at(i, j), at(i + s, j), at(i, j + s) });
            if (k == levels)
            {
              h.face_segment.push_back(static_cast<int>(p));
            }
            if (i + j + 2 * s <= N)
            {
              m.faces.push_back({ at(i + s, j), at(i + s, j + s), at(i, j + s) });
              if (k == levels)
              {
                h.face_segment.push_back(static_cast<int>(p));
              }
            }
          }
        }
      }
    }
  }

  // 4. The finest level must be the mesh itself.
  const std::vector<std::array<int, 3>> expected = sorted_triangles(h.levels[levels].faces);
  const std::vector<std::array<int, 3>> actual = sorted_triangles(mesh.faces, &h.new_id);
  if (expected != actual)
  {
    std::vector<std::array<int, 3>> absent;
    std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(),
      std::back_inserter(absent));
    const std::size_t missing = absent.size();
    throw ProcessingError("hierarchy: the mesh is not the " + std::to_string(levels) +
      "-fold split of its base mesh (" + std::to_string(missing) + " of " +
      std::to_string(expected.size()) + " triangles of the split missing)");
  }

  // 5. Parent edges: a point new at level k has exactly two weights that are odd multiples of
  // 2^(L-k); its parents are the two points of level k - 1 half a step either way.
  for (int k = 0; k <= levels; ++k)
  {
    h.parent_edge[k].assign(count[k], { { -1, -1 } });
    const int half = 1 << (levels - k);
    for (int i = k == 0 ? count[0] : count[k - 1]; i < count[k]; ++i)
    {
      const BaseCoordinate& b = base[order[i]];
      int odd[2] = { -1, -1 }, n_odd = 0;
      for (int j = 0; j < 3; ++j)
      {
        if (b.vertex[j] >= 0 && (b.weight[j] / half) % 2 != 0 && n_odd < 2)
        {
          odd[n_odd++] = j;
        }
      }
      if (n_odd != 2)
      {
        throw ProcessingError("hierarchy: the point at " + describe(b) + " has no parent edge");
      }
      std::array<int, 3> wa = b.weight, wb = b.weight;
      wa[odd[0]] -= half;
      wa[odd[1]] += half;
      wb[odd[0]] += half;
      wb[odd[1]] -= half;
      int a = id_at(make_base_coordinate(b.vertex, wa, b.segment));
      int c = id_at(make_base_coordinate(b.vertex, wb, b.segment));
      h.parent_edge[k][i] = { { std::min(a, c), std::max(a, c) } };
    }
  }
  return h;
}

std::string check_subdivision_connectivity(const TriMesh& coarse, const TriMesh& fine,
  const std::vector<std::array<int, 2>>& parent_edge)
{
  const int nc = coarse.num_vertices();
  const int nf = fine.num_vertices();
  if (static_cast<int>(parent_edge.size()) != nf)
  {
    return "ParentEdge has " + std::to_string(parent_edge.size()) + " tuples for " +
      std::to_string(nf) + " points";
  }
  if (nf < nc)
  {
    return "the finer level has fewer points (" + std::to_string(nf) + ") than the coarser (" +
      std::to_string(nc) + ")";
  }
  for (int i = 0; i < nc; ++i)
  {
    if (parent_edge[i][0] != -1 || parent_edge[i][1] != -1)
    {
      return "point " + std::to_string(i) + " of the coarser level has a parent edge";
    }
    if (fine.points[i] != coarse.points[i])
    {
      return "point " + std::to_string(i) + " moved between the levels";
    }
  }
  std::set<std::pair<int, int>> coarse_edges;
  for (const Face& f : coarse.faces)
  {
    for (int j = 0; j < 3; ++j)
    {
      coarse_edges.insert(std::minmax(f[j], f[(j + 1) % 3]));
    }
  }
  std::map<std::pair<int, int>, int> mid;
  for (int i = nc; i < nf; ++i)
  {
    const std::pair<int, int> e = std::minmax(parent_edge[i][0], parent_edge[i][1]);
    if (coarse_edges.count(e) == 0)
    {
      return "point " + std::to_string(i) + " has the parent edge " + std::to_string(e.first) +
        " " + std::to_string(e.second) + ", not an edge of the coarser level";
    }
    if (!mid.emplace(e, i).second)
    {
      return "points " + std::to_string(mid[e]) + " and " + std::to_string(i) +
        " have the same parent edge";
    }
  }
  if (mid.size() != coarse_edges.size())
  {
    return std::to_string(coarse_edges.size() - mid.size()) +
      " edges of the coarser level have no midpoint";
  }
  std::vector<Face> children;
  children.reserve(4 * coarse.faces.size());
  for (const Face& f : coarse.faces)
  {
    const int a = f[0], b = f[1], c = f[2];
    const int ab = mid[std::minmax(a, b)], bc = mid[std::minmax(b, c)], ca = mid[std::minmax(c, a)];
    children.push_back({ a, ab, ca });
    children.push_back({ b, bc, ab });
    children.push_back({ c, ca, bc });
    children.push_back({ ab, bc, ca });
  }
  const std::vector<std::array<int, 3>> expected = sorted_triangles(children);
  const std::vector<std::array<int, 3>> actual = sorted_triangles(fine.faces);
  if (expected != actual)
  {
    for (const auto& t : actual)
    {
      if (!std::binary_search(expected.begin(), expected.end(), t))
      {
        return "triangle " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
          std::to_string(t[2]) + " of the finer level is not a child of a coarser triangle";
      }
    }
    return "the finer level has " + std::to_string(fine.faces.size()) + " triangles, not the " +
      std::to_string(expected.size()) + " children of the coarser level's";
  }
  return "";
}

} // namespace srmesh
