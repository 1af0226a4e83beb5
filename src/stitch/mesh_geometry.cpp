#include "stitch/mesh_geometry.h"

#include <algorithm>
#include <utility>

namespace srmesh
{

std::vector<double> smoothed_edge_lengths(const TriMesh& mesh, int passes)
{
  const int nv = mesh.num_vertices();
  std::vector<double> sum(nv, 0.0), size(nv, 0.0);
  std::vector<int> n(nv, 0);
  std::vector<std::pair<int, int>> edges;
  for (const Face& t : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b)
      {
        edges.emplace_back(a, b);
      }
      else
      {
        edges.emplace_back(b, a);
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& e : edges)
  {
    const double l = (mesh.points[e.first] - mesh.points[e.second]).norm();
    sum[e.first] += l;
    sum[e.second] += l;
    ++n[e.first];
    ++n[e.second];
  }
  for (int v = 0; v < nv; ++v)
  {
    size[v] = n[v] > 0 ? sum[v] / n[v] : 0.0;
  }
  for (int pass = 0; pass < passes; ++pass)
  {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (const auto& e : edges)
    {
      sum[e.first] += size[e.second];
      sum[e.second] += size[e.first];
    }
    for (int v = 0; v < nv; ++v)
    {
      if (n[v] > 0)
      {
        size[v] = 0.5 * size[v] + 0.5 * sum[v] / n[v];
      }
    }
  }
  return size;
}

std::vector<char> vertices_of_bad_triangles(const TriMesh& mesh, double max_min_angle)
{
  std::vector<char> bad(mesh.points.size(), 0);
  for (const Face& t : mesh.faces)
  {
    if (face_min_angle(mesh, t) < max_min_angle)
    {
      for (int v : t)
      {
        bad[v] = 1;
      }
    }
  }
  return bad;
}

} // namespace srmesh
