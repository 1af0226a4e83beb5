#include "stitch/snap.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>
#include <cstdint>
#include <unordered_map>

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
  const double tau_partial = options.partial_threshold * bounding_box_diagonal(input.points);
  const double partial_angle = options.min_angle;
  const ClosestPointQuery in_query(input);
  const Topology topo(mesh);
  const Topology in_topo(input);
  const int n_in = input.num_vertices();
  std::vector<char> moved(mesh.points.size(), 0);
  // Pass 0 measures every input vertex; later passes only those that were farther than half
  // the threshold (snaps and the relaxation around them are local moves, so the others stay
  // well inside it; on the 557k-vertex bunny this saves two full rounds of queries).
  std::vector<double> dist(n_in, 0.0);
  std::vector<int> face(n_in, -1);
  std::vector<int> active;
  for (int v = 0; v < n_in; ++v)
  {
    if (in_topo.is_used(v))
    {
      active.push_back(v);
    }
  }
  for (int pass = 0; pass < options.passes; ++pass)
  {
    const ClosestPointQuery query(mesh);
    const int threads = std::max(1, options.threads);
    const int n_active = static_cast<int>(active.size());
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back([&, t] {
        for (int i = t; i < n_active; i += threads)
        {
          const int v = active[i];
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
      // Phase 0: full snaps of the candidates; phase 1: a partial move of the nearest one.
      for (int phase = 0; phase < 2 && !done; ++phase)
      {
      if (phase == 1 && !(options.partial_threshold > 0 && dist[p] > tau_partial))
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
        for (const int* f = topo.vertex_faces_begin(best); f != topo.vertex_faces_end(best); ++f)
        {
          const Face& t = mesh.faces[*f];
          before.push_back(triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
          before_n.push_back((mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]));
        }
        // Does `best` at x keep its triangles well shaped and unturned?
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
            if ((a < min_angle && a < before[k]) || turn < 0.1)
            {
              mesh.points[best] = old;
              return false;
            }
          }
          return true;
        };
        // A partial move leaves the vertex off the surface: its triangles may not run farther
        // from the input than the point is missed by now (or the partial threshold).
        const double ring_bound = std::max(tau_partial, 0.75 * dist[p]);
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
          ++pass_snaps;
          done = true;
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
            const bool ok = acceptable(old + mid * (target - old), partial_angle) && ring_close();
            (ok ? lo : hi) = mid;
          }
          mesh.points[best] = old;
          if (lo >= 0.25 && acceptable(old + lo * (target - old), partial_angle))
          {
            moved[best] = 1;
            ++pass_snaps;
            ++result.partial;
            done = true;
            break;
          }
          mesh.points[best] = old;
          break; // only the nearest candidate
        }
        mesh.points[best] = old;
      }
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

FarEdgeResult flip_far_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const FarEdgeOptions& options, std::vector<int>* face_data)
{
  FarEdgeResult result;
  if (options.threshold <= 0 || options.passes <= 0 || mesh.faces.empty())
  {
    return result;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    throw InvalidParameter("far-edge flips: face data must have one entry per face");
  }
  if (!(options.max_ratio > 0 && options.max_ratio <= 1))
  {
    throw InvalidParameter("far-edge flips: max_ratio must be in (0, 1]");
  }
  const double tau = options.threshold * bounding_box_diagonal(surface.surface().points);
  auto edge_error = [&](int a, int b) {
    double e = 0;
    for (double s : { 0.25, 0.5, 0.75 })
    {
      const Vec3 p = mesh.points[a] + s * (mesh.points[b] - mesh.points[a]);
      e = std::max(e, (surface.onto_surface(p).point - p).norm());
    }
    return e;
  };
  auto third = [&](int f, int a, int b) {
    for (int v : mesh.faces[f])
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  };
  const int budget = std::max(10, static_cast<int>(options.max_operation_fraction * mesh.faces.size()));
  for (int pass = 0; pass < options.passes; ++pass)
  {
    // Edge -> its two faces; valences and boundary flags.
    FlipAdjacency adjacency = flip_adjacency(mesh);
    auto& edge_faces = adjacency.edge_faces;
    std::vector<int>& valence = adjacency.valence;
    std::vector<char> on_boundary(mesh.points.size(), 0);
    std::vector<std::pair<double, std::uint64_t>> far;
    for (const auto& kv : edge_faces)
    {
      const int a = static_cast<int>(kv.first & 0xffffffffu), b = static_cast<int>(kv.first >> 32);
      if (kv.second[1] == -1)
      {
        on_boundary[a] = on_boundary[b] = 1;
      }
    }
    for (const auto& kv : edge_faces)
    {
      if (kv.second[1] < 0)
      {
        continue;
      }
      const int a = static_cast<int>(kv.first & 0xffffffffu), b = static_cast<int>(kv.first >> 32);
      const double e = edge_error(a, b);
      if (e > tau)
      {
        far.emplace_back(e, kv.first);
      }
    }
    std::sort(far.begin(), far.end(), [](const auto& x, const auto& y) {
      return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
    std::vector<char> touched(mesh.faces.size(), 0);
    int pass_flips = 0;
    for (const auto& cand : far)
    {
      if (result.flips + result.splits >= budget)
      {
        break;
      }
      auto it = edge_faces.find(cand.second);
      if (it == edge_faces.end() || it->second[1] < 0)
      {
        continue;
      }
      const int f = it->second[0], g = it->second[1];
      if (touched[f] || touched[g])
      {
        continue; // one flip per face and pass: the edge map stays simple
      }
      // Orient: f = (a, b, c) in its own order, g uses (b, a).
      int k = 0;
      const int lo = static_cast<int>(cand.second & 0xffffffffu);
      const int hi = static_cast<int>(cand.second >> 32);
      for (; k < 3; ++k)
      {
        const int x = mesh.faces[f][k], y = mesh.faces[f][(k + 1) % 3];
        if ((x == lo && y == hi) || (x == hi && y == lo))
        {
          break;
        }
      }
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3], c = mesh.faces[f][(k + 2) % 3];
      const int d = third(g, a, b);
      if (d < 0 || d == c)
      {
        continue;
      }
      // A new triangle (p, q, r) must face the surface's way.
      auto faces_surface = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
        const Vec3 n = (q - p).cross(r - p);
        const double len = n.norm();
        return len > 0 && n.dot(surface.onto_surface((p + q + r) / 3).normal) > 0.2 * len;
      };
      const Vec3 pa = mesh.points[a], pb = mesh.points[b], pc = mesh.points[c], pd = mesh.points[d];
      bool flip_ok = !edge_faces.count(edge_key(c, d)) && valence[a] > (on_boundary[a] ? 3 : 4) &&
        valence[b] > (on_boundary[b] ? 3 : 4) && edge_error(c, d) <= options.max_ratio * cand.first;
      if (flip_ok)
      {
        const double after = std::min(triangle_min_angle(pa, pd, pc), triangle_min_angle(pd, pb, pc));
        const Vec3 n_f = (pb - pa).cross(pc - pa), n_g = (pa - pb).cross(pd - pb);
        const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
        flip_ok = after >= options.min_angle && n1.dot(n_f + n_g) > 0 &&
          n2.dot(n_f + n_g) > 0 && faces_surface(pa, pd, pc) && faces_surface(pd, pb, pc);
      }
      if (!flip_ok)
      {
        if (!options.split)
        {
          continue;
        }
        // Split at the surface point nearest the middle: (a, b, c) -> (a, m, c), (m, b, c);
        // (b, a, d) -> (b, m, d), (m, a, d).
        const Vec3 pm = surface.onto_surface(0.5 * (pa + pb)).point;
        auto error = [&](const Vec3& p, const Vec3& q) {
          double e = 0;
          for (double t : { 0.25, 0.5, 0.75 })
          {
            const Vec3 x = p + t * (q - p);
            e = std::max(e, (surface.onto_surface(x).point - x).norm());
          }
          return e;
        };
        // No half may turn over against the triangle it is cut from (the middle moves onto
        // the surface, so the halves tilt, e.g. into a groove).
        const Vec3 n_f = (pb - pa).cross(pc - pa), n_g = (pa - pb).cross(pd - pb);
        auto keeps = [&](const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& n_old) {
          const Vec3 n = (q - p).cross(r - p);
          return n.dot(n_old) > 0.1 * n.norm() * n_old.norm();
        };
        const double split_min = std::min({ triangle_min_angle(pa, pm, pc), triangle_min_angle(pm, pb, pc),
          triangle_min_angle(pb, pm, pd), triangle_min_angle(pm, pa, pd) });
        if (split_min < options.min_angle ||
          std::max(error(pa, pm), error(pm, pb)) * options.split_gain > cand.first ||
          !keeps(pa, pm, pc, n_f) || !keeps(pm, pb, pc, n_f) || !keeps(pb, pm, pd, n_g) ||
          !keeps(pm, pa, pd, n_g))
        {
          continue;
        }
        const int m = static_cast<int>(mesh.points.size());
        mesh.points.push_back(pm);
        valence.push_back(4);
        on_boundary.push_back(0);
        ++valence[c];
        ++valence[d];
        edge_faces.erase(it);
        mesh.faces[f] = { a, m, c };
        mesh.faces[g] = { b, m, d };
        mesh.faces.push_back({ m, b, c });
        mesh.faces.push_back({ m, a, d });
        if (face_data)
        {
          face_data->push_back((*face_data)[f]);
          face_data->push_back((*face_data)[g]);
        }
        touched[f] = touched[g] = 1;
        touched.push_back(1);
        touched.push_back(1);
        ++result.splits;
        ++pass_flips;
        continue;
      }
      edge_faces.erase(it);
      edge_faces.emplace(edge_key(c, d), std::array<int, 2>{ f, g });
      for (auto& x : edge_faces[edge_key(b, c)])
      {
        x = x == f ? g : x;
      }
      for (auto& x : edge_faces[edge_key(a, d)])
      {
        x = x == g ? f : x;
      }
      mesh.faces[f] = { a, d, c };
      mesh.faces[g] = { d, b, c };
      --valence[a];
      --valence[b];
      ++valence[c];
      ++valence[d];
      touched[f] = touched[g] = 1;
      ++result.flips;
      ++pass_flips;
    }
    if (pass_flips == 0)
    {
      break;
    }
  }
  return result;
}

int split_far_boundary_edges(TriMesh& mesh, const SurfaceProjector& surface, double threshold,
  double min_angle, int passes, std::vector<int>* face_data)
{
  if (threshold <= 0 || passes <= 0 || mesh.faces.empty() || !surface.has_boundary())
  {
    return 0;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  const TriMesh& input = surface.surface();
  const double tau = threshold * bounding_box_diagonal(input.points);
  // The input's boundary loops, and for each loop vertex its loop and position in it.
  const std::vector<std::vector<int>> loops = Topology(input).boundary_loops();
  std::vector<std::pair<int, int>> where(input.points.size(), { -1, -1 });
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    for (std::size_t i = 0; i < loops[l].size(); ++i)
    {
      where[loops[l][i]] = { static_cast<int>(l), static_cast<int>(i) };
    }
  }
  // The loop vertex nearest the input boundary point closest to p; the first in loop order on
  // a tie (coincident copies of a split vertex lie on different loops). A linear scan: it runs
  // only for the few boundary edges farther than tau from the input boundary.
  const auto nearest_loop_vertex = [&](const Vec3& p)
  {
    const Vec3 q = surface.onto_boundary(p);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& loop : loops)
    {
      for (int v : loop)
      {
        const double d = (input.points[v] - q).squaredNorm();
        if (d < best_d)
        {
          best_d = d;
          best = v;
        }
      }
    }
    return best;
  };
  const auto segment_distance = [](const Vec3& p, const Vec3& a, const Vec3& b)
  {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    return (a + t * ab - p).norm();
  };
  int splits = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    const Topology topo(mesh);
    const int faces_before = mesh.num_faces();
    std::vector<char> drop(faces_before, 0), dropped(mesh.points.size(), 0);
    int done = 0;
    for (int f = 0; f < faces_before; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!topo.is_boundary_edge(topo.face_edge(f, k)) || dropped[mesh.faces[f][0]] ||
          dropped[mesh.faces[f][1]] || dropped[mesh.faces[f][2]])
        {
          continue;
        }
        const Face t = mesh.faces[f];
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        const Vec3 pa = mesh.points[a], pb = mesh.points[b], pc = mesh.points[c];
        const Vec3 mid = 0.5 * (pa + pb);
        if ((surface.onto_boundary(mid) - mid).norm() <= tau)
        {
          continue;
        }
        // The input boundary between the ends' nearest loop vertices, the shorter way round:
        // its vertex farthest from the edge is where the edge cuts across the hole.
        const int ia = nearest_loop_vertex(pa), ib = nearest_loop_vertex(pb);
        if (ia < 0 || ib < 0 || ia == ib || where[ia].first != where[ib].first)
        {
          continue;
        }
        const std::vector<int>& loop = loops[where[ia].first];
        const int n = static_cast<int>(loop.size());
        const int forward = (where[ib].second - where[ia].second + n) % n;
        const int step = forward <= n - forward ? 1 : n - 1;
        const int count = std::min(forward, n - forward);
        int far = -1;
        double far_d = tau;
        for (int i = 1, j = (where[ia].second + step) % n; i < count; ++i, j = (j + step) % n)
        {
          const double d = segment_distance(input.points[loop[j]], pa, pb);
          if (d > far_d)
          {
            far_d = d;
            far = loop[j];
          }
        }
        if (far < 0)
        {
          continue;
        }
        const Vec3 m = input.points[far];
        if ((m - pc).norm() <= 1e-3 * tau)
        {
          // The apex already lies on that boundary point: the triangle covers part of the hole
          // and goes (the apex joins the boundary: one face and one edge fewer, Euler
          // characteristic and loops kept), unless the apex is on the boundary already.
          if (!topo.is_boundary_vertex(c) && !dropped[c])
          {
            drop[f] = 1;
            dropped[a] = dropped[b] = dropped[c] = 1;
            ++done;
            break;
          }
          continue;
        }
        if (triangle_min_angle(pa, m, pc) < min_angle || triangle_min_angle(m, pb, pc) < min_angle)
        {
          continue;
        }
        // Both halves face the way the triangle did.
        const Vec3 n0 = (pb - pa).cross(pc - pa);
        if ((m - pa).cross(pc - pa).dot(n0) <= 0 || (pb - m).cross(pc - m).dot(n0) <= 0)
        {
          continue;
        }
        const int v = mesh.num_vertices();
        mesh.points.push_back(m);
        mesh.faces[f] = { a, v, c };
        mesh.faces.push_back({ v, b, c });
        if (face_data)
        {
          face_data->push_back((*face_data)[f]);
        }
        ++done;
        break; // one edge per face and pass
      }
    }
    remove_faces(mesh, drop, face_data);
    splits += done;
    if (done == 0)
    {
      break;
    }
  }
  return splits;
}

} // namespace srmesh
