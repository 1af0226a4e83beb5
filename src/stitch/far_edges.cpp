#include "stitch/far_edges.h"

#include "quality/quality.h"
#include "stitch/edit_mesh.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cstdint>

namespace srmesh
{

namespace
{

// A new triangle (p, q, r) must face the surface's way.
bool faces_surface(const SurfaceProjector& surface, const Vec3& p, const Vec3& q, const Vec3& r)
{
  const Vec3 n = (q - p).cross(r - p);
  const double len = n.norm();
  return len > 0 && n.dot(surface.onto_surface((p + q + r) / 3).normal) > 0.2 * len;
}

// The flip of (a, b) in the pair (a, b, c), (b, a, d): both new triangles keep the smallest
// angle, face the way the pair did and face the surface.
bool flip_faces_surface(const SurfaceProjector& surface, const FarEdgeOptions& options,
  const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd)
{
  const double after = std::min(triangle_min_angle(pa, pd, pc), triangle_min_angle(pd, pb, pc));
  const Vec3 n_f = (pb - pa).cross(pc - pa), n_g = (pa - pb).cross(pd - pb);
  const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
  return after >= options.min_angle && n1.dot(n_f + n_g) > 0 && n2.dot(n_f + n_g) > 0 &&
    faces_surface(surface, pa, pd, pc) && faces_surface(surface, pd, pb, pc);
}

// The split of (a, b) at pm: (a, b, c) -> (a, m, c), (m, b, c); (b, a, d) -> (b, m, d),
// (m, a, d). The four triangles keep the smallest angle, the halves run `split_gain` times
// closer to the surface than the edge (`error`), and no half turns over against the triangle it
// is cut from (the middle moves onto the surface, so the halves tilt, e.g. into a groove).
bool split_ok(const SurfaceProjector& surface, const FarEdgeOptions& options, const Vec3& pa,
  const Vec3& pb, const Vec3& pc, const Vec3& pd, const Vec3& pm, double error)
{
  const Vec3 n_f = (pb - pa).cross(pc - pa), n_g = (pa - pb).cross(pd - pb);
  auto keeps = [&](const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& n_old) {
    const Vec3 n = (q - p).cross(r - p);
    return n.dot(n_old) > 0.1 * n.norm() * n_old.norm();
  };
  const double split_min = std::min({ triangle_min_angle(pa, pm, pc),
    triangle_min_angle(pm, pb, pc), triangle_min_angle(pb, pm, pd),
    triangle_min_angle(pm, pa, pd) });
  return !(split_min < options.min_angle ||
    std::max(edge_distance(surface, pa, pm), edge_distance(surface, pm, pb)) *
        options.split_gain >
      error ||
    !keeps(pa, pm, pc, n_f) || !keeps(pm, pb, pc, n_f) || !keeps(pb, pm, pd, n_g) ||
    !keeps(pm, pa, pd, n_g));
}

} // namespace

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
  auto edge_error = [&](int a, int b) { return edge_distance(surface, mesh.points[a], mesh.points[b]); };
  const int budget = std::max(10, static_cast<int>(options.max_operation_fraction * mesh.faces.size()));
  for (int pass = 0; pass < options.passes; ++pass)
  {
    EdgeMesh em(mesh);
    std::vector<std::pair<double, std::uint64_t>> far;
    for (const std::uint64_t key : em.interior_edges())
    {
      const double e = edge_error(static_cast<int>(key & 0xffffffffu), static_cast<int>(key >> 32));
      if (e > tau)
      {
        far.emplace_back(e, key);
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
      const int lo = static_cast<int>(cand.second & 0xffffffffu);
      const int hi = static_cast<int>(cand.second >> 32);
      int fg[2];
      if (em.edge_faces(lo, hi, fg) != 2)
      {
        continue; // flipped or split away
      }
      const int f = fg[0], g = fg[1];
      if (touched[f] || touched[g])
      {
        continue; // one edit per face and pass
      }
      // Orient: f = (a, b, c) in its own order, g uses (b, a).
      int k = 0;
      for (; k < 3; ++k)
      {
        const int x = mesh.faces[f][k], y = mesh.faces[f][(k + 1) % 3];
        if ((x == lo && y == hi) || (x == hi && y == lo))
        {
          break;
        }
      }
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3], c = mesh.faces[f][(k + 2) % 3];
      const int d = em.third(g, a, b);
      if (d < 0 || d == c)
      {
        continue;
      }
      const Vec3 pa = mesh.points[a], pb = mesh.points[b], pc = mesh.points[c], pd = mesh.points[d];
      const bool flip_ok = !em.has_edge(c, d) && em.valence(a) > (em.boundary(a) ? 3 : 4) &&
        em.valence(b) > (em.boundary(b) ? 3 : 4) &&
        edge_error(c, d) <= options.max_ratio * cand.first &&
        flip_faces_surface(surface, options, pa, pb, pc, pd);
      if (!flip_ok)
      {
        if (!options.split)
        {
          continue;
        }
        // Split at the surface point nearest the middle.
        const Vec3 pm = surface.onto_surface(0.5 * (pa + pb)).point;
        if (!split_ok(surface, options, pa, pb, pc, pd, pm, cand.first))
        {
          continue;
        }
        em.split(f, g, a, b, c, d, pm);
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
      em.flip(f, g, a, b, c, d);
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

} // namespace srmesh
