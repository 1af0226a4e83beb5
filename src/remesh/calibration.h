// Vertex-count prediction: the remesher chooses the number of sites from these so the output
// has a requested number of vertices.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

/// Vertices of `control` (used ones) after `levels` Loop refinements: V' = V + E, E' = 2E + 3F,
/// F' = 4F per level.
long predicted_refined_vertices(const TriMesh& control, int levels);
/// Vertices of the submeshes when none are shared (the paper's strips keep every submesh's
/// boundary apart): each patch with n sides is a fan of n triangles refined `levels` times.
long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels);

/// First guess of the number of sites for a target vertex count: a closed layout has about
/// 3 control vertices per site, and every Loop level multiplies the vertex count by about 4.
int initial_sites_for_target(long target_vertices, int levels);

} // namespace srmesh

