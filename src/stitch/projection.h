// The input surface prepared for projections, and the edge keys and boundary neighbours every
// stitching pass uses.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace srmesh
{

class Topology;

/// Key of the undirected edge (a, b): (max << 32) | min.
std::uint64_t edge_key(int a, int b);

/// The two vertices joined to each boundary vertex by boundary edges (-1 where there are none;
/// a vertex with more than two boundary edges keeps the last two seen).
std::vector<std::array<int, 2>> boundary_neighbors(const Topology& topo);

/// The input surface, prepared once for projections: closest point on its triangles and on
/// its boundary edges, and its face normals.
class SurfaceProjector
{
public:
  explicit SurfaceProjector(const TriMesh& surface);
  ~SurfaceProjector();

  struct Projection
  {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ(); ///< unit normal of the face hit (input orientation)
    int face = -1;
  };
  Projection onto_surface(const Vec3& p) const;
  /// Closest point on the input's boundary edges; `ok` false when the input is closed.
  Vec3 onto_boundary(const Vec3& p, bool* ok = nullptr) const;
  bool has_boundary() const { return boundary_query_ != nullptr; }
  const TriMesh& surface() const { return *surface_; }
  /// The closest-point tree over the surface's triangles.
  const ClosestPointQuery& surface_query() const { return surface_query_; }

private:
  const TriMesh* surface_;
  std::vector<Vec3> face_normals_;
  ClosestPointQuery surface_query_;
  TriMesh boundary_edges_; ///< each boundary edge (a, b) stored as a degenerate triangle (a, b, b)
  std::unique_ptr<ClosestPointQuery> boundary_query_;
};

/// How far the segment [p, q] runs from the surface: the largest distance of its points at 1/4,
/// 1/2 and 3/4.
double edge_distance(const SurfaceProjector& surface, const Vec3& p, const Vec3& q);

/// The same against the surface's boundary edges (0 when the surface is closed).
double boundary_edge_distance(const SurfaceProjector& surface, const Vec3& p, const Vec3& q);

} // namespace srmesh
