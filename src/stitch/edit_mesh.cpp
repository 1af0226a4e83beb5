#include "stitch/edit_mesh.h"

#include "quality/quality.h"
#include "stitch/projection.h"

#include <algorithm>
#include <unordered_map>

namespace srmesh
{

EdgeMesh::EdgeMesh(TriMesh& mesh)
  : mesh_(&mesh)
{
  vf_.assign(mesh.points.size(), {});
  alive_.assign(mesh.faces.size(), 1);
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(3 * mesh.faces.size());
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      vf_[mesh.faces[f][k]].push_back(f);
      ++count[edge_key(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3])];
    }
  }
  boundary_.assign(mesh.points.size(), 0);
  for (const auto& kv : count)
  {
    if (kv.second == 1)
    {
      boundary_[kv.first & 0xffffffffu] = 1;
      boundary_[kv.first >> 32] = 1;
    }
  }
}

int EdgeMesh::directed_face(int a, int b, int* third) const
{
  for (int f : vf_[a])
  {
    const Face& t = mesh_->faces[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] == a && t[(k + 1) % 3] == b)
      {
        if (third)
        {
          *third = t[(k + 2) % 3];
        }
        return f;
      }
    }
  }
  return -1;
}

bool EdgeMesh::has_edge(int a, int b) const
{
  for (int f : vf_[a])
  {
    const Face& t = mesh_->faces[f];
    if (t[0] == b || t[1] == b || t[2] == b)
    {
      return true;
    }
  }
  return false;
}

void EdgeMesh::neighbors(int v, std::vector<int>& out) const
{
  out.clear();
  for (int f : vf_[v])
  {
    for (int x : mesh_->faces[f])
    {
      if (x != v && std::find(out.begin(), out.end(), x) == out.end())
      {
        out.push_back(x);
      }
    }
  }
}

int EdgeMesh::valence(int v) const
{
  thread_local std::vector<int> n; // no allocation per call (the finishes run on two threads)
  neighbors(v, n);
  return static_cast<int>(n.size());
}

int EdgeMesh::third(int f, int a, int b) const
{
  for (int v : mesh_->faces[f])
  {
    if (v != a && v != b)
    {
      return v;
    }
  }
  return -1;
}

int EdgeMesh::edge_faces(int a, int b, int faces[2]) const
{
  int n = 0;
  for (int f : vf_[a])
  {
    const Face& t = mesh_->faces[f];
    if (t[0] == b || t[1] == b || t[2] == b)
    {
      if (n < 2)
      {
        faces[n] = f;
      }
      ++n;
    }
  }
  return n;
}

bool EdgeMesh::opposite(int f, int a, int b, int& g, int& d) const
{
  int faces[2];
  if (edge_faces(a, b, faces) != 2)
  {
    return false;
  }
  g = faces[0] == f ? faces[1] : faces[0];
  d = third(g, a, b);
  return d >= 0;
}

std::vector<std::uint64_t> EdgeMesh::interior_edges() const
{
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * mesh_->faces.size());
  for (std::size_t f = 0; f < mesh_->faces.size(); ++f)
  {
    if (alive_[f])
    {
      const Face& t = mesh_->faces[f];
      for (int k = 0; k < 3; ++k)
      {
        keys.push_back(edge_key(t[k], t[(k + 1) % 3]));
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint64_t> interior;
  for (std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i])
    {
      ++j;
    }
    if (j - i == 2)
    {
      interior.push_back(keys[i]);
    }
    i = j;
  }
  return interior;
}

int EdgeMesh::add_vertex(const Vec3& p, bool on_boundary)
{
  mesh_->points.push_back(p);
  vf_.emplace_back();
  boundary_.push_back(on_boundary ? 1 : 0);
  return mesh_->num_vertices() - 1;
}

int EdgeMesh::add_face(const Face& t)
{
  mesh_->faces.push_back(t);
  alive_.push_back(1);
  const int f = mesh_->num_faces() - 1;
  for (int v : t)
  {
    vf_[v].push_back(f);
  }
  return f;
}

void EdgeMesh::set_face(int f, const Face& t)
{
  for (int v : mesh_->faces[f])
  {
    erase(v, f);
  }
  mesh_->faces[f] = t;
  for (int v : t)
  {
    vf_[v].push_back(f);
  }
}

void EdgeMesh::kill_face(int f)
{
  for (int v : mesh_->faces[f])
  {
    erase(v, f);
  }
  alive_[f] = 0;
}

void EdgeMesh::erase(int v, int f)
{
  auto& l = vf_[v];
  l.erase(std::remove(l.begin(), l.end(), f), l.end());
}

void EdgeMesh::flip(int f, int g, int a, int b, int c, int d)
{
  set_face(f, { a, d, c });
  set_face(g, { d, b, c });
}

int EdgeMesh::split(int f, int g, int a, int b, int c, int d, const Vec3& p)
{
  const int m = add_vertex(p);
  set_face(f, { a, m, c });
  set_face(g, { b, m, d });
  add_face({ m, b, c });
  add_face({ m, a, d });
  return m;
}

bool flip_keeps_facing(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd,
  double min_cos)
{
  const Vec3 n_old = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
  const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
  if (n1.dot(n_old) <= 0 || n2.dot(n_old) <= 0 || n1.dot(n2) <= 0)
  {
    return false;
  }
  return !(min_cos > 0 && n1.dot(n2) <= min_cos * n1.norm() * n2.norm());
}

FlipAngles flip_angles(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd)
{
  FlipAngles r;
  r.before = std::min(triangle_min_angle(pa, pb, pc), triangle_min_angle(pb, pa, pd));
  r.after = std::min(triangle_min_angle(pa, pd, pc), triangle_min_angle(pd, pb, pc));
  return r;
}

void remove_faces(TriMesh& mesh, const std::vector<char>& drop, std::vector<int>* face_data)
{
  std::size_t out = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    if (f < drop.size() && drop[f])
    {
      continue;
    }
    mesh.faces[out] = mesh.faces[f];
    if (face_data)
    {
      (*face_data)[out] = (*face_data)[f];
    }
    ++out;
  }
  mesh.faces.resize(out);
  if (face_data)
  {
    face_data->resize(out);
  }
}

void remove_unused_vertices(TriMesh& mesh)
{
  std::vector<int> map(mesh.points.size(), -1);
  for (const Face& t : mesh.faces)
  {
    for (int v : t)
    {
      map[v] = 0;
    }
  }
  int next = 0;
  for (std::size_t v = 0; v < map.size(); ++v)
  {
    if (map[v] == 0)
    {
      mesh.points[next] = mesh.points[v];
      map[v] = next++;
    }
  }
  mesh.points.resize(next);
  for (Face& t : mesh.faces)
  {
    for (int& v : t)
    {
      v = map[v];
    }
  }
}

} // namespace srmesh
