// The CVT density rho (paper eq. 4-5 or the adapted form) and the curvature density with sharp
// creases taken out.
#include "segment/segmentation_internal.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace srmesh
{
namespace segmentation_internal
{

namespace
{

// The vertices of sharp crease lines: connected edges whose faces' normals differ by more than
// `angle` degrees, at least kMinEdges of them. Empty when there are none.
std::vector<char> crease_vertices(const TriMesh& mesh, const Topology& topo, double angle)
{
  const int n = mesh.num_vertices();
  std::vector<Vec3> normal(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const Face& t = mesh.faces[f];
    normal[f] = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
    const double len = normal[f].norm();
    normal[f] = len > 0.0 ? Vec3(normal[f] / len) : Vec3::Zero();
  }
  const double cos_limit = std::cos(angle * 3.14159265358979323846 / 180.0);
  // Sharp edges, grouped into connected crease lines; only lines of at least kMinEdges edges
  // count (a scan's isolated folded edges and short ridges are curvature to adapt to).
  constexpr int kMinEdges = 12;
  std::vector<int> sharp;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const int* ef = topo.edge_faces_begin(e);
    if (topo.edge_faces_end(e) - ef == 2 && normal[ef[0]].dot(normal[ef[1]]) < cos_limit)
    {
      sharp.push_back(e);
      parent[root(topo.edge_vertices(e)[0])] = root(topo.edge_vertices(e)[1]);
    }
  }
  std::vector<int> line_edges(n, 0);
  for (const int e : sharp)
  {
    ++line_edges[root(topo.edge_vertices(e)[0])];
  }
  std::vector<char> crease(n, 0);
  int creased = 0;
  for (const int e : sharp)
  {
    if (line_edges[root(topo.edge_vertices(e)[0])] >= kMinEdges)
    {
      for (const int v : topo.edge_vertices(e))
      {
        creased += crease[v] ? 0 : 1;
        crease[v] = 1;
      }
    }
  }
  if (creased == 0)
  {
    return {};
  }
  return crease;
}

} // namespace

std::vector<double> crease_free_density(const TriMesh& mesh, const Topology& topo,
  const std::vector<double>& density, double angle)
{
  const int n = mesh.num_vertices();
  const std::vector<char> crease = crease_vertices(mesh, topo, angle);
  if (crease.empty())
  {
    return density;
  }
  // The zone: crease vertices and their neighbours (whose one-rings see the fold too).
  std::vector<char> zone = crease;
  for (int v = 0; v < n; ++v)
  {
    if (crease[v])
    {
      for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
      {
        zone[*w] = 1;
      }
    }
  }
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < n; ++v)
  {
    if (!zone[v] && topo.is_used(v))
    {
      sum += density[v];
      ++count;
    }
  }
  if (count == 0)
  {
    return density;
  }
  std::vector<double> out = density;
  for (int v = 0; v < n; ++v)
  {
    if (zone[v])
    {
      out[v] = sum / count;
    }
  }
  return out;
}

} // namespace segmentation_internal

std::vector<double> cvt_density(
  const std::vector<double>& d, const std::vector<double>& area, const SegmentationOptions& options)
{
  const std::size_t n = d.size();
  std::vector<double> rho(n, 0.0);
  if (options.density_mode == DensityMode::Paper)
  {
    for (std::size_t v = 0; v < n; ++v)
    {
      rho[v] = std::isfinite(d[v]) ? std::max(0.0, d[v]) : 0.0;
    }
    return rho;
  }
  double sum_da = 0.0, sum_a = 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (std::isfinite(d[v]) && area[v] > 0.0)
    {
      sum_da += std::abs(d[v]) * area[v];
      sum_a += area[v];
    }
  }
  const double mean = sum_a > 0.0 ? sum_da / sum_a : 0.0;
  for (std::size_t v = 0; v < n; ++v)
  {
    double x = (mean > 0.0 && std::isfinite(d[v])) ? std::abs(d[v]) / mean : 0.0;
    x = std::min(x, options.density_clamp);
    rho[v] = std::pow(options.density_floor + x, options.density_exponent);
  }
  return rho;
}

} // namespace srmesh
