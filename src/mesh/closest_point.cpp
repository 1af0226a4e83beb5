#include "mesh/closest_point.h"

#include <algorithm>
#include <limits>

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

ClosestPointQuery::ClosestPointQuery(const TriMesh& mesh)
  : mesh_(&mesh)
{
  faces_.resize(mesh.faces.size());
  for (std::size_t i = 0; i < faces_.size(); ++i)
  {
    faces_[i] = static_cast<int>(i);
  }
  build();
}

ClosestPointQuery::ClosestPointQuery(const TriMesh& mesh, std::vector<int> faces)
  : mesh_(&mesh)
  , faces_(std::move(faces))
{
  build();
}

void ClosestPointQuery::build()
{
  nodes_.clear();
  if (faces_.empty())
  {
    return;
  }
  std::vector<Vec3> centroids(mesh_->faces.size());
  for (int f : faces_)
  {
    const Face& t = mesh_->faces[f];
    centroids[f] = (mesh_->points[t[0]] + mesh_->points[t[1]] + mesh_->points[t[2]]) / 3.0;
  }
  nodes_.reserve(2 * faces_.size() / 4 + 2);
  build_node(0, static_cast<int>(faces_.size()), centroids);
}

int ClosestPointQuery::build_node(int begin, int end, std::vector<Vec3>& centroids)
{
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  Vec3 clo = lo, chi = hi;
  for (int i = begin; i < end; ++i)
  {
    const Face& t = mesh_->faces[faces_[i]];
    for (int k = 0; k < 3; ++k)
    {
      lo = lo.cwiseMin(mesh_->points[t[k]]);
      hi = hi.cwiseMax(mesh_->points[t[k]]);
    }
    clo = clo.cwiseMin(centroids[faces_[i]]);
    chi = chi.cwiseMax(centroids[faces_[i]]);
  }
  nodes_[id].lo = lo;
  nodes_[id].hi = hi;
  constexpr int kLeafSize = 4;
  if (end - begin <= kLeafSize)
  {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(faces_.begin() + begin, faces_.begin() + mid, faces_.begin() + end,
    [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  const int left = build_node(begin, mid, centroids);
  const int right = build_node(mid, end, centroids);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

static double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  const Vec3 d = (lo - p).cwiseMax(Vec3::Zero()).cwiseMax(p - hi);
  return d.squaredNorm();
}

void ClosestPointQuery::search(int node, const Vec3& p, Hit& best) const
{
  // Iterative depth-first search, nearer child first.
  int stack[128];
  int top = 0;
  stack[top++] = node;
  while (top > 0)
  {
    const Node& n = nodes_[stack[--top]];
    if (box_distance2(p, n.lo, n.hi) >= best.distance2)
    {
      continue;
    }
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
    if (dl < dr)
    {
      stack[top++] = n.right;
      stack[top++] = n.left;
    }
    else
    {
      stack[top++] = n.left;
      stack[top++] = n.right;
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
