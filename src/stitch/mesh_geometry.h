// Small geometric helpers shared by the stitching passes.
#pragma once

#include "mesh/tri_mesh.h"
#include "quality/quality.h"

#include <vector>

namespace srmesh
{

constexpr double kStitchPi = 3.14159265358979323846;

/// Twice the area vector of face `f` of `m` (not normalised).
inline Vec3 face_normal(const TriMesh& m, const Face& f)
{
  return (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
}

/// Twice the area vector of the triangle (a, b, c).
inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return (b - a).cross(c - a);
}

/// Smallest angle (degrees) of face `t` of `m`.
inline double face_min_angle(const TriMesh& m, const Face& t)
{
  return triangle_min_angle(m.points[t[0]], m.points[t[1]], m.points[t[2]]);
}

/// Unit normal of face `f` (zero for a face of zero area).
inline Vec3 unit_normal(const TriMesh& m, const Face& f)
{
  const Vec3 n = face_normal(m, f);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

/// Length of the polyline through the vertices `chain` of `m`.
inline double polyline_length(const TriMesh& m, const std::vector<int>& chain)
{
  double len = 0;
  for (std::size_t i = 1; i < chain.size(); ++i)
  {
    len += (m.points[chain[i]] - m.points[chain[i - 1]]).norm();
  }
  return len;
}

/// Per vertex: whether it belongs to a triangle whose smallest angle is below `max_min_angle`
/// degrees.
std::vector<char> vertices_of_bad_triangles(const TriMesh& mesh, double max_min_angle);

/// The mean length of every vertex's edges, smoothed `passes` times over its neighbours (each
/// pass halfway to their mean); 0 for unused vertices.
std::vector<double> smoothed_edge_lengths(const TriMesh& mesh, int passes = 2);

} // namespace srmesh
