#include "remesh/missed_points.h"

#include "mesh/closest_point.h"
#include "mesh/threads.h"

#include <algorithm>
#include <cmath>
#include <thread>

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
  ThreadGroup pool;
  for (int t = 0; t < workers; ++t)
  {
    pool.run([&, t]() {
      for (int v = t; v < n; v += workers)
      {
        if (used[v])
        {
          dist[v] = std::sqrt(query.closest(input.points[v]).distance2);
        }
      }
    });
  }
  pool.join();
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
