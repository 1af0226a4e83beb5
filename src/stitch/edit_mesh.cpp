#include "stitch/edit_mesh.h"

#include "stitch/projection.h"

namespace srmesh
{

EdgeMesh::EdgeMesh(TriMesh& mesh)
  : mesh_(&mesh)
{
  edge_faces_.reserve(3 * mesh.faces.size());
  valence_.assign(mesh.points.size(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      auto it = edge_faces_.find(edge_key(a, b));
      if (it == edge_faces_.end())
      {
        edge_faces_.emplace(edge_key(a, b), std::array<int, 2>{ f, -1 });
        ++valence_[a];
        ++valence_[b];
      }
      else
      {
        it->second[1] = it->second[1] < 0 ? f : -2;
      }
    }
  }
  on_boundary_.assign(mesh.points.size(), 0);
  for (const auto& kv : edge_faces_)
  {
    if (kv.second[1] == -1)
    {
      on_boundary_[kv.first & 0xffffffffu] = 1;
      on_boundary_[kv.first >> 32] = 1;
    }
  }
}

bool EdgeMesh::has_edge(int a, int b) const
{
  return edge_faces_.count(edge_key(a, b)) != 0;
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

bool EdgeMesh::opposite(int f, int a, int b, int& g, int& d) const
{
  auto it = edge_faces_.find(edge_key(a, b));
  if (it == edge_faces_.end() || it->second[1] < 0)
  {
    return false;
  }
  g = it->second[0] == f ? it->second[1] : it->second[0];
  d = third(g, a, b);
  return d >= 0;
}

void EdgeMesh::replace_face(int a, int b, int from, int to)
{
  for (int& x : edge_faces_[edge_key(a, b)])
  {
    if (x == from)
    {
      x = to;
    }
  }
}

void EdgeMesh::add_edge_face(int a, int b, int f)
{
  auto it = edge_faces_.find(edge_key(a, b));
  if (it == edge_faces_.end())
  {
    edge_faces_.emplace(edge_key(a, b), std::array<int, 2>{ f, -1 });
  }
  else
  {
    it->second[1] = it->second[1] == -1 ? f : -2;
  }
}

void EdgeMesh::flip(int f, int g, int a, int b, int c, int d)
{
  edge_faces_.erase(edge_key(a, b));
  edge_faces_.emplace(edge_key(c, d), std::array<int, 2>{ f, g });
  replace_face(b, c, f, g);
  replace_face(a, d, g, f);
  mesh_->faces[f] = { a, d, c };
  mesh_->faces[g] = { d, b, c };
  --valence_[a];
  --valence_[b];
  ++valence_[c];
  ++valence_[d];
}

int EdgeMesh::split(int f, int g, int a, int b, int c, int d, const Vec3& p)
{
  TriMesh& m = *mesh_;
  const int v = static_cast<int>(m.points.size());
  const int h = m.num_faces(), k = h + 1;
  m.points.push_back(p);
  valence_.push_back(4);
  on_boundary_.push_back(0);
  ++valence_[c];
  ++valence_[d];
  edge_faces_.erase(edge_key(a, b));
  m.faces[f] = { a, v, c };
  m.faces[g] = { b, v, d };
  m.faces.push_back({ v, b, c });
  m.faces.push_back({ v, a, d });
  replace_face(b, c, f, h);
  replace_face(a, d, g, k);
  add_edge_face(a, v, f);
  add_edge_face(a, v, k);
  add_edge_face(v, b, g);
  add_edge_face(v, b, h);
  add_edge_face(v, c, f);
  add_edge_face(v, c, h);
  add_edge_face(v, d, g);
  add_edge_face(v, d, k);
  return v;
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
