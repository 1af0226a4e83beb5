#include "stitch/invariants.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/projection.h"

namespace srmesh
{

MeshInvariants measure_invariants(const TriMesh& mesh)
{
  const Topology topo(mesh);
  MeshInvariants m;
  m.euler_characteristic = topo.euler_characteristic();
  m.boundary_loops = static_cast<int>(topo.boundary_loops().size());
  return m;
}

std::string invariant_violation(const TriMesh& mesh, const MeshInvariants& expected)
{
  const Topology topo(mesh);
  if (!topo.is_manifold())
  {
    return "not manifold (" + std::to_string(topo.num_nonmanifold_edges()) +
      " non-manifold edges, " + std::to_string(topo.num_nonmanifold_vertices()) +
      " non-manifold vertices)";
  }
  if (!topo.is_consistently_oriented(mesh))
  {
    return "not consistently oriented";
  }
  const int euler = topo.euler_characteristic();
  if (euler != expected.euler_characteristic)
  {
    return "Euler characteristic " + std::to_string(euler) + ", expected " +
      std::to_string(expected.euler_characteristic);
  }
  const int loops = static_cast<int>(topo.boundary_loops().size());
  if (loops != expected.boundary_loops)
  {
    return std::to_string(loops) + " boundary loops, expected " +
      std::to_string(expected.boundary_loops);
  }
  return {};
}

void check_invariants(const TriMesh& mesh, const MeshInvariants& expected, const std::string& pass)
{
  const std::string violation = invariant_violation(mesh, expected);
  if (!violation.empty())
  {
    throw ProcessingError("invariants broken after " + pass + ": " + violation);
  }
}

int count_folded_against(const TriMesh& mesh, const SurfaceProjector& projector)
{
  return count_folded(folded_triangles(mesh, projector.surface_query(), 1));
}

} // namespace srmesh
