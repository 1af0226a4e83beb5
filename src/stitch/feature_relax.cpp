#include "stitch/feature_relax.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/feature_constraints.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

namespace
{

// Where vertex v goes: `t` of the way towards its target, on its constraint. `normal`
// receives the input's normal there (zero for line, corner and boundary vertices).
bool constrained_move(const TriMesh& mesh, const Topology& topo,
  const std::vector<std::array<int, 2>>& bnb, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, int v, double t, Vec3& moved,
  Vec3& normal)
{
  const Vec3& old = mesh.points[v];
  normal = Vec3::Zero();
  auto near_line = [&](int x) {
    for (const int* w = topo.neighbors_begin(x); w != topo.neighbors_end(x); ++w)
    {
      if (fc.kind[*w] != FeatureConstraints::Smooth)
      {
        return true;
      }
    }
    return false;
  };
  if (fc.kind[v] == FeatureConstraints::Corner)
  {
    return false;
  }
  if (fc.kind[v] == FeatureConstraints::OnLine)
  {
    // Along the line towards the centroid of all neighbours (both sides' vertices count, so
    // the triangles on either side are not skewed), mixed with the midpoint of the two line
    // neighbours (even spacing along the line).
    const auto& ln = fc.line_neighbors[v];
    const Vec3 mid = 0.5 * (mesh.points[ln[0]] + mesh.points[ln[1]]);
    Vec3 centroid = Vec3::Zero();
    int n = 0;
    for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w, ++n)
    {
      centroid += mesh.points[*w];
    }
    centroid /= std::max(1, n);
    const Vec3 target = 0.5 * (centroid + mid);
    moved = features.onto_chain(fc.chain[v], old + t * (target - old));
    // Never slide onto (or past) a line neighbour.
    const double span = (mesh.points[ln[0]] - old).norm() + (mesh.points[ln[1]] - old).norm();
    if ((moved - mesh.points[ln[0]]).norm() < 0.15 * span ||
      (moved - mesh.points[ln[1]]).norm() < 0.15 * span)
    {
      return false;
    }
    return true;
  }
  if (topo.is_boundary_vertex(v))
  {
    if (bnb[v][0] < 0 || bnb[v][1] < 0 || !surface.has_boundary())
    {
      return false;
    }
    const Vec3 target = 0.5 * (mesh.points[bnb[v][0]] + mesh.points[bnb[v][1]]);
    moved = surface.onto_boundary(old + t * (target - old));
    return true;
  }
  Vec3 target = Vec3::Zero();
  int n = 0;
  for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w, ++n)
  {
    target += mesh.points[*w];
  }
  target /= std::max(1, n);
  Vec3 here_n;
  features.onto_region(fc.region[v], old, &here_n);
  if (near_line(v))
  {
    // Next to a feature line: the mean of the apexes of equilateral triangles over the
    // opposite edges of v's triangles (each on v's side of its edge, in the tangent plane).
    Vec3 apex_mean = Vec3::Zero();
    int m = 0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++m)
    {
      const Face& tri = mesh.faces[*f];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      const Vec3& a = mesh.points[tri[(k + 1) % 3]];
      const Vec3& b = mesh.points[tri[(k + 2) % 3]];
      Vec3 up = here_n.cross(b - a);
      const double len = up.norm();
      if (len > 0)
      {
        up /= len;
      }
      apex_mean += 0.5 * (a + b) + (std::sqrt(3.0) / 2.0) * (b - a).norm() * up;
    }
    target = 0.5 * (target + apex_mean / std::max(1, m)); // half way between the two targets
  }
  Vec3 d = target - old;
  d -= d.dot(here_n) * here_n;
  moved = features.onto_region(fc.region[v], old + t * d, &normal);
  return true;
}

} // namespace

int relax_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, const RelaxOptions& options)
{
  const int iterations = options.iterations;
  const double step = options.step;
  const std::vector<char>& fixed = options.fixed;
  if (iterations <= 0 || mesh.faces.empty())
  {
    return 0;
  }
  const Topology topo(mesh);
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  const int nv = mesh.num_vertices();
  int rejected = 0;
  std::vector<Vec3> before_n;
  std::vector<double> before_q;
  // Smallest angle, computed only when it may be under 11 degrees (altitude over the longest
  // edge below 0.2 of it; else atan(0.2) bounds it from below): the guard below needs no more.
  auto tri_min = [&](int f) {
    const Face& t = mesh.faces[f];
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    const double l2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    if ((b - a).cross(c - a).norm() >= 0.2 * l2)
    {
      return 90.0;
    }
    return triangle_min_angle(a, b, c);
  };
  for (int it = 0; it < iterations; ++it)
  {
    for (int v = 0; v < nv; ++v)
    {
      if (!topo.is_used(v) || (!fixed.empty() && fixed[v]))
      {
        continue;
      }
      Vec3 moved, n_surface;
      if (!constrained_move(mesh, topo, bnb, surface, features, fc, v, step, moved, n_surface) ||
        (options.accept && !options.accept(v, moved)))
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      before_n.clear();
      before_q.clear();
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        before_n.push_back(unit_normal(mesh, mesh.faces[*f]));
        before_q.push_back(tri_min(*f));
      }
      mesh.points[v] = moved;
      bool ok = true;
      int k = 0;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
      {
        const Vec3 after = unit_normal(mesh, mesh.faces[*f]);
        const double q = tri_min(*f);
        if (q < 5.0 && q < before_q[k])
        {
          ok = false; // never make a sliver worse
          break;
        }
        if (n_surface.squaredNorm() > 0)
        {
          // Smooth vertex: face the surface's way, or no worse than before.
          const double a = after.dot(n_surface), b = before_n[k].dot(n_surface);
          if (a < 0.2 && a < b)
          {
            ok = false;
            break;
          }
        }
        else if (after.dot(before_n[k]) <= 0.25)
        {
          ok = false;
          break;
        }
      }
      if (!ok)
      {
        mesh.points[v] = old;
        ++rejected;
      }
    }
  }
  return rejected;
}

namespace
{

// Moves v to the best of a few positions (towards its constrained target, between its line
// neighbours, towards the apex of an equilateral triangle over its worst triangle's opposite
// edge) by the smallest angle of its triangles; returns whether it moved.
bool optimize_vertex(TriMesh& mesh, const Topology& topo,
  const std::vector<std::array<int, 2>>& bnb, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, int v)
{
  auto tri_min = [&](int f) {
    const Face& t = mesh.faces[f];
    return triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  };
  std::vector<Vec3> ref_n;
  // Smallest angle of v's triangles, or -1 when one turns away from its reference normal.
  auto ring_quality = [&](int v) {
    double q = 180.0;
    int k = 0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
    {
      const Vec3 n = unit_normal(mesh, mesh.faces[*f]);
      if (n.dot(ref_n[k]) < 0.2)
      {
        return -1.0;
      }
      q = std::min(q, tri_min(*f));
    }
    return q;
  };
  const Vec3 old = mesh.points[v];
  // Reference normals: the surface's for a smooth interior vertex, else each face's own.
  Vec3 n_here = Vec3::Zero();
  const bool smooth = fc.kind[v] == FeatureConstraints::Smooth && !topo.is_boundary_vertex(v);
  if (smooth)
  {
    features.onto_region(fc.region[v], old, &n_here);
  }
  for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
  {
    ref_n.push_back(smooth ? n_here : unit_normal(mesh, mesh.faces[*f]));
  }
  double best_q = ring_quality(v);
  // When a triangle of the ring faces away from its reference (best_q = -1), any position
  // that turns it back would win: it still may not make a sliver the ring does not have.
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
  auto better = [&](double q) { return q > best_q + 1e-6 && q >= floor_q; };
  Vec3 best = old;
  for (double t : { 0.25, 0.5, 0.75, 1.0, 1.25 })
  {
    Vec3 x, n;
    if (!constrained_move(mesh, topo, bnb, surface, features, fc, v, t, x, n))
    {
      break;
    }
    mesh.points[v] = x;
    const double q = ring_quality(v);
    mesh.points[v] = old;
    if (better(q))
    {
      best_q = q;
      best = x;
    }
  }
  // A line vertex also tries a few places between its two line neighbours.
  if (fc.kind[v] == FeatureConstraints::OnLine)
  {
    const auto& ln = fc.line_neighbors[v];
    for (double s : { 0.3, 0.4, 0.5, 0.6, 0.7 })
    {
      const Vec3 x = features.onto_chain(fc.chain[v],
        (1 - s) * mesh.points[ln[0]] + s * mesh.points[ln[1]]);
      mesh.points[v] = x;
      const double q = ring_quality(v);
      mesh.points[v] = old;
      if (better(q))
      {
        best_q = q;
        best = x;
      }
    }
  }
  // Also towards the apex of the equilateral triangle over the opposite edge of v's worst
  // triangle (a sliver whose apex lies on, or near, a feature line is lifted off it).
  if (fc.kind[v] == FeatureConstraints::Smooth && !topo.is_boundary_vertex(v))
  {
    int worst = -1;
    double worst_q = 180.0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
    {
      const double q = tri_min(*f);
      if (q < worst_q)
      {
        worst_q = q;
        worst = *f;
      }
    }
    const Face& t = mesh.faces[worst];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const Vec3& a = mesh.points[t[(k + 1) % 3]];
    const Vec3& b = mesh.points[t[(k + 2) % 3]];
    const Vec3 mid = 0.5 * (a + b);
    Vec3 n_here;
    features.onto_region(fc.region[v], old, &n_here);
    Vec3 up = n_here.cross(b - a); // in the tangent plane, perpendicular to ab
    if (up.dot(old - mid) < 0)
    {
      up = -up;
    }
    if (up.norm() > 0)
    {
      const Vec3 apex = mid + (std::sqrt(3.0) / 2.0) * (b - a).norm() * up.normalized();
      for (double s : { 0.25, 0.5, 0.75, 1.0 })
      {
        const Vec3 x = features.onto_region(fc.region[v], old + s * (apex - old));
        mesh.points[v] = x;
        const double q = ring_quality(v);
        mesh.points[v] = old;
        if (better(q))
        {
          best_q = q;
          best = x;
        }
      }
    }
  }
  mesh.points[v] = best;
  return best != old;
}

} // namespace

int optimize_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, const OptimizeOptions& options)
{
  const double max_min_angle = options.max_min_angle;
  const int passes = options.passes;
  const Topology topo(mesh);
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  const int nv = mesh.num_vertices();
  int moved_total = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    const std::vector<char> bad = vertices_of_bad_triangles(mesh, max_min_angle);
    int moved = 0;
    for (int v = 0; v < nv; ++v)
    {
      if (!bad[v] || !topo.is_used(v) || fc.kind[v] == FeatureConstraints::Corner)
      {
        continue;
      }
      moved += optimize_vertex(mesh, topo, bnb, surface, features, fc, v) ? 1 : 0;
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
