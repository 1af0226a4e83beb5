#include "stitch/snap.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace srmesh
{

SnapResult snap_to_missed_points(TriMesh& mesh, const TriMesh& input, const SnapOptions& options)
{
  SnapResult result;
  if (options.threshold <= 0 || options.passes <= 0 || mesh.faces.empty())
  {
    return result;
  }
  const double tau = options.threshold * bounding_box_diagonal(input.points);
  const Topology topo(mesh);
  const Topology in_topo(input);
  const int n_in = input.num_vertices();
  std::vector<char> moved(mesh.points.size(), 0);
  for (int pass = 0; pass < options.passes; ++pass)
  {
    const ClosestPointQuery query(mesh);
    std::vector<double> dist(n_in, 0.0);
    std::vector<int> face(n_in, -1);
    const int threads = std::max(1, options.threads);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] {
        for (int v = t; v < n_in; v += threads)
        {
          if (!in_topo.is_used(v))
          {
            continue;
          }
          const ClosestPointQuery::Hit hit = query.closest(input.points[v]);
          dist[v] = std::sqrt(hit.distance2);
          face[v] = hit.face;
        }
      });
    }
    for (auto& th : pool)
    {
      th.join();
    }
    const double worst = *std::max_element(dist.begin(), dist.end());
    if (pass == 0)
    {
      result.max_distance_before = worst;
    }
    result.max_distance_after = worst;
    std::vector<int> order;
    for (int v = 0; v < n_in; ++v)
    {
      if (dist[v] > tau)
      {
        order.push_back(v);
      }
    }
    if (order.empty())
    {
      break;
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return dist[a] > dist[b]; });
    int pass_snaps = 0;
    for (int p : order)
    {
      const Vec3& target = input.points[p];
      // Candidates: the vertices of the face the input point projects to and their
      // neighbours, nearest first; the first whose move keeps its triangles well shaped wins.
      std::vector<std::pair<double, int>> cands;
      for (int v : mesh.faces[face[p]])
      {
        cands.emplace_back((mesh.points[v] - target).squaredNorm(), v);
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          cands.emplace_back((mesh.points[*w] - target).squaredNorm(), *w);
        }
      }
      std::sort(cands.begin(), cands.end());
      cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
      int tried = 0;
      bool done = false;
      for (const auto& cand : cands)
      {
        const int best = cand.second;
        if (moved[best] || topo.is_boundary_vertex(best))
        {
          continue;
        }
        if (++tried > options.candidates)
        {
          break;
        }
        const Vec3 old = mesh.points[best];
        std::vector<double> before;
        std::vector<Vec3> before_n;
        for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f)
        {
          const Face& t = mesh.faces[*f];
          before.push_back(triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
          before_n.push_back((mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]));
        }
        mesh.points[best] = target;
        bool ok = true;
        int k = 0;
        for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f, ++k)
        {
          const Face& t = mesh.faces[*f];
          const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
          const double a = triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
          // No triangle may turn over (tips and groove bottoms make steep but unfolded ones).
          const double len = n.norm() * before_n[k].norm();
          const double turn = len > 0 ? n.dot(before_n[k]) / len : -1.0;
          if ((a < options.min_angle && a < before[k]) || turn < 0.1)
          {
            ok = false;
            break;
          }
        }
        if (ok)
        {
          moved[best] = 1;
          ++pass_snaps;
          done = true;
          break;
        }
        mesh.points[best] = old;
      }
      if (!done)
      {
        ++result.rejected;
      }
    }
    result.snapped += pass_snaps;
    result.moved = moved;
    if (pass_snaps == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace srmesh
