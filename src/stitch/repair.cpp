#include "stitch/repair.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/flips.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

namespace
{
// Whether v lies on a sharp crease: two of its triangles' normals more than `crease_angle`
// degrees apart. The tangent plane is not defined there and a move off the crease costs more
// error than the angle gains.
bool on_crease(const TriMesh& mesh, const Topology& topo, int v, double crease_angle)
{
  const double cos_crease = std::cos(crease_angle * M_PI / 180.0);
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
  return crease;
}

// The pattern search of one vertex of a bad triangle (see repair_bad_triangles): moves v to
// the best position found and returns whether it moved.
bool search_position(TriMesh& mesh, const Topology& topo,
  const std::vector<std::array<int, 2>>& bnb, const SurfaceProjector& surface,
  const RepairOptions& options, int v, bool pinned, const Vec3& n_surf)
{
  const double T = options.target_angle;
  const bool boundary = topo.is_boundary_vertex(v);
  const Vec3 start = mesh.points[v];
  auto tri_min = [&](const Face& t) {
    return triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  };
  std::vector<Vec3> old_n;
  std::vector<double> old_facing;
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
  return best != start;
}

// One pass of valence-aware flips of the triangles under the target, at most `budget` flips.
int repair_flips(TriMesh& mesh, const SurfaceProjector& surface, const RepairOptions& options,
  int budget)
{
  const double T = options.target_angle;
  FlipOptions fo;
  fo.max_min_angle = T;
  fo.min_gain = options.flip_gain;
  fo.valence_penalty = options.valence_penalty;
  fo.passes = 1;
  fo.max_flips = std::max(0, budget);
  if (options.max_edge_error > 0)
  {
    fo.surface = &surface;
    fo.max_error = options.max_edge_error * bounding_box_diagonal(surface.surface().points);
  }
  return flip_bad_edges(mesh, fo);
}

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
    const std::vector<char> bad = vertices_of_bad_triangles(mesh, T);
    int round_moves = 0;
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
      const Vec3 n_surf = surface.onto_surface(mesh.points[v]).normal;
      if (options.crease_angle > 0 && on_crease(mesh, topo, v, options.crease_angle))
      {
        continue;
      }
      round_moves += search_position(mesh, topo, bnb, surface, options, v, pinned, n_surf) ? 1 : 0;
    }
    result.moves += round_moves;
    const int round_flips =
      options.flips ? repair_flips(mesh, surface, options, flip_budget - result.flips) : 0;
    result.flips += round_flips;
    result.bad_after = count_bad(result.min_angle_after);
    if (round_moves == 0 && round_flips == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace

namespace
{

// The rounds, then the last-resort rounds for the triangles still under the floor.
RepairResult repair_with_floor(TriMesh& mesh, const SurfaceProjector& surface,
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

} // namespace

RepairResult repair_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options)
{
  const TriMesh before = mesh;
  RepairResult result = repair_with_floor(mesh, surface, options);
  // Where most triangles are bad the pattern search spends good triangles on the worst ones: a
  // repair that leaves more triangles under the target and no better smallest angle is undone.
  if (result.bad_after > result.bad_before && result.min_angle_after <= result.min_angle_before)
  {
    const int bad = result.bad_before;
    const double worst = result.min_angle_before;
    mesh = before;
    result = RepairResult();
    result.bad_before = result.bad_after = bad;
    result.min_angle_before = result.min_angle_after = worst;
    result.undone = true;
  }
  return result;
}

// A triangle of (near) zero area (e.g. an interior vertex projected onto a straight stretch of
// the input boundary between two boundary vertices) gets an interior vertex moved to the
// centroid of its neighbours.
int fix_degenerate_triangles(TriMesh& mesh, const SurfaceProjector* surface)
{
  const double diag = bounding_box_diagonal(mesh.points);
  const double tiny = 1e-10 * diag * diag;
  const Topology topo(mesh);
  int moved = 0;
  for (int pass = 0; pass < 3; ++pass)
  {
    bool any = false;
    for (const Face& f : mesh.faces)
    {
      const Vec3 n = (mesh.points[f[1]] - mesh.points[f[0]]).cross(mesh.points[f[2]] - mesh.points[f[0]]);
      if (n.norm() > tiny)
      {
        continue;
      }
      any = true;
      for (int v : f)
      {
        if (topo.is_boundary_vertex(v))
        {
          continue;
        }
        Vec3 c = Vec3::Zero();
        for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w)
        {
          c += mesh.points[*w];
        }
        c /= std::max(1, topo.valence(v));
        mesh.points[v] = c;
        if (surface)
        {
          // Back onto the surface when that leaves every triangle of v a non-zero area (an
          // unprojected centroid can be far off a strongly curved surface).
          const Vec3 on = surface->onto_surface(c).point;
          mesh.points[v] = on;
          for (const int* g = topo.vertex_faces_begin(v); g != topo.vertex_faces_end(v); ++g)
          {
            const Face& t = mesh.faces[*g];
            if ((mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]).norm() <= tiny)
            {
              mesh.points[v] = c;
              break;
            }
          }
        }
        ++moved;
        break;
      }
    }
    if (!any)
    {
      break;
    }
  }
  return moved;
}

} // namespace srmesh
