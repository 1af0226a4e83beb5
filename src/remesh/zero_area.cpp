#include "remesh/zero_area.h"

#include "quality/quality.h"

#include <map>
#include <set>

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
} // namespace

ZeroAreaRepair repair_zero_area(TriMesh& mesh, std::vector<int>* face_data)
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
