#include "mesh/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_set>
#include <utility>

namespace srmesh
{

namespace
{

std::uint64_t edge_key(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

// The faces of every undirected edge of the mesh being refined: an open-addressing table keyed
// by the edge's two points, with the first two faces in the slot and any further ones (edges of
// more than two faces) in a side list. Refinement does millions of lookups on inputs of a
// million faces; a table of one heap vector per edge made building it most of the time.
class EdgeFaces
{
public:
  explicit EdgeFaces(std::size_t edges) { rehash(edges); }

  bool contains(std::uint64_t k) const { return find(k) >= 0; }

  /// The faces of edge k (empty when k is not an edge).
  std::vector<int> faces(std::uint64_t k) const
  {
    std::vector<int> out;
    const long i = find(k);
    if (i >= 0)
    {
      const Slot& s = slots_[i];
      out.assign(s.face, s.face + std::min(s.count, 2));
      if (s.more >= 0)
      {
        out.insert(out.end(), more_[s.more].begin(), more_[s.more].end());
      }
    }
    return out;
  }

  /// Whether edge k has exactly two faces, and then which.
  bool two_faces(std::uint64_t k, int& f, int& g) const
  {
    const long i = find(k);
    if (i < 0 || slots_[i].count != 2)
    {
      return false;
    }
    f = slots_[i].face[0];
    g = slots_[i].face[1];
    return true;
  }

  void add(std::uint64_t k, int f)
  {
    Slot& s = slots_[insert(k)];
    if (s.count < 2)
    {
      s.face[s.count] = f;
    }
    else
    {
      if (s.more < 0)
      {
        s.more = static_cast<int>(more_.size());
        more_.emplace_back();
      }
      more_[s.more].push_back(f);
    }
    ++s.count;
  }

  void replace(std::uint64_t k, int from, int to)
  {
    Slot& s = slots_[find(k)];
    for (int j = 0; j < std::min(s.count, 2); ++j)
    {
      s.face[j] = s.face[j] == from ? to : s.face[j];
    }
    if (s.more >= 0)
    {
      std::replace(more_[s.more].begin(), more_[s.more].end(), from, to);
    }
  }

  /// Edge k gets exactly the faces f and g.
  void set(std::uint64_t k, int f, int g)
  {
    erase(k);
    add(k, f);
    add(k, g);
  }

  void erase(std::uint64_t k)
  {
    const long i = find(k);
    if (i >= 0)
    {
      slots_[i] = Slot{};
      slots_[i].key = kErased;
      --live_;
    }
  }

private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static constexpr std::uint64_t kErased = kEmpty - 1;

  struct Slot
  {
    std::uint64_t key = kEmpty;
    int count = 0;
    int face[2] = { -1, -1 };
    int more = -1; ///< index into more_ of the faces after the first two
  };

  std::size_t home(std::uint64_t k) const
  {
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
  }

  long find(std::uint64_t k) const
  {
    for (std::size_t i = home(k);; i = (i + 1) & mask_)
    {
      if (slots_[i].key == k)
      {
        return static_cast<long>(i);
      }
      if (slots_[i].key == kEmpty)
      {
        return -1;
      }
    }
  }

  std::size_t insert(std::uint64_t k)
  {
    const long found = find(k);
    if (found >= 0)
    {
      return static_cast<std::size_t>(found);
    }
    if (10 * (used_ + 1) > 7 * slots_.size())
    {
      rehash(live_ + 1);
    }
    std::size_t i = home(k);
    while (slots_[i].key != kEmpty && slots_[i].key != kErased)
    {
      i = (i + 1) & mask_;
    }
    used_ += slots_[i].key == kEmpty ? 1 : 0;
    ++live_;
    slots_[i] = Slot{};
    slots_[i].key = k;
    return i;
  }

  // A table at most half full for `edges` edges; erased slots are dropped.
  void rehash(std::size_t edges)
  {
    std::size_t size = 16;
    while (size < 2 * edges)
    {
      size *= 2;
    }
    std::vector<Slot> old(size);
    old.swap(slots_);
    mask_ = size - 1;
    used_ = live_;
    for (const Slot& s : old)
    {
      if (s.key != kEmpty && s.key != kErased)
      {
        std::size_t i = home(s.key);
        while (slots_[i].key != kEmpty)
        {
          i = (i + 1) & mask_;
        }
        slots_[i] = s;
      }
    }
  }

  std::vector<Slot> slots_;
  std::vector<std::vector<int>> more_;
  std::size_t mask_ = 0;
  std::size_t live_ = 0; ///< edges in the table
  std::size_t used_ = 0; ///< slots not empty (edges and erased ones)
};

// The mesh being refined: faces plus the faces of every undirected edge.
class Refiner
{
public:
  Refiner(const TriMesh& mesh, const RefineOptions& options)
    : o_(options)
    , edges_(mesh.faces.size() * 3 / 2 + 16)
  {
    r_.mesh = mesh;
    for (int f = 0; f < r_.mesh.num_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        edges_.add(key(f, k), f);
      }
    }
  }

  // Longest edge first; after each split the edges around the new point are legalised
  // (Lawson flips where the surface is flat enough), so slivers are not split into more
  // slivers. Stops (without an error) when the point budget is spent.
  void refine()
  {
    // Every edge once, in the iteration order of a hash set of the edge keys filled in face
    // order. The flips of the first legalisation depend on the order the edges are visited in
    // (a fan of slivers can be legalised several ways), and the results downstream are
    // sensitive to them; this order is deterministic for a given standard library.
    std::vector<std::pair<int, int>> all;
    {
      std::unordered_set<std::uint64_t> keys;
      keys.reserve(r_.mesh.faces.size() * 2);
      for (int f = 0; f < r_.mesh.num_faces(); ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          keys.insert(key(f, k));
        }
      }
      all.reserve(keys.size());
      for (const std::uint64_t k : keys)
      {
        all.emplace_back(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
      }
    }
    legalize(all); // the input's own non-Delaunay flat pairs first
    for (const auto& [a, b] : all)
    {
      push_if_long(a, b);
    }
    push_fresh();
    while (!queue_.empty())
    {
      const auto [a, b] = queue_.top().second;
      queue_.pop();
      const std::vector<int> faces = edges_.faces(edge_key(a, b));
      if (faces.empty())
      {
        continue; // split or flipped earlier
      }
      if (static_cast<long>(r_.mesh.points.size()) >= o_.max_points)
      {
        r_.budget_spent = true;
        break;
      }
      std::vector<std::pair<int, int>> link;
      split(a, b, faces, link);
      ++r_.splits;
      legalize(link);
      push_fresh();
    }
  }

  // Lawson flips from the given edges outwards; the new edges go to fresh_.
  void legalize(std::vector<std::pair<int, int>> stack)
  {
    long budget = 20 * static_cast<long>(stack.size()) + 100;
    while (!stack.empty() && budget-- > 0)
    {
      auto [a, b] = stack.back();
      stack.pop_back();
      int c = -1, d = -1;
      if (!flippable(a, b, c, d))
      {
        continue;
      }
      flip(a, b, c, d);
      ++r_.flips;
      fresh_.emplace_back(c, d);
      stack.emplace_back(a, c);
      stack.emplace_back(c, b);
      stack.emplace_back(b, d);
      stack.emplace_back(d, a);
    }
  }

  RefinedMesh take() { return std::move(r_); }

private:
  std::uint64_t key(int f, int k) const
  {
    const Face& t = r_.mesh.faces[f];
    return edge_key(t[k], t[(k + 1) % 3]);
  }

  double length(int a, int b) const { return (r_.mesh.points[a] - r_.mesh.points[b]).norm(); }

  void push_if_long(int a, int b)
  {
    const double l = length(a, b);
    if (l > o_.max_edge)
    {
      queue_.push({ l, { std::min(a, b), std::max(a, b) } });
    }
  }

  void push_fresh()
  {
    for (const auto& [a, b] : fresh_)
    {
      if (edges_.contains(edge_key(a, b)))
      {
        push_if_long(a, b);
      }
    }
    fresh_.clear();
  }

  // The corner of face f that is neither a nor b.
  int opposite(int f, int a, int b) const
  {
    for (const int v : r_.mesh.faces[f])
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  }

  // Splits edge {a, b} at its midpoint m in every face using it: face (u, v, w) with u -> v
  // the edge becomes (u, m, w) and a new face (m, v, w).
  int split(int a, int b, const std::vector<int>& faces, std::vector<std::pair<int, int>>& link)
  {
    const int m = r_.mesh.num_vertices();
    r_.mesh.points.push_back(0.5 * (r_.mesh.points[a] + r_.mesh.points[b]));
    r_.parents.push_back({ a, b });
    edges_.erase(edge_key(a, b));
    for (const int f : faces)
    {
      Face t = r_.mesh.faces[f];
      int k = 0;
      while (!((t[k] == a && t[(k + 1) % 3] == b) || (t[k] == b && t[(k + 1) % 3] == a)))
      {
        ++k;
      }
      const int u = t[k], v = t[(k + 1) % 3], w = t[(k + 2) % 3];
      const int g = r_.mesh.num_faces();
      r_.mesh.faces[f] = { u, m, w };
      r_.mesh.faces.push_back({ m, v, w });
      edges_.add(edge_key(u, m), f);
      edges_.add(edge_key(m, v), g);
      edges_.add(edge_key(m, w), f);
      edges_.add(edge_key(m, w), g);
      edges_.replace(edge_key(v, w), f, g);
      fresh_.emplace_back(u, m);
      fresh_.emplace_back(m, v);
      fresh_.emplace_back(m, w);
      link.emplace_back(v, w);
      link.emplace_back(w, u);
    }
    return m;
  }

  // Edge {a, b} (a < b) with exactly two faces that lie in one plane, whose flip gives two
  // properly oriented triangles and a new edge, and that fails the Delaunay test. On success
  // a -> b is the edge's direction in its first face, c and d the opposite corners.
  bool flippable(int& a, int& b, int& c, int& d) const
  {
    int f = -1, g = -1;
    if (!edges_.two_faces(edge_key(a, b), f, g))
    {
      return false;
    }
    const Face& t = r_.mesh.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      if ((t[k] == a || t[k] == b) && (t[(k + 1) % 3] == a || t[(k + 1) % 3] == b))
      {
        a = t[k];
        b = t[(k + 1) % 3];
        c = t[(k + 2) % 3];
      }
    }
    d = opposite(g, a, b);
    if (c == d || edges_.contains(edge_key(c, d)))
    {
      return false;
    }
    const std::vector<Vec3>& p = r_.mesh.points;
    const Vec3 n1 = (p[b] - p[a]).cross(p[c] - p[a]);
    const Vec3 n2 = (p[a] - p[b]).cross(p[d] - p[b]);
    const double ab = (p[b] - p[a]).norm();
    if (n1.norm() <= 0.0 || n2.norm() <= 0.0 || n1.dot(n2) <= 0.0)
    {
      return false;
    }
    // Flat enough: each opposite corner within the tolerance of the other triangle's plane,
    // so the flip moves the surface by less than that.
    const double tolerance = o_.flatness * std::min(ab, o_.max_edge);
    if (std::abs(n1.normalized().dot(p[d] - p[a])) > tolerance ||
      std::abs(n2.normalized().dot(p[c] - p[a])) > tolerance)
    {
      return false;
    }
    const Vec3 m1 = (p[a] - p[c]).cross(p[d] - p[c]);
    const Vec3 m2 = (p[b] - p[d]).cross(p[c] - p[d]);
    if (m1.dot(n1) <= 0.0 || m2.dot(n1) <= 0.0)
    {
      return false; // the quad is not convex
    }
    const auto angle = [&](int apex, int x, int y) {
      const Vec3 u = (p[x] - p[apex]).normalized(), v = (p[y] - p[apex]).normalized();
      return std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    };
    return angle(c, a, b) + angle(d, a, b) > M_PI + 1e-9;
  }

  // Faces (a, b, c) and (b, a, d) become (c, a, d) and (d, b, c).
  void flip(int a, int b, int c, int d)
  {
    int f = -1, g = -1;
    edges_.two_faces(edge_key(a, b), f, g);
    if (opposite(f, a, b) != c)
    {
      std::swap(f, g);
    }
    edges_.erase(edge_key(a, b));
    r_.mesh.faces[f] = { c, a, d };
    r_.mesh.faces[g] = { d, b, c };
    edges_.replace(edge_key(a, d), g, f);
    edges_.replace(edge_key(b, c), f, g);
    edges_.set(edge_key(c, d), f, g);
  }

  const RefineOptions& o_;
  RefinedMesh r_;
  EdgeFaces edges_;
  std::priority_queue<std::pair<double, std::pair<int, int>>> queue_; ///< edges to split
  std::vector<std::pair<int, int>> fresh_; ///< edges made since the queue was last fed
};

} // namespace

RefinedMesh refine_without_moving(const TriMesh& mesh, const RefineOptions& options)
{
  if (!(options.max_edge > 0.0))
  {
    throw InvalidParameter("the refinement's longest edge must be > 0");
  }
  bool any_long = false;
  for (const Face& f : mesh.faces)
  {
    for (int k = 0; k < 3 && !any_long; ++k)
    {
      any_long = (mesh.points[f[k]] - mesh.points[f[(k + 1) % 3]]).norm() > options.max_edge;
    }
  }
  if (!any_long)
  {
    RefinedMesh same;
    same.mesh = mesh;
    return same;
  }
  Refiner refiner(mesh, options);
  refiner.refine();
  return refiner.take();
}

std::vector<double> interpolate_to_refined(const RefinedMesh& refined,
  const std::vector<double>& values)
{
  std::vector<double> out = values;
  out.reserve(values.size() + refined.parents.size());
  for (const auto& [a, b] : refined.parents)
  {
    out.push_back(0.5 * (out[a] + out[b]));
  }
  return out;
}

} // namespace srmesh
