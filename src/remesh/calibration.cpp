#include "remesh/calibration.h"

#include "mesh/topology.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

namespace
{
// Vertex count after `levels` Loop refinements of a mesh with v vertices, e edges, f faces.
long refined_vertex_count(long v, long e, long f, int levels)
{
  for (int l = 0; l < levels; ++l)
  {
    const long v2 = v + e;
    const long e2 = 2 * e + 3 * f;
    f *= 4;
    v = v2;
    e = e2;
  }
  return v;
}
} // namespace


long predicted_refined_vertices(const TriMesh& control, int levels)
{
  const Topology topo(control);
  long v = 0;
  for (int i = 0; i < control.num_vertices(); ++i)
  {
    v += topo.is_used(i);
  }
  return refined_vertex_count(v, topo.num_edges(), topo.num_faces(), levels);
}

long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels)
{
  long total = 0;
  for (int n : sides_per_patch)
  {
    total += refined_vertex_count(n + 1, 2L * n, n, levels); // a fan of n triangles
  }
  return total;
}

int initial_sites_for_target(long target_vertices, int levels)
{
  const double per_site = 3.0 * std::pow(4.0, levels);
  return static_cast<int>(std::max(1.0, std::round(target_vertices / per_site)));
}

} // namespace srmesh

