#include "stitch/snapping.h"

#include "mesh/closest_point.h"
#include "mesh/threads.h"
#include "mesh/topology.h"
#include "quality/quality.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace srmesh
{

namespace
{

enum class SnapOutcome
{
  None,
  Full,
  Partial,
};

// Snaps a vertex onto the input point `target`, which the mesh misses by `miss` (its closest
// point lies on face `hit_face`). Candidates are the vertices of that face and their
// neighbours, nearest first, none snapped or on the boundary yet: the first whose move keeps
// its triangles well shaped and unturned goes onto the point; failing that, when the miss
// exceeds the partial threshold, the nearest one moves part of the way.
SnapOutcome snap_one(TriMesh& mesh, const Topology& topo, const TriMesh& input,
  const ClosestPointQuery& in_query,
  std::vector<char>& moved, const Vec3& target, double miss, int hit_face,
  const SnapOptions& options, double tau_partial)
{
  // Candidates: the vertices of the face the input point projects to and their
  // neighbours, nearest first; the first whose move keeps its triangles well shaped wins.
  std::vector<std::pair<double, int>> cands;
  for (int v : mesh.faces[hit_face])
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
  SnapOutcome outcome = SnapOutcome::None;
  const auto folded = [&](const Vec3& normal, const Face& t) {
    const Vec3 c = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0;
    const Face& g = input.faces[in_query.closest(c).face];
    const Vec3 m = (input.points[g[1]] - input.points[g[0]]).cross(input.points[g[2]] - input.points[g[0]]);
    return normal.dot(m) < 0.0;
  };
  // Phase 0: full snaps of the candidates; phase 1: a partial move of the nearest one.
  for (int phase = 0; phase < 2 && outcome == SnapOutcome::None; ++phase)
  {
    if (phase == 1 && !(options.partial_threshold > 0 && miss > tau_partial))
    {
      break;
    }
    tried = 0;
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
      std::vector<char> before_folded;
      for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f)
      {
        const Face& t = mesh.faces[*f];
        before.push_back(triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
        before_n.push_back((mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]));
        before_folded.push_back(options.refuse_folds && folded(before_n.back(), t));
      }
      // Does `best` at x keep its triangles well shaped, unturned and facing the input's way
      // (a triangle folded against the input triangle nearest to its centroid is refused)?
      auto acceptable = [&](const Vec3& x, double min_angle) {
        mesh.points[best] = x;
        int k = 0;
        for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f, ++k)
        {
          const Face& t = mesh.faces[*f];
          const Vec3 n = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
          const double a = triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
          // No triangle may turn over (tips and groove bottoms make steep but unfolded ones).
          const double len = n.norm() * before_n[k].norm();
          const double turn = len > 0 ? n.dot(before_n[k]) / len : -1.0;
          if ((a < min_angle && a < before[k]) || turn < 0.1 || (options.refuse_folds && folded(n, t) && !before_folded[k]))
          {
            mesh.points[best] = old;
            return false;
          }
        }
        return true;
      };
      // A partial move leaves the vertex off the surface: its triangles may not run farther
      // from the input than the point is missed by now (or the partial threshold).
      const double ring_bound = std::max(tau_partial, 0.75 * miss);
      auto ring_close = [&] {
        for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f)
        {
          const Face& t = mesh.faces[*f];
          for (const Vec3& x : { Vec3((mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3),
                 Vec3(0.5 * (mesh.points[best] + mesh.points[t[0]])),
                 Vec3(0.5 * (mesh.points[best] + mesh.points[t[1]])),
                 Vec3(0.5 * (mesh.points[best] + mesh.points[t[2]])) })
          {
            if (in_query.closest(x).distance2 > ring_bound * ring_bound)
            {
              return false;
            }
          }
        }
        return true;
      };
      if (phase == 0 && acceptable(target, options.min_angle))
      {
        moved[best] = 1;
        outcome = SnapOutcome::Full;
        break;
      }
      if (phase == 1)
      {
        // The nearest candidate cannot reach the point: move it as far towards it as the
        // shape bounds allow (bisection on the fraction of the way), when that is at
        // least a quarter of the way.
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 8; ++it)
        {
          const double mid = 0.5 * (lo + hi);
          const bool ok = acceptable(old + mid * (target - old), options.min_angle) && ring_close();
          (ok ? lo : hi) = mid;
        }
        mesh.points[best] = old;
        if (lo >= 0.25 && acceptable(old + lo * (target - old), options.min_angle))
        {
          moved[best] = 1;
          outcome = SnapOutcome::Partial;
          break;
        }
        mesh.points[best] = old;
        break; // only the nearest candidate
      }
      mesh.points[best] = old;
    }
  }
  return outcome;
}

double mean_edge_length(const TriMesh& mesh)
{
  double sum = 0.0;
  for (const Face& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += (mesh.points[f[k]] - mesh.points[f[(k + 1) % 3]]).norm();
    }
  }
  return mesh.faces.empty() ? 0.0 : sum / (3.0 * mesh.faces.size());
}

} // namespace

SnapResult snap_to_missed_points(TriMesh& mesh, const TriMesh& input, const SnapOptions& options)
{
  if (options.threshold <= 0 || options.passes <= 0 || mesh.faces.empty())
  {
    return SnapResult();
  }
  return snap_to_missed_points(mesh, ClosestPointQuery(input), options);
}

SnapResult snap_to_missed_points(
  TriMesh& mesh, const ClosestPointQuery& in_query, const SnapOptions& options)
{
  SnapResult result;
  if (options.threshold <= 0 || options.passes <= 0 || mesh.faces.empty())
  {
    return result;
  }
  const TriMesh& input = in_query.mesh();
  const double diagonal = bounding_box_diagonal(input.points);
  const double resolution = options.edge_ratio * mean_edge_length(mesh);
  const double tau = std::max(options.threshold * diagonal, resolution);
  const double tau_partial = std::max(options.partial_threshold * diagonal, resolution);
  const Topology topo(mesh);
  std::vector<char> in_used(input.points.size(), 0);
  for (const Face& f : input.faces)
  {
    in_used[f[0]] = in_used[f[1]] = in_used[f[2]] = 1;
  }
  const int n_in = input.num_vertices();
  std::vector<char> moved(mesh.points.size(), 0);
  // Pass 0 measures every input vertex; later passes only those that were farther than half
  // the threshold (snaps and the relaxation around them are local moves, so the others stay
  // well inside it, and the later passes skip most of the distance queries).
  std::vector<double> dist(n_in, 0.0);
  std::vector<int> face(n_in, -1);
  std::vector<int> active;
  for (int v = 0; v < n_in; ++v)
  {
    if (in_used[v])
    {
      active.push_back(v);
    }
  }
  for (int pass = 0; pass < options.passes; ++pass)
  {
    const ClosestPointQuery query(mesh);
    const int threads = std::max(1, options.threads);
    const int n_active = static_cast<int>(active.size());
    ThreadGroup pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.run([&, t] {
        for (int i = t; i < n_active; i += threads)
        {
          const int v = active[i];
          const ClosestPointQuery::Hit hit = query.closest(input.points[v]);
          dist[v] = std::sqrt(hit.distance2);
          face[v] = hit.face;
        }
      });
    }
    pool.join();
    if (pass == 0)
    {
      std::vector<int> near_miss;
      for (const int v : active)
      {
        if (dist[v] > 0.5 * tau)
        {
          near_miss.push_back(v);
        }
      }
      active = std::move(near_miss);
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
      if (options.max_snaps >= 0 && result.snapped + pass_snaps >= options.max_snaps)
      {
        break;
      }
      const SnapOutcome outcome = snap_one(mesh, topo, input, in_query, moved, input.points[p], dist[p],
        face[p], options, tau_partial);
      if (outcome == SnapOutcome::None)
      {
        ++result.rejected;
        continue;
      }
      ++pass_snaps;
      result.partial += outcome == SnapOutcome::Partial ? 1 : 0;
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
