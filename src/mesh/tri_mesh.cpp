#include "mesh/tri_mesh.h"

#include <cmath>

namespace srmesh
{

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
