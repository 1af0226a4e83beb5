#include "stitch/relaxation.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>

namespace srmesh
{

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
  // The facing and normal of each incident triangle before a move (reused: no allocation per
  // move).
  std::vector<double> before;
  std::vector<Vec3> before_n;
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
      if (options.accept && !options.accept(v, moved))
      {
        ++result.moves_rejected;
        continue;
      }
      // Never turn a triangle against the surface: a move is kept when every incident
      // triangle either faces the surface's way (cosine above 0.2) afterwards or faces it
      // no worse than before, so folded or sliver triangles can still be repaired.
      const Vec3 n_surface = topo.is_boundary_vertex(v) ? Vec3::Zero() : moved_normal;
      auto facing = [&](int f) {
        const Vec3 n = face_normal(mesh, mesh.faces[f]);
        const double len = n.norm();
        return len > 0 ? n.dot(n_surface) / len : -1.0;
      };
      before.clear();
      before_n.clear();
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
  const OptimizeOptions& options)
{
  const double max_min_angle = options.max_min_angle;
  const int passes = options.passes;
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
    const std::vector<char> bad = vertices_of_bad_triangles(mesh, max_min_angle);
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

} // namespace srmesh
