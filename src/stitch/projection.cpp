#include "stitch/projection.h"

#include "mesh/topology.h"

#include <algorithm>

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
    boundary_edges_.points = surface.points; // a copy only where there is a boundary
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

// The largest distance of the points at 1/4, 1/2 and 3/4 of [p, q] from their images under
// `onto`.
template <class Onto>
double segment_distance(const Vec3& p, const Vec3& q, const Onto& onto)
{
  double e = 0;
  for (double s : { 0.25, 0.5, 0.75 })
  {
    const Vec3 x = p + s * (q - p);
    e = std::max(e, (onto(x) - x).norm());
  }
  return e;
}

} // namespace

double edge_distance(const SurfaceProjector& surface, const Vec3& p, const Vec3& q)
{
  return segment_distance(p, q, [&](const Vec3& x) { return surface.onto_surface(x).point; });
}

double boundary_edge_distance(const SurfaceProjector& surface, const Vec3& p, const Vec3& q)
{
  if (!surface.has_boundary())
  {
    return 0.0;
  }
  return segment_distance(p, q, [&](const Vec3& x) { return surface.onto_boundary(x); });
}

} // namespace srmesh
