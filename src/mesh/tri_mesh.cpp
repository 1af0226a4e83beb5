#include "mesh/tri_mesh.h"
#include "mesh/coordinate_range.h"

#include <cstdio>
#include <limits>

#include <cmath>

namespace srmesh
{

std::string coordinate_range_error(const std::vector<Vec3>& points)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double m = points[i].cwiseAbs().maxCoeff();
    if (m > kMaxCoordinate)
    {
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", m);
      return "point " + std::to_string(i) + " has a coordinate of magnitude " + value +
        " (the supported range is |x| <= 1e50)";
    }
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  const double diag = points.empty() ? 0.0 : (hi - lo).norm();
  if (diag > 0.0 && diag < kMinDiagonal)
  {
    char value[32];
    std::snprintf(value, sizeof value, "%.3g", diag);
    return std::string("the bounding-box diagonal ") + value +
      " is below the supported minimum of 1e-50";
  }
  return "";
}

void check_coordinate_range(const std::vector<Vec3>& points)
{
  const std::string error = coordinate_range_error(points);
  if (!error.empty())
  {
    throw InvalidInput(error);
  }
}

void validate_mesh(const TriMesh& mesh)
{
  if (mesh.points.empty() || mesh.faces.empty())
  {
    throw InvalidInput("the mesh is empty (" + std::to_string(mesh.points.size()) + " points, " +
      std::to_string(mesh.faces.size()) + " triangles)");
  }
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    if (!mesh.points[i].allFinite())
    {
      throw InvalidInput("point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  check_coordinate_range(mesh.points);
  const int n = mesh.num_vertices();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    for (int v : mesh.faces[f])
    {
      if (v < 0 || v >= n)
      {
        throw InvalidInput("triangle " + std::to_string(f) + " refers to point " +
          std::to_string(v) + " of " + std::to_string(n));
      }
    }
  }
}

double bounding_box_diagonal(const std::vector<Vec3>& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double used_bounding_box_diagonal(const TriMesh& mesh)
{
  if (mesh.faces.empty())
  {
    return 0.0;
  }
  Vec3 lo = mesh.points[mesh.faces[0][0]], hi = lo;
  for (const Face& f : mesh.faces)
  {
    for (const int v : f)
    {
      lo = lo.cwiseMin(mesh.points[v]);
      hi = hi.cwiseMax(mesh.points[v]);
    }
  }
  return (hi - lo).norm();
}

} // namespace srmesh
