#include "stitch/flips.h"

#include "quality/quality.h"
#include "stitch/edit_mesh.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

int flip_bad_edges(TriMesh& mesh, const FlipOptions& options)
{
  const int nf = mesh.num_faces();
  EdgeMesh em(mesh);
  // A vertex may give up an edge while it keeps valence 4 inside, 3 on the boundary.
  auto can_lose = [&](int v) { return em.valence(v) > (em.boundary(v) ? 3 : 4); };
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
      int g, d;
      if (!em.opposite(f, a, b, g, d) || d == c || em.has_edge(c, d) || !can_lose(a) ||
        !can_lose(b))
      {
        continue; // boundary or non-manifold edge, or a flip that breaks the mesh
      }
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c], &pd = mesh.points[d];
      const FlipAngles angles = flip_angles(pa, pb, pc, pd);
      double needed = options.min_gain;
      if (options.valence_penalty > 0)
      {
        auto dev = [&](int v, int change) {
          return std::abs(em.valence(v) + change - (em.boundary(v) ? 4 : 6));
        };
        const int delta = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1) - dev(a, 0) - dev(b, 0) -
          dev(c, 0) - dev(d, 0);
        needed += options.valence_penalty * std::max(0, delta);
      }
      if (angles.after < angles.before + needed)
      {
        continue;
      }
      if (options.surface)
      {
        const double e_new = edge_distance(*options.surface, pc, pd);
        if (e_new > options.max_error && e_new > edge_distance(*options.surface, pa, pb))
        {
          continue;
        }
      }
      if (!flip_keeps_facing(pa, pb, pc, pd))
      {
        continue; // a fold
      }
      em.flip(f, g, a, b, c, d);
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

} // namespace srmesh
