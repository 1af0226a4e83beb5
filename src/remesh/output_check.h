// The remesher's last check: nothing but a valid triangle mesh leaves it.
#pragma once

#include "mesh/tri_mesh.h"

#include <string>

namespace srmesh
{

/// Throws ProcessingError, naming `what`, unless `mesh` has triangles, finite points, valid
/// indices, no triangle with a repeated corner, no zero-area triangle (degenerate_triangle() of
/// quality/, against the diagonal of the used points), and neither non-manifold edges nor
/// non-manifold vertices.
void check_output_mesh(const TriMesh& mesh, const std::string& what);

/// The triangles check_output_mesh counts as zero-area: degenerate_triangle() against the
/// diagonal of the used points.
long zero_area_triangles(const TriMesh& mesh);

} // namespace srmesh
