#include "mesh/closest_point.h"

#include "mesh/threads.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

namespace srmesh
{

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
  Vec3* bary)
{
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  auto out = [&](double u, double v, double w) {
    if (bary)
    {
      *bary = Vec3(u, v, w);
    }
    return Vec3(u * a + v * b + w * c);
  };
  if (d1 <= 0 && d2 <= 0)
  {
    return out(1, 0, 0);
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return out(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return out(1 - v, v, 0);
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return out(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return out(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return out(0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0))
  {
    // Degenerate triangle: fall back to the closest of its edges' endpoints.
    const double da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
    if (da <= db && da <= dc)
    {
      return out(1, 0, 0);
    }
    return db <= dc ? out(0, 1, 0) : out(0, 0, 1);
  }
  const double v = vb / sum, w = vc / sum;
  return out(1 - v - w, v, w);
}

namespace
{
// The last large tree built over all faces of a mesh, with a copy of that mesh: the stages of
// one run build the tree of the same input several times (patch builder, fit, relaxation), each
// on its own copy of the mesh. A mesh equal to the remembered one byte for byte gets the
// remembered tree, shared rather than copied (the build is deterministic, so it is the tree a
// new build would give).
constexpr std::size_t kMemoFaces = 100000;

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
} // namespace

struct ClosestPointQuery::Memo
{
  std::mutex mutex;
  std::vector<Vec3> points;
  std::vector<Face> faces;
  std::shared_ptr<const Tree> tree;

  static Memo& instance()
  {
    static Memo memo;
    return memo;
  }
};

ClosestPointQuery::ClosestPointQuery(const TriMesh& mesh)
  : mesh_(&mesh)
{
  const bool memo = mesh.faces.size() >= kMemoFaces;
  if (memo)
  {
    Memo& m = Memo::instance();
    std::lock_guard<std::mutex> lock(m.mutex);
    if (same_bytes(m.faces, mesh.faces) && same_bytes(m.points, mesh.points))
    {
      tree_ = m.tree;
      return;
    }
  }
  std::vector<int> faces(mesh.faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    faces[i] = static_cast<int>(i);
  }
  tree_ = build(mesh, std::move(faces));
  if (memo)
  {
    Memo& m = Memo::instance();
    std::lock_guard<std::mutex> lock(m.mutex);
    m.points = mesh.points;
    m.faces = mesh.faces;
    m.tree = tree_;
  }
}

ClosestPointQuery::ClosestPointQuery(const TriMesh& mesh, std::vector<int> faces)
  : mesh_(&mesh)
  , tree_(build(mesh, std::move(faces)))
{
}

namespace
{
// A face during the build: its centroid and index, moved together so that every level of the
// build scans contiguous memory.
struct BuildItem
{
  Vec3 centroid;
  int face;
};

// A node of the tree as it is built, in pre-order.
struct BuildNode
{
  Vec3 lo, hi;
  int left = -1, right = -1; // children, or -1 for a leaf
  int begin = 0, end = 0;    // range of items for a leaf
};

constexpr int kLeafSize = 4;
// Subtrees with at least this many faces are built on a second thread.
constexpr int kParallelFaces = 200000;
} // namespace

struct ClosestPointQuery::Builder
{
  const TriMesh& mesh;
  std::vector<BuildItem>& items;

  // Builds the subtree of items [begin, end) into `nodes` (pre-order: a node, its left subtree,
  // its right subtree; child ids are relative to `nodes`). The box of a node is the union of its
  // children's boxes (min / max are exact, so it equals the box of the node's triangles).
  int build(int begin, int end, std::vector<BuildNode>& nodes, bool parallel) const
  {
    const int id = static_cast<int>(nodes.size());
    nodes.emplace_back();
    if (end - begin <= kLeafSize)
    {
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
      Vec3 hi = -lo;
      for (int i = begin; i < end; ++i)
      {
        const Face& t = mesh.faces[items[i].face];
        for (int k = 0; k < 3; ++k)
        {
          lo = lo.cwiseMin(mesh.points[t[k]]);
          hi = hi.cwiseMax(mesh.points[t[k]]);
        }
      }
      nodes[id].lo = lo;
      nodes[id].hi = hi;
      nodes[id].begin = begin;
      nodes[id].end = end;
      return id;
    }
    Vec3 clo = Vec3::Constant(std::numeric_limits<double>::max());
    Vec3 chi = -clo;
    for (int i = begin; i < end; ++i)
    {
      clo = clo.cwiseMin(items[i].centroid);
      chi = chi.cwiseMax(items[i].centroid);
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
      [axis](const BuildItem& a, const BuildItem& b) {
        return a.centroid[axis] < b.centroid[axis];
      });
    int left, right;
    if (parallel && end - mid >= kParallelFaces)
    {
      // The right subtree on a second thread, appended after the left one with its ids shifted:
      // the same tree, numbered as the serial build numbers it.
      // An exception of either half (out of memory) reaches the caller through join().
      std::vector<BuildNode> right_nodes;
      ThreadGroup worker;
      worker.run([&] { build(mid, end, right_nodes, false); });
      left = build(begin, mid, nodes, false);
      worker.join();
      const int offset = static_cast<int>(nodes.size());
      for (BuildNode& n : right_nodes)
      {
        if (n.left >= 0)
        {
          n.left += offset;
          n.right += offset;
        }
      }
      right = offset;
      nodes.insert(nodes.end(), right_nodes.begin(), right_nodes.end());
    }
    else
    {
      left = build(begin, mid, nodes, parallel);
      right = build(mid, end, nodes, parallel);
    }
    nodes[id].left = left;
    nodes[id].right = right;
    nodes[id].lo = nodes[left].lo.cwiseMin(nodes[right].lo);
    nodes[id].hi = nodes[left].hi.cwiseMax(nodes[right].hi);
    return id;
  }

  // The node `id` of `nodes` and its subtree into `tree` (inner nodes in pre-order); returns
  // its encoded reference.
  static int pack(const std::vector<BuildNode>& nodes, int id, Tree& tree)
  {
    const BuildNode& n = nodes[id];
    if (n.left < 0)
    {
      tree.leaves.push_back({ n.begin, n.end });
      return ~static_cast<int>(tree.leaves.size() - 1);
    }
    const int k = static_cast<int>(tree.inner.size());
    tree.inner.emplace_back();
    tree.inner[k].lo[0] = nodes[n.left].lo;
    tree.inner[k].hi[0] = nodes[n.left].hi;
    tree.inner[k].lo[1] = nodes[n.right].lo;
    tree.inner[k].hi[1] = nodes[n.right].hi;
    const int left = pack(nodes, n.left, tree);
    const int right = pack(nodes, n.right, tree);
    tree.inner[k].child[0] = left;
    tree.inner[k].child[1] = right;
    return k;
  }
};

std::shared_ptr<const ClosestPointQuery::Tree> ClosestPointQuery::build(
  const TriMesh& mesh, std::vector<int> faces)
{
  auto tree = std::make_shared<Tree>();
  if (faces.empty())
  {
    return tree;
  }
  std::vector<BuildItem> items(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    const Face& t = mesh.faces[faces[i]];
    items[i].centroid = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0;
    items[i].face = faces[i];
  }
  std::vector<BuildNode> nodes;
  nodes.reserve(2 * faces.size() / kLeafSize + 2);
  const Builder builder{ mesh, items };
  builder.build(0, static_cast<int>(items.size()), nodes,
    std::thread::hardware_concurrency() > 1);
  tree->inner.reserve(nodes.size() / 2 + 1);
  tree->leaves.reserve(nodes.size() / 2 + 1);
  tree->root = Builder::pack(nodes, 0, *tree);
  tree->lo = nodes[0].lo;
  tree->hi = nodes[0].hi;
  tree->faces = std::move(faces);
  tree->corners.resize(items.size());
  tree->planes.resize(items.size());
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    tree->faces[i] = items[i].face;
    const Face& t = mesh.faces[items[i].face];
    tree->corners[i] = t;
    const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    const double len = n.norm();
    if (len > 0.0)
    {
      const Vec3 u = n / len;
      tree->planes[i] = { static_cast<float>(u.x()), static_cast<float>(u.y()),
        static_cast<float>(u.z()), static_cast<float>(u.dot(mesh.points[t[0]])) };
    }
    else
    {
      tree->planes[i] = { 0.0f, 0.0f, 0.0f, 0.0f };
    }
  }
  tree->reach = std::max(tree->lo.cwiseAbs().maxCoeff(), tree->hi.cwiseAbs().maxCoeff()) +
    (tree->hi - tree->lo).norm();
  return tree;
}

namespace
{
double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  const Vec3 d = (lo - p).cwiseMax(Vec3::Zero()).cwiseMax(p - hi);
  return d.squaredNorm();
}
} // namespace

template <class Accept>
void ClosestPointQuery::search(const Vec3& p, Hit& best, const Accept& accept) const
{
  // Iterative depth-first search, nearer child first. Each entry keeps its box distance: a
  // node is skipped when that is no less than the best distance when it is popped (the best
  // only shrinks, so a child already too far when pushed is not pushed at all).
  struct Entry
  {
    int ref;
    double box2;
  };
  const Tree& tree = *tree_;
  Entry stack[128];
  int top = 0;
  stack[top++] = { tree.root, box_distance2(p, tree.lo, tree.hi) };
  const std::vector<Vec3>& points = mesh_->points;
  const double slack = 1e-6 * (tree.reach + p.cwiseAbs().maxCoeff());
  while (top > 0)
  {
    const Entry e = stack[--top];
    if (e.box2 >= best.distance2)
    {
      continue;
    }
    if (e.ref < 0)
    {
      const std::array<int, 2>& leaf = tree.leaves[~e.ref];
      // A triangle whose plane is beyond this cannot be nearer than the best so far.
      double limit = std::sqrt(best.distance2) + slack;
      for (int i = leaf[0]; i < leaf[1]; ++i)
      {
        const std::array<float, 4>& plane = tree.planes[i];
        const double h = double(plane[0]) * p.x() + double(plane[1]) * p.y() +
          double(plane[2]) * p.z() - double(plane[3]);
        if (h * h > limit * limit)
        {
          continue;
        }
        const Face& t = tree.corners[i];
        if (!accept(t))
        {
          continue;
        }
        Vec3 bary;
        const Vec3 q = closest_point_on_triangle(p, points[t[0]], points[t[1]], points[t[2]], &bary);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best.distance2)
        {
          best.distance2 = d2;
          best.point = q;
          best.bary = bary;
          best.face = tree.faces[i];
          limit = std::sqrt(d2) + slack;
        }
      }
      continue;
    }
    const Inner& n = tree.inner[e.ref];
    const double dl = box_distance2(p, n.lo[0], n.hi[0]);
    const double dr = box_distance2(p, n.lo[1], n.hi[1]);
    if (top + 2 > 128)
    {
      continue; // cannot happen for balanced trees of < 2^60 faces
    }
    const Entry near = dl < dr ? Entry{ n.child[0], dl } : Entry{ n.child[1], dr };
    const Entry far = dl < dr ? Entry{ n.child[1], dr } : Entry{ n.child[0], dl };
    if (far.box2 < best.distance2)
    {
      stack[top++] = far;
    }
    if (near.box2 < best.distance2)
    {
      stack[top++] = near;
    }
  }
}

ClosestPointQuery::Hit ClosestPointQuery::closest(const Vec3& p) const
{
  if (tree_->faces.empty())
  {
    throw ProcessingError("closest-point query on an empty set of triangles");
  }
  Hit best;
  best.distance2 = std::numeric_limits<double>::infinity();
  search(p, best, [](const Face&) { return true; });
  return best;
}

ClosestPointQuery::Hit ClosestPointQuery::closest_facing(const Vec3& p, const Vec3& normal) const
{
  Hit best;
  best.distance2 = std::numeric_limits<double>::infinity();
  const std::vector<Vec3>& points = mesh_->points;
  search(p, best, [&](const Face& t) {
    const Vec3& a = points[t[0]];
    return (points[t[1]] - a).cross(points[t[2]] - a).dot(normal) > 0.0;
  });
  return best;
}

ClosestPointQuery::Hit ClosestPointQuery::closest_within(const Vec3& p, double max_distance2) const
{
  Hit best;
  best.distance2 = max_distance2;
  if (!tree_->faces.empty())
  {
    search(p, best, [](const Face&) { return true; });
  }
  return best;
}

} // namespace srmesh
