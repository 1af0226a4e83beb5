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
// remembered tree (the build is deterministic, so it is the tree a new build would give).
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
  std::vector<int> tree_faces;
  std::vector<Node> nodes;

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
      faces_ = m.tree_faces;
      nodes_ = m.nodes;
      return;
    }
  }
  faces_.resize(mesh.faces.size());
  for (std::size_t i = 0; i < faces_.size(); ++i)
  {
    faces_[i] = static_cast<int>(i);
  }
  build();
  if (memo)
  {
    Memo& m = Memo::instance();
    std::lock_guard<std::mutex> lock(m.mutex);
    m.points = mesh.points;
    m.faces = mesh.faces;
    m.tree_faces = faces_;
    m.nodes = nodes_;
  }
}

ClosestPointQuery::ClosestPointQuery(const TriMesh& mesh, std::vector<int> faces)
  : mesh_(&mesh)
  , faces_(std::move(faces))
{
  build();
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
  int build(int begin, int end, std::vector<Node>& nodes, bool parallel) const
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
      std::vector<Node> right_nodes;
      ThreadGroup worker;
      worker.run([&] { build(mid, end, right_nodes, false); });
      left = build(begin, mid, nodes, false);
      worker.join();
      const int offset = static_cast<int>(nodes.size());
      for (Node& n : right_nodes)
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
};

void ClosestPointQuery::build()
{
  nodes_.clear();
  if (faces_.empty())
  {
    return;
  }
  std::vector<BuildItem> items(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i)
  {
    const Face& t = mesh_->faces[faces_[i]];
    items[i].centroid = (mesh_->points[t[0]] + mesh_->points[t[1]] + mesh_->points[t[2]]) / 3.0;
    items[i].face = faces_[i];
  }
  nodes_.reserve(2 * faces_.size() / kLeafSize + 2);
  const Builder builder{ *mesh_, items };
  builder.build(0, static_cast<int>(items.size()), nodes_,
    std::thread::hardware_concurrency() > 1);
  for (std::size_t i = 0; i < faces_.size(); ++i)
  {
    faces_[i] = items[i].face;
  }
}

static double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  const Vec3 d = (lo - p).cwiseMax(Vec3::Zero()).cwiseMax(p - hi);
  return d.squaredNorm();
}

void ClosestPointQuery::search(int node, const Vec3& p, Hit& best) const
{
  // Iterative depth-first search, nearer child first. Each entry keeps its box distance: a
  // node is skipped when that is no less than the best distance when it is popped (the best
  // only shrinks, so a child already too far when pushed is not pushed at all).
  struct Entry
  {
    int node;
    double box2;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = { node, box_distance2(p, nodes_[node].lo, nodes_[node].hi) };
  while (top > 0)
  {
    const Entry e = stack[--top];
    if (e.box2 >= best.distance2)
    {
      continue;
    }
    const Node& n = nodes_[e.node];
    if (n.left < 0)
    {
      for (int i = n.begin; i < n.end; ++i)
      {
        const Face& t = mesh_->faces[faces_[i]];
        Vec3 bary;
        const Vec3 q = closest_point_on_triangle(
          p, mesh_->points[t[0]], mesh_->points[t[1]], mesh_->points[t[2]], &bary);
        const double d2 = (q - p).squaredNorm();
        if (d2 < best.distance2)
        {
          best.distance2 = d2;
          best.point = q;
          best.bary = bary;
          best.face = faces_[i];
        }
      }
      continue;
    }
    const Node& l = nodes_[n.left];
    const Node& r = nodes_[n.right];
    const double dl = box_distance2(p, l.lo, l.hi);
    const double dr = box_distance2(p, r.lo, r.hi);
    if (top + 2 > 128)
    {
      continue; // cannot happen for balanced trees of < 2^60 faces
    }
    const Entry near = dl < dr ? Entry{ n.left, dl } : Entry{ n.right, dr };
    const Entry far = dl < dr ? Entry{ n.right, dr } : Entry{ n.left, dl };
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
  if (nodes_.empty())
  {
    throw ProcessingError("closest-point query on an empty set of triangles");
  }
  Hit best;
  best.distance2 = std::numeric_limits<double>::infinity();
  search(0, p, best);
  return best;
}

ClosestPointQuery::Hit ClosestPointQuery::closest_within(const Vec3& p, double max_distance2) const
{
  Hit best;
  best.distance2 = max_distance2;
  if (!nodes_.empty())
  {
    search(0, p, best);
  }
  return best;
}

} // namespace srmesh
