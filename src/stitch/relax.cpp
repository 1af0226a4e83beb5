#include "stitch/relax.h"

#include "mesh/topology.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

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
  // Boundary neighbours of boundary vertices: the two vertices joined by boundary edges.
  std::vector<std::array<int, 2>> bnb(nv, { -1, -1 });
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
  for (int it = 0; it < options.iterations; ++it)
  {
    for (int v = 0; v < nv; ++v)
    {
      if (!topo.is_used(v) || (!options.fixed.empty() && options.fixed[v]))
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      Vec3 moved;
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
        const SurfaceProjector::Projection here = surface.onto_surface(old);
        Vec3 d = target - old;
        d -= d.dot(here.normal) * here.normal;
        moved = surface.onto_surface(old + options.step * d).point;
      }
      // Keep every incident triangle facing the way it did.
      std::vector<Vec3> before;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        before.push_back(face_normal(mesh, mesh.faces[*f]));
      }
      mesh.points[v] = moved;
      bool ok = true;
      int k = 0;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
      {
        const Vec3 after = face_normal(mesh, mesh.faces[*f]);
        if (after.dot(before[k]) <= 0.25 * before[k].norm() * after.norm())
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
    }
    report_progress(options.progress, double(it + 1) / options.iterations);
  }
  return result;
}

} // namespace srmesh
