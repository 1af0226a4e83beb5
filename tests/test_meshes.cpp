#include "test_meshes.h"

#include "quality/quality.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace srmesh
{
namespace test
{

TriMesh icosahedron(double radius)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  m.points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  for (Vec3& p : m.points)
  {
    p = p.normalized() * radius;
  }
  m.faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  return m;
}

TriMesh icosphere(int levels, double radius)
{
  TriMesh m = icosahedron(1.0);
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      const int id = m.num_vertices();
      m.points.push_back((m.points[a] + m.points[b]).normalized());
      mid[key] = id;
      return id;
    };
    std::vector<Face> faces;
    faces.reserve(4 * m.faces.size());
    for (const Face& f : m.faces)
    {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      faces.push_back({ f[0], a, c });
      faces.push_back({ f[1], b, a });
      faces.push_back({ f[2], c, b });
      faces.push_back({ a, b, c });
    }
    m.faces = std::move(faces);
  }
  for (Vec3& p : m.points)
  {
    p *= radius;
  }
  return m;
}

TriMesh torus(int nu, int nv, double R, double r)
{
  TriMesh m;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2 * pi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2 * pi * j / nv;
      m.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // Outward orientation: (u, v) increasing is counter-clockwise seen from outside.
      m.faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

double min_angle(const TriMesh& m)
{
  double worst = 180.0;
  for (const Face& f : m.faces)
  {
    worst = std::min(worst, triangle_min_angle(m.points[f[0]], m.points[f[1]], m.points[f[2]]));
  }
  return worst;
}

TriMesh grid(int nx, int ny, double sx, double sy, bool alternate)
{
  TriMesh m;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      m.points.emplace_back(sx * i / nx, sy * j / ny, 0.0);
    }
  }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      if (alternate && (i + j) % 2)
      {
        m.faces.push_back({ id(i, j), id(i + 1, j), id(i, j + 1) });
        m.faces.push_back({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        m.faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  return m;
}

std::string data_path(const std::string& name)
{
  return std::string(SRMESH_TESTING_DATA) + "/" + name;
}

} // namespace test
} // namespace srmesh
