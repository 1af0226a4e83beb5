#include "remesh/remesh.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace srmesh
{

namespace
{
// Vertex count after `levels` Loop refinements of a mesh with v vertices, e edges, f faces.
long refined_vertex_count(long v, long e, long f, int levels)
{
  for (int l = 0; l < levels; ++l)
  {
    const long v2 = v + e;
    const long e2 = 2 * e + 3 * f;
    f *= 4;
    v = v2;
    e = e2;
  }
  return v;
}
} // namespace


long predicted_refined_vertices(const TriMesh& control, int levels)
{
  const Topology topo(control);
  long v = 0;
  for (int i = 0; i < control.num_vertices(); ++i)
  {
    v += topo.is_used(i);
  }
  return refined_vertex_count(v, topo.num_edges(), topo.num_faces(), levels);
}

long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels)
{
  long total = 0;
  for (int n : sides_per_patch)
  {
    total += refined_vertex_count(n + 1, 2L * n, n, levels); // a fan of n triangles
  }
  return total;
}

int initial_sites_for_target(long target_vertices, int levels)
{
  const double per_site = 3.0 * std::pow(4.0, levels);
  return static_cast<int>(std::max(1.0, std::round(target_vertices / per_site)));
}

} // namespace srmesh

namespace srmesh
{

MissedPoints missed_points(const TriMesh& input, const TriMesh& output, double threshold,
  double spacing, int max_points, int threads)
{
  if (!(threshold >= 0.0) || !(spacing >= 0.0))
  {
    throw InvalidParameter("missed points: the threshold and the spacing must be at least 0");
  }
  const ClosestPointQuery query(output);
  if (query.empty())
  {
    throw ProcessingError("missed points: the output has no triangles");
  }
  const int n = input.num_vertices();
  std::vector<char> used(n, 0);
  for (const Face& f : input.faces)
  {
    used[f[0]] = used[f[1]] = used[f[2]] = 1;
  }
  std::vector<double> dist(n, 0.0);
  const int workers = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < workers; ++t)
  {
    pool.emplace_back([&, t]() {
      for (int v = t; v < n; v += workers)
      {
        if (used[v])
        {
          dist[v] = std::sqrt(query.closest(input.points[v]).distance2);
        }
      }
    });
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
  MissedPoints r;
  std::vector<int> far;
  for (int v = 0; v < n; ++v)
  {
    r.max_distance = std::max(r.max_distance, dist[v]);
    if (used[v] && dist[v] > threshold)
    {
      far.push_back(v);
    }
  }
  std::stable_sort(far.begin(), far.end(), [&](int a, int b) { return dist[a] > dist[b]; });
  const double s2 = spacing * spacing;
  for (const int v : far)
  {
    if (static_cast<int>(r.vertices.size()) >= max_points)
    {
      break;
    }
    bool clear = true;
    for (const int w : r.vertices)
    {
      if ((input.points[v] - input.points[w]).squaredNorm() < s2)
      {
        clear = false;
        break;
      }
    }
    if (clear)
    {
      r.vertices.push_back(v);
    }
  }
  return r;
}

} // namespace srmesh
