#include "remesh/zero_area.h"

#include "quality/quality.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace srmesh
{

namespace
{
// Drops the dead faces and the removed tips (points renumbered, order kept).
void compact(TriMesh& mesh, const std::vector<char>& alive, const std::set<int>& dropped,
  std::vector<int>* face_data)
{
  if (!dropped.empty())
  {
    std::vector<int> map(mesh.points.size(), -1);
    std::vector<Vec3> points;
    points.reserve(mesh.points.size() - dropped.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
    {
      if (!dropped.count(static_cast<int>(i)))
      {
        map[i] = static_cast<int>(points.size());
        points.push_back(mesh.points[i]);
      }
    }
    mesh.points = std::move(points);
    for (Face& t : mesh.faces)
    {
      for (int& x : t)
      {
        x = map[x];
      }
    }
  }
  std::size_t next = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    if (alive[f])
    {
      mesh.faces[next] = mesh.faces[f];
      if (face_data)
      {
        (*face_data)[next] = (*face_data)[f];
      }
      ++next;
    }
  }
  mesh.faces.resize(next);
  if (face_data)
  {
    face_data->resize(next);
  }
}
// A sliver over the boundary edge (a, b) whose apex v is on the boundary too (two stretches of
// boundary meet at v): removing it would pinch v. Instead v moves off the edge, to the side
// that makes the face's normal agree with those of v's other faces, by the shortest of the
// distances tried (a quarter of the edge's length, halved down to a millionth) that gives v's
// faces a smallest angle of min(20 degrees, the best any distance gives), none of them zero or
// turned over. Refused, and v left where it was, when no distance does.
template <typename Zero>
bool nudge_apex(TriMesh& mesh, const std::vector<char>& alive, int face, int a, int b, int v,
  const Zero& zero)
{
  std::vector<int> around;
  Vec3 normal = Vec3::Zero();
  for (std::size_t g = 0; g < mesh.faces.size(); ++g)
  {
    const Face& t = mesh.faces[g];
    if (alive[g] && static_cast<int>(g) != face && (t[0] == v || t[1] == v || t[2] == v))
    {
      around.push_back(static_cast<int>(g));
      const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
      normal += n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    }
  }
  const Vec3 edge = mesh.points[b] - mesh.points[a];
  Vec3 side = normal.cross(edge);
  if (around.empty() || side.norm() <= 0 || edge.norm() <= 0)
  {
    return false;
  }
  side.normalize();
  std::vector<Vec3> before(around.size());
  for (std::size_t i = 0; i < around.size(); ++i)
  {
    const Face& t = mesh.faces[around[i]];
    before[i] = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
  }
  const Vec3 start = mesh.points[v];
  // Every distance's smallest angle; then the shortest move that reaches min(20 degrees, the
  // best of them): v moves no farther than its faces need.
  std::vector<std::pair<double, double>> tried; // (h, smallest angle) of the valid moves
  for (double h = 0.25; h >= 1e-6; h /= 2)
  {
    mesh.points[v] = start + h * edge.norm() * side;
    bool ok = !zero(a, b, v);
    double angle = triangle_min_angle(mesh.points[a], mesh.points[b], mesh.points[v]);
    for (std::size_t i = 0; ok && i < around.size(); ++i)
    {
      const Face& t = mesh.faces[around[i]];
      const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
      ok = !zero(t[0], t[1], t[2]) && n.dot(before[i]) > 0;
      angle = std::min(angle, triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
    }
    if (ok)
    {
      tried.push_back({ h, angle });
    }
  }
  mesh.points[v] = start;
  if (tried.empty())
  {
    return false;
  }
  double best = 0;
  for (const auto& t : tried)
  {
    best = std::max(best, t.second);
  }
  const double enough = std::min(20.0, best);
  double h = tried.front().first;
  for (const auto& t : tried) // longest move first: the last one that is enough is the shortest
  {
    if (t.second >= enough)
    {
      h = t.first;
    }
  }
  mesh.points[v] = start + h * edge.norm() * side;
  return true;
}
} // namespace

ZeroAreaRepair repair_zero_area(
  TriMesh& mesh, std::vector<int>* face_data, bool move_boundary_apexes)
{
  ZeroAreaRepair r;
  std::vector<Face>& faces = mesh.faces;
  const auto P = [&](int i) -> const Vec3& { return mesh.points[i]; };
  const double diag = used_bounding_box_diagonal(mesh);
  const auto zero = [&](int a, int b, int c) { return degenerate_triangle(P(a), P(b), P(c), diag); };
  bool any = false;
  for (const Face& t : faces)
  {
    if (zero(t[0], t[1], t[2]))
    {
      any = true;
      break;
    }
  }
  if (!any)
  {
    return r;
  }
  std::vector<char> alive(faces.size(), 1);
  std::set<int> dropped; // ear tips removed with their face
  bool changed = true;
  // One repair a round: every change makes the edge map stale.
  for (int round = 0; round < 20 && changed; ++round)
  {
    changed = false;
    std::map<std::pair<int, int>, int> edge; // directed edge -> face
    std::map<int, int> uses;                 // point -> faces using it
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (alive[f])
      {
        for (int k = 0; k < 3; ++k)
        {
          edge[{ faces[f][k], faces[f][(k + 1) % 3] }] = static_cast<int>(f);
          ++uses[faces[f][k]];
        }
      }
    }
    std::set<int> boundary;
    for (const auto& e : edge)
    {
      if (!edge.count({ e.first.second, e.first.first }))
      {
        boundary.insert(e.first.first);
        boundary.insert(e.first.second);
      }
    }
    const auto has_edge = [&](int a, int b) { return edge.count({ a, b }) || edge.count({ b, a }); };
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (!alive[f] || !zero(faces[f][0], faces[f][1], faces[f][2]))
      {
        continue;
      }
      int k = 0;
      double longest = -1;
      for (int j = 0; j < 3; ++j)
      {
        const double l = (P(faces[f][(j + 1) % 3]) - P(faces[f][j])).squaredNorm();
        if (l > longest)
        {
          longest = l;
          k = j;
        }
      }
      const int a = faces[f][k], b = faces[f][(k + 1) % 3], v = faces[f][(k + 2) % 3];
      const auto opp = edge.find({ b, a });
      if (opp == edge.end())
      {
        // On the boundary: the apex joins it when it is interior and both its edges have faces.
        if (!boundary.count(v) && edge.count({ v, b }) && edge.count({ a, v }))
        {
          alive[f] = 0;
          ++r.removed;
          changed = true;
          break;
        }
        // A flat ear: one end of the boundary edge has no other face; the face goes with that
        // tip, if the other two corners stay used.
        const int tip = uses[a] == 1 ? a : (uses[b] == 1 ? b : -1);
        const int single = (uses[a] == 1) + (uses[b] == 1) + (uses[v] == 1);
        if (tip >= 0 && single == 1)
        {
          alive[f] = 0;
          dropped.insert(tip);
          ++r.removed;
          changed = true;
          break;
        }
        if (move_boundary_apexes && boundary.count(v) &&
          nudge_apex(mesh, alive, static_cast<int>(f), a, b, v, zero))
        {
          ++r.nudged;
          changed = true;
          break;
        }
        continue;
      }
      const int g = opp->second;
      int w = -1;
      for (const int x : faces[g])
      {
        w = (x != a && x != b) ? x : w;
      }
      if (w < 0 || w == v || has_edge(v, w) || zero(a, w, v) || zero(w, b, v))
      {
        continue;
      }
      faces[f] = { a, w, v };
      faces[g] = { w, b, v };
      ++r.flipped;
      changed = true;
      break;
    }
  }
  if (r.flipped + r.removed > 0)
  {
    compact(mesh, alive, dropped, face_data);
  }
  return r;
}

} // namespace srmesh
