#include "stitch/relax.h"

#include "mesh/topology.h"
#include "quality/quality.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <cmath>

namespace srmesh
{

std::uint64_t edge_key(int a, int b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// The two vertices joined to each boundary vertex by boundary edges (-1 where there are none;
// a vertex with more than two boundary edges keeps the last two seen).
std::vector<std::array<int, 2>> boundary_neighbors(const Topology& topo)
{
  std::vector<std::array<int, 2>> bnb(topo.num_vertices(), { -1, -1 });
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    if (!topo.is_boundary_edge(e))
    {
      continue;
    }
    const auto& ev = topo.edge_vertices(e);
    for (int s = 0; s < 2; ++s)
    {
      auto& slot = bnb[ev[s]];
      (slot[0] < 0 ? slot[0] : slot[1]) = ev[1 - s];
    }
  }
  return bnb;
}

FlipAdjacency flip_adjacency(const TriMesh& mesh)
{
  FlipAdjacency r;
  r.edge_faces.reserve(3 * mesh.faces.size());
  r.valence.assign(mesh.points.size(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      auto it = r.edge_faces.find(edge_key(a, b));
      if (it == r.edge_faces.end())
      {
        r.edge_faces.emplace(edge_key(a, b), std::array<int, 2>{ f, -1 });
        ++r.valence[a];
        ++r.valence[b];
      }
      else
      {
        it->second[1] = it->second[1] < 0 ? f : -2;
      }
    }
  }
  return r;
}

SurfaceProjector::SurfaceProjector(const TriMesh& surface)
  : surface_(&surface)
  , surface_query_(surface)
{
  face_normals_.resize(surface.faces.size());
  for (std::size_t f = 0; f < surface.faces.size(); ++f)
  {
    const Face& t = surface.faces[f];
    const Vec3 n = (surface.points[t[1]] - surface.points[t[0]])
                     .cross(surface.points[t[2]] - surface.points[t[0]]);
    const double len = n.norm();
    face_normals_[f] = len > 0 ? Vec3(n / len) : Vec3::UnitZ();
  }
  const Topology topo(surface);
  boundary_edges_.points = surface.points;
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    if (topo.is_boundary_edge(e))
    {
      const auto& ev = topo.edge_vertices(e);
      boundary_edges_.faces.push_back({ ev[0], ev[1], ev[1] });
    }
  }
  if (!boundary_edges_.faces.empty())
  {
    boundary_query_ = std::make_unique<ClosestPointQuery>(boundary_edges_);
  }
}

SurfaceProjector::~SurfaceProjector() = default;

SurfaceProjector::Projection SurfaceProjector::onto_surface(const Vec3& p) const
{
  const ClosestPointQuery::Hit hit = surface_query_.closest(p);
  Projection r;
  r.point = hit.point;
  r.face = hit.face;
  r.normal = face_normals_[hit.face];
  return r;
}

Vec3 SurfaceProjector::onto_boundary(const Vec3& p, bool* ok) const
{
  if (!boundary_query_)
  {
    if (ok)
    {
      *ok = false;
    }
    return p;
  }
  if (ok)
  {
    *ok = true;
  }
  return boundary_query_->closest(p).point;
}

namespace
{
Vec3 face_normal(const TriMesh& m, const Face& f)
{
  return (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
}
} // namespace

RelaxResult relax_on_surface(TriMesh& mesh, const SurfaceProjector& surface,
  const RelaxOptions& options)
{
  if (options.iterations < 0)
  {
    throw InvalidParameter("relaxation iterations must be >= 0");
  }
  if (!(options.step > 0 && options.step <= 1))
  {
    throw InvalidParameter("relaxation step must be in (0, 1]");
  }
  RelaxResult result;
  if (options.iterations == 0 || mesh.faces.empty())
  {
    return result;
  }
  const Topology topo(mesh);
  const int nv = mesh.num_vertices();
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  // The normal where each vertex was last projected: its next sweep starts from there instead
  // of projecting the same point again (valid while the vertex has not been moved elsewhere).
  std::vector<Vec3> foot(nv), foot_normal(nv);
  std::vector<char> has_foot(nv, 0);
  for (int it = 0; it < options.iterations; ++it)
  {
    for (int v = 0; v < nv; ++v)
    {
      if (!topo.is_used(v) || (!options.fixed.empty() && options.fixed[v]))
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      Vec3 moved, moved_normal = Vec3::Zero();
      if (topo.is_boundary_vertex(v))
      {
        if (bnb[v][0] < 0 || bnb[v][1] < 0 || !surface.has_boundary())
        {
          continue; // non-manifold boundary vertex, or the input is closed: keep it
        }
        const Vec3 target = 0.5 * (mesh.points[bnb[v][0]] + mesh.points[bnb[v][1]]);
        moved = surface.onto_boundary(old + options.step * (target - old));
      }
      else
      {
        Vec3 target = Vec3::Zero();
        int n = 0;
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          target += mesh.points[*w];
          ++n;
        }
        target /= std::max(1, n);
        const Vec3 here_normal = has_foot[v] && foot[v] == old
          ? foot_normal[v] : surface.onto_surface(old).normal;
        Vec3 d = target - old;
        d -= d.dot(here_normal) * here_normal;
        const SurfaceProjector::Projection to = surface.onto_surface(old + options.step * d);
        moved = to.point;
        moved_normal = to.normal;
      }
      // Never turn a triangle against the surface: a move is kept when every incident
      // triangle either faces the surface's way (cosine above 0.2) afterwards or faces it
      // no worse than before, so folded or sliver triangles can still be repaired.
      const Vec3 n_surface = topo.is_boundary_vertex(v) ? Vec3::Zero() : moved_normal;
      std::vector<double> before;
      auto facing = [&](int f) {
        const Vec3 n = face_normal(mesh, mesh.faces[f]);
        const double len = n.norm();
        return len > 0 ? n.dot(n_surface) / len : -1.0;
      };
      std::vector<Vec3> before_n;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        before.push_back(facing(*f));
        before_n.push_back(face_normal(mesh, mesh.faces[*f]));
      }
      mesh.points[v] = moved;
      bool ok = true;
      int k = 0;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
      {
        if (topo.is_boundary_vertex(v))
        {
          // Boundary vertices slide along the boundary: keep the triangle's own orientation.
          const Vec3 after = face_normal(mesh, mesh.faces[*f]);
          if (after.dot(before_n[k]) <= 0.25 * before_n[k].norm() * after.norm())
          {
            ok = false;
            break;
          }
          continue;
        }
        const double after = facing(*f);
        if (after < 0.2 && after < before[k])
        {
          ok = false;
          break;
        }
      }
      if (!ok)
      {
        mesh.points[v] = old;
        ++result.moves_rejected;
      }
      else if (!topo.is_boundary_vertex(v))
      {
        foot[v] = moved;
        foot_normal[v] = moved_normal;
        has_foot[v] = 1;
      }
    }
    report_progress(options.progress, double(it + 1) / options.iterations);
  }
  return result;
}


int optimize_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  double max_min_angle, int passes)
{
  const Topology topo(mesh);
  const int nv = mesh.num_vertices();
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  int moved_total = 0;
  auto tri_min = [&](int f) {
    const Face& t = mesh.faces[f];
    return triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  };
  // Smallest angle of v's triangles, or -1 when one of them faces against `n`.
  auto ring_quality = [&](int v, const Vec3& n) {
    double q = 180.0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
    {
      const Face& t = mesh.faces[*f];
      const Vec3 fn = (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
      const double len = fn.norm();
      if (!(len > 0) || fn.dot(n) / len < 0.2)
      {
        return -1.0;
      }
      q = std::min(q, tri_min(*f));
    }
    return q;
  };
  for (int pass = 0; pass < passes; ++pass)
  {
    std::vector<char> bad(nv, 0);
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      if (tri_min(f) < max_min_angle)
      {
        for (int v : mesh.faces[f])
        {
          bad[v] = 1;
        }
      }
    }
    int moved = 0;
    for (int v = 0; v < nv; ++v)
    {
      if (!bad[v] || !topo.is_used(v))
      {
        continue;
      }
      const bool boundary = topo.is_boundary_vertex(v);
      if (boundary && (bnb[v][0] < 0 || bnb[v][1] < 0 || !surface.has_boundary()))
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      const Vec3 n = surface.onto_surface(old).normal;
      // Target: the centroid of the neighbours, or for a boundary vertex the midpoint of its
      // two boundary neighbours (it slides along the boundary).
      Vec3 c = Vec3::Zero();
      if (boundary)
      {
        c = 0.5 * (mesh.points[bnb[v][0]] + mesh.points[bnb[v][1]]);
      }
      else
      {
        int k = 0;
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w, ++k)
        {
          c += mesh.points[*w];
        }
        c /= std::max(1, k);
      }
      double best_q = ring_quality(v, n);
      // When a triangle of the ring faces against n (best_q = -1), any position that turns it
      // back would win: it still may not make a sliver the ring does not have.
      double floor_q = -1.0;
      if (best_q < 0)
      {
        double plain = 180.0;
        for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
        {
          plain = std::min(plain, tri_min(*f));
        }
        floor_q = std::min(plain, 10.0);
      }
      Vec3 best = old;
      for (double t : { 0.25, 0.5, 0.75, 1.0, 1.25 })
      {
        const Vec3 x = old + t * (c - old);
        mesh.points[v] = boundary ? surface.onto_boundary(x) : surface.onto_surface(x).point;
        const double q = ring_quality(v, n);
        if (q > best_q + 1e-6 && q >= floor_q)
        {
          best_q = q;
          best = mesh.points[v];
        }
      }
      mesh.points[v] = best;
      if (best != old)
      {
        ++moved;
      }
    }
    moved_total += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return moved_total;
}

int flip_bad_edges(TriMesh& mesh, const FlipOptions& options)
{
  const int nf = mesh.num_faces();
  // Edge -> faces (two for interior edges), and vertex valences, kept up to date.
  FlipAdjacency adjacency = flip_adjacency(mesh);
  auto& edge_faces = adjacency.edge_faces;
  std::vector<int>& valence = adjacency.valence;
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (const auto& kv : edge_faces)
  {
    if (kv.second[1] == -1)
    {
      on_boundary[kv.first & 0xffffffffu] = 1;
      on_boundary[kv.first >> 32] = 1;
    }
  }
  // A vertex may give up an edge while it keeps valence 4 inside, 3 on the boundary.
  auto can_lose = [&](int v) { return valence[v] > (on_boundary[v] ? 3 : 4); };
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
  auto replace_face = [&](int f, int a, int b, int from, int to) {
    auto& slot = edge_faces[edge_key(a, b)];
    for (int& x : slot)
    {
      if (x == from)
      {
        x = to;
      }
    }
    (void)f;
  };
  int flips = 0;
  for (int pass = 0; pass < options.passes; ++pass)
  {
    int pass_flips = 0;
    // Bad triangles, worst first (the flip budget goes to the worst).
    std::vector<std::pair<double, int>> order;
    for (int f = 0; f < nf; ++f)
    {
      const Face& t = mesh.faces[f];
      const double a = triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
      if (a < options.max_min_angle)
      {
        order.emplace_back(a, f);
      }
    }
    std::sort(order.begin(), order.end());
    for (const auto& entry : order)
    {
      if (options.max_flips >= 0 && flips + pass_flips >= options.max_flips)
      {
        break;
      }
      const int f = entry.second;
      const Face t = mesh.faces[f];
      const Vec3 &p0 = mesh.points[t[0]], &p1 = mesh.points[t[1]], &p2 = mesh.points[t[2]];
      if (triangle_min_angle(p0, p1, p2) >= options.max_min_angle)
      {
        continue;
      }
      // The edge opposite the largest angle is the longest edge.
      const double l[3] = { (p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm() };
      const int k = static_cast<int>(std::max_element(l, l + 3) - l);
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      auto it = edge_faces.find(edge_key(a, b));
      if (it == edge_faces.end() || it->second[1] < 0)
      {
        continue; // boundary or non-manifold edge
      }
      const int g = it->second[0] == f ? it->second[1] : it->second[0];
      const int d = third(g, a, b);
      if (d < 0 || d == c || edge_faces.count(edge_key(c, d)) || !can_lose(a) || !can_lose(b))
      {
        continue;
      }
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c], &pd = mesh.points[d];
      const double before = std::min(triangle_min_angle(pa, pb, pc), triangle_min_angle(pb, pa, pd));
      const double after = std::min(triangle_min_angle(pa, pd, pc), triangle_min_angle(pd, pb, pc));
      double needed = options.min_gain;
      if (options.valence_penalty > 0)
      {
        auto dev = [&](int v, int val) { return std::abs(val - (on_boundary[v] ? 4 : 6)); };
        const int delta = dev(a, valence[a] - 1) + dev(b, valence[b] - 1) + dev(c, valence[c] + 1) +
          dev(d, valence[d] + 1) - dev(a, valence[a]) - dev(b, valence[b]) - dev(c, valence[c]) -
          dev(d, valence[d]);
        needed += options.valence_penalty * std::max(0, delta);
      }
      if (after < before + needed)
      {
        continue;
      }
      if (options.surface)
      {
        auto error = [&](const Vec3& p, const Vec3& q) {
          double e = 0;
          for (double s : { 0.25, 0.5, 0.75 })
          {
            const Vec3 x = p + s * (q - p);
            e = std::max(e, (options.surface->onto_surface(x).point - x).norm());
          }
          return e;
        };
        const double e_new = error(pc, pd);
        if (e_new > options.max_error && e_new > error(pa, pb))
        {
          continue;
        }
      }
      // No fold: the new triangles face the way the old pair did.
      const Vec3 n_old = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
      const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
      if (n1.dot(n_old) <= 0 || n2.dot(n_old) <= 0 || n1.dot(n2) <= 0)
      {
        continue;
      }
      // f = (a, b, c) -> (a, d, c); g = (b, a, d) -> (d, b, c).
      edge_faces.erase(edge_key(a, b));
      edge_faces.emplace(edge_key(c, d), std::array<int, 2>{ f, g });
      replace_face(f, b, c, f, g);
      replace_face(g, a, d, g, f);
      mesh.faces[f] = { a, d, c };
      mesh.faces[g] = { d, b, c };
      --valence[a];
      --valence[b];
      ++valence[c];
      ++valence[d];
      ++pass_flips;
    }
    flips += pass_flips;
    if (pass_flips == 0)
    {
      break;
    }
  }
  return flips;
}

namespace
{
RepairResult repair_rounds(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options);
} // namespace

RepairResult repair_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options)
{
  RepairResult result = repair_rounds(mesh, surface, options);
  if (result.min_angle_after < options.floor_angle && options.floor_angle > 0)
  {
    // Last resort for the few triangles still under the floor: snapped vertices may move,
    // flips ignore valences and the edge error, towards a lower target.
    RepairOptions last = options;
    last.fixed.clear();
    last.valence_penalty = 0;
    last.max_edge_error = 0;
    last.target_angle = std::min(options.target_angle, options.floor_angle + 5.0);
    last.crease_angle = 0;
    const RepairResult r = repair_rounds(mesh, surface, last);
    result.moves += r.moves;
    result.flips += r.flips;
    result.floor_rounds_used = true;
    double worst = 180.0;
    result.bad_after = 0;
    for (const Face& t : mesh.faces)
    {
      const double a = triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
      worst = std::min(worst, a);
      result.bad_after += a < options.target_angle ? 1 : 0;
    }
    result.min_angle_after = worst;
  }
  return result;
}

namespace
{
RepairResult repair_rounds(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options)
{
  if (!(options.target_angle > 0 && options.target_angle < 60))
  {
    throw InvalidParameter("repair target angle must be in (0, 60) degrees");
  }
  if (options.rounds < 0)
  {
    throw InvalidParameter("repair rounds must be >= 0");
  }
  if (!options.fixed.empty() && options.fixed.size() != mesh.points.size())
  {
    throw InvalidParameter("repair: `fixed` must be empty or have one entry per vertex");
  }
  RepairResult result;
  const double T = options.target_angle;
  auto tri_min = [&](const Face& t) {
    return triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  };
  auto count_bad = [&](double& worst) {
    int n = 0;
    worst = 180.0;
    for (const Face& t : mesh.faces)
    {
      const double a = tri_min(t);
      worst = std::min(worst, a);
      n += a < T ? 1 : 0;
    }
    return n;
  };
  result.bad_before = count_bad(result.min_angle_before);
  result.bad_after = result.bad_before;
  result.min_angle_after = result.min_angle_before;
  const int nv = mesh.num_vertices();
  const int flip_budget = std::max(10, static_cast<int>(options.max_flip_fraction * nv));
  for (int round = 0; round < options.rounds && result.bad_after > 0; ++round)
  {
    const Topology topo(mesh);
    const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
    std::vector<char> bad(nv, 0);
    for (const Face& t : mesh.faces)
    {
      if (tri_min(t) < T)
      {
        for (int v : t)
        {
          bad[v] = 1;
        }
      }
    }
    int round_moves = 0;
    std::vector<Vec3> old_n;
    std::vector<double> old_facing;
    for (int v = 0; v < nv; ++v)
    {
      const bool pinned = !options.fixed.empty() && options.fixed[v];
      if (!bad[v] || !topo.is_used(v) || (pinned && !(options.fixed_radius > 0)))
      {
        continue;
      }
      const bool boundary = topo.is_boundary_vertex(v);
      if (boundary && (bnb[v][0] < 0 || bnb[v][1] < 0 || !surface.has_boundary()))
      {
        continue;
      }
      if (pinned && boundary)
      {
        continue;
      }
      const Vec3 start = mesh.points[v];
      const Vec3 n_surf = surface.onto_surface(start).normal;
      if (options.crease_angle > 0)
      {
        // Vertices on a sharp crease (CAD edges) stay: the tangent plane is not defined there
        // and a move off the crease costs more error than the angle gains.
        const double cos_crease = std::cos(options.crease_angle * M_PI / 180.0);
        bool crease = false;
        for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v) && !crease; ++f)
        {
          const Vec3 nf = face_normal(mesh, mesh.faces[*f]);
          for (const int* g = f + 1; g != topo.vertex_faces_end(v); ++g)
          {
            const Vec3 ng = face_normal(mesh, mesh.faces[*g]);
            const double len = nf.norm() * ng.norm();
            if (len > 0 && nf.dot(ng) < cos_crease * len)
            {
              crease = true;
              break;
            }
          }
        }
        if (crease)
        {
          continue;
        }
      }
      old_n.clear();
      old_facing.clear();
      double mean_edge = 0;
      for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
      {
        mean_edge += (mesh.points[*w] - start).norm();
      }
      mean_edge /= std::max(1, topo.valence(v));
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        const Vec3 n = face_normal(mesh, mesh.faces[*f]);
        const double len = n.norm();
        old_n.push_back(n);
        old_facing.push_back(len > 0 ? n.dot(n_surf) / len : -1.0);
      }
      // Score of v's ring: (smallest angle, sum of squared deficits); `ok` false on a fold.
      auto score = [&](double& worst, double& energy) {
        worst = 180.0;
        energy = 0.0;
        int k = 0;
        for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
        {
          const Vec3 n = face_normal(mesh, mesh.faces[*f]);
          const double nl = n.norm();
          if (!(nl > 1e-12 * mean_edge * mean_edge))
          {
            return false; // zero area
          }
          // No large turn of a triangle (one of zero area before has no direction to keep).
          const double len = nl * old_n[k].norm();
          if (old_n[k].norm() > 1e-12 * mean_edge * mean_edge && n.dot(old_n[k]) < 0.3 * len)
          {
            return false;
          }
          const double facing = n.dot(n_surf) / nl;
          if (facing < 0.2 && facing < old_facing[k] - 1e-9)
          {
            return false;
          }
          const double a = tri_min(mesh.faces[*f]);
          worst = std::min(worst, a);
          // Squared deficit under the target, plus a small pull of every triangle towards
          // equilateral so good triangles are not spent on the bad ones.
          energy += (a < T ? (T - a) * (T - a) : 0.0) + 0.02 * (60.0 - a);
        }
        return true;
      };
      double best_worst, best_energy;
      if (!score(best_worst, best_energy))
      {
        best_worst = -1.0; // already folded: any unfolding position is better
        best_energy = 1e300;
      }
      // Search directions: 8 in the tangent plane, or both ways along the boundary.
      std::vector<Vec3> dirs;
      if (boundary)
      {
        for (int s = 0; s < 2; ++s)
        {
          const Vec3 d = mesh.points[bnb[v][s]] - start;
          if (d.norm() > 0)
          {
            dirs.push_back(d.normalized());
          }
        }
      }
      else
      {
        const Vec3 e1 = n_surf.unitOrthogonal();
        const Vec3 e2 = n_surf.cross(e1);
        for (int k = 0; k < 8; ++k)
        {
          const double phi = k * M_PI / 4;
          dirs.push_back(std::cos(phi) * e1 + std::sin(phi) * e2);
        }
      }
      Vec3 best = start;
      double h = (pinned ? std::min(0.25, 0.5 * options.fixed_radius) : 0.25) * mean_edge;
      for (int it = 0; it < 16 && h > 0.01 * mean_edge; ++it)
      {
        Vec3 cand_best = best;
        bool improved = false;
        for (const Vec3& d : dirs)
        {
          const Vec3 x = best + h * d;
          if (pinned)
          {
            // A fixed vertex (on a snapped point, off the surface) may only shift a little in
            // the tangent plane, without projection.
            if ((x - start).norm() > options.fixed_radius * mean_edge)
            {
              continue;
            }
            mesh.points[v] = x;
          }
          else
          {
            mesh.points[v] = boundary ? surface.onto_boundary(x) : surface.onto_surface(x).point;
          }
          double w, e;
          if (!score(w, e))
          {
            continue;
          }
          const bool better = (w > best_worst + 1e-6 && e <= best_energy + 1e-9) ||
            (w >= std::min(best_worst, T) - 1e-9 && e < best_energy - 1e-6);
          if (better)
          {
            best_worst = w;
            best_energy = e;
            cand_best = mesh.points[v];
            improved = true;
          }
        }
        if (improved)
        {
          best = cand_best;
        }
        else
        {
          h *= 0.5;
        }
      }
      mesh.points[v] = best;
      if (best != start)
      {
        ++round_moves;
      }
    }
    result.moves += round_moves;
    int round_flips = 0;
    if (options.flips)
    {
      FlipOptions fo;
      fo.max_min_angle = T;
      fo.min_gain = options.flip_gain;
      fo.valence_penalty = options.valence_penalty;
      fo.passes = 1;
      fo.max_flips = std::max(0, flip_budget - result.flips);
      if (options.max_edge_error > 0)
      {
        fo.surface = &surface;
        fo.max_error = options.max_edge_error * bounding_box_diagonal(surface.surface().points);
      }
      round_flips = flip_bad_edges(mesh, fo);
      result.flips += round_flips;
    }
    result.bad_after = count_bad(result.min_angle_after);
    if (round_moves == 0 && round_flips == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace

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

int absorb_boundary_apexes(TriMesh& mesh, const SurfaceProjector& surface,
  double min_apex_angle, std::vector<int>* face_data)
{
  if (!surface.has_boundary() || mesh.faces.empty())
  {
    return 0;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  const double cos_limit = std::cos(min_apex_angle * 3.14159265358979323846 / 180.0);
  int dropped_total = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
    const Topology topo(mesh);
    std::vector<char> touched(mesh.points.size(), 0);
    std::vector<char> drop(mesh.faces.size(), 0);
    int dropped = 0;
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      const Face& t = mesh.faces[f];
      // An ear: a boundary vertex x with this face only, almost on the segment between its two
      // neighbours, whose edge is interior. The face goes, and x with it.
      for (int k = 0; k < 3 && !drop[f]; ++k)
      {
        const int x = t[k], b = t[(k + 1) % 3], a = t[(k + 2) % 3];
        if (topo.vertex_face_count(x) != 1 || touched[a] || touched[b] || touched[x] ||
          topo.is_boundary_edge(topo.face_edge(f, (k + 1) % 3)))
        {
          continue;
        }
        const Vec3 u = (mesh.points[a] - mesh.points[x]).normalized();
        const Vec3 w = (mesh.points[b] - mesh.points[x]).normalized();
        if (u.dot(w) <= cos_limit)
        {
          drop[f] = 1;
          touched[a] = touched[b] = touched[x] = 1;
          ++dropped;
        }
      }
      for (int k = 0; k < 3 && !drop[f]; ++k)
      {
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        const int e = topo.face_edge(f, k);
        if (!topo.is_boundary_edge(e) || topo.is_boundary_vertex(c) ||
          topo.vertex_face_count(c) < 4 || touched[a] || touched[b] || touched[c])
        {
          continue;
        }
        const Vec3 u = (mesh.points[a] - mesh.points[c]).normalized();
        const Vec3 w = (mesh.points[b] - mesh.points[c]).normalized();
        if (u.dot(w) > cos_limit)
        {
          continue;
        }
        bool ok = false;
        const Vec3 p = surface.onto_boundary(mesh.points[c], &ok);
        if (!ok)
        {
          continue;
        }
        drop[f] = 1;
        touched[a] = touched[b] = touched[c] = 1;
        mesh.points[c] = p;
        ++dropped;
        break;
      }
    }
    if (dropped == 0)
    {
      break;
    }
    remove_faces(mesh, drop, face_data);
    dropped_total += dropped;
  }
  if (dropped_total > 0)
  {
    // Ears leave their tip unused: renumber.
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
  return dropped_total;
}

} // namespace srmesh
