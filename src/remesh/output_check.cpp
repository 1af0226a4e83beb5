#include "remesh/output_check.h"

#include "mesh/topology.h"
#include "quality/quality.h"

#include <cmath>
#include <vector>

namespace srmesh
{

void check_output_mesh(const TriMesh& m, const std::string& what)
{
  for (std::size_t i = 0; i < m.points.size(); ++i)
  {
    if (!m.points[i].allFinite())
    {
      throw ProcessingError(what + " has a non-finite point (" + std::to_string(i) + ")");
    }
  }
  if (m.faces.empty())
  {
    throw ProcessingError(what + " has no triangles");
  }
  long repeated = 0;
  for (const Face& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (f[k] < 0 || f[k] >= static_cast<int>(m.points.size()))
      {
        throw ProcessingError(what + " has a triangle with an invalid point index");
      }
    }
    repeated += (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) ? 1 : 0;
  }
  if (repeated > 0)
  {
    throw ProcessingError(what + " has " + std::to_string(repeated) +
      " triangles with a repeated corner (a bug: please report it with the input)");
  }
  const long degenerate = zero_area_triangles(m);
  const Topology topo(m);
  const int nm_edges = topo.num_nonmanifold_edges();
  const int nm_vertices = topo.num_nonmanifold_vertices();
  if (degenerate > 0 || nm_edges > 0 || nm_vertices > 0)
  {
    throw ProcessingError(what + " is not a valid mesh (" + std::to_string(nm_edges) +
      " non-manifold edges, " + std::to_string(nm_vertices) + " non-manifold vertices, " +
      std::to_string(degenerate) + " degenerate triangles); nothing was written");
  }
}

long zero_area_triangles(const TriMesh& m)
{
  const double diag = used_bounding_box_diagonal(m);
  long degenerate = 0;
  for (const Face& f : m.faces)
  {
    degenerate += degenerate_triangle(m.points[f[0]], m.points[f[1]], m.points[f[2]], diag);
  }
  return degenerate;
}

} // namespace srmesh
