// The last repair of the remesher: zero-area triangles (degenerate_triangle() of quality/) that
// the stitcher can leave, repaired without changing the surface.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

struct ZeroAreaRepair
{
  int flipped = 0; ///< interior zero-area triangles whose longest edge was flipped
  int removed = 0; ///< boundary zero-area triangles removed (flat ears with their tip)
  int nudged = 0;  ///< boundary zero-area triangles whose boundary apex was moved off the edge
};

/// Repairs the zero-area triangles of `mesh` in place: an interior one by flipping its longest
/// edge (the opposite corner lies on it); one on the boundary by removing it, its apex joining
/// the boundary, when that keeps the apex a single fan; a flat ear (an end of its boundary edge
/// has no other face) by removing it with that tip, which keeps the Euler characteristic and
/// the boundary loops; with `move_boundary_apexes`, one whose apex lies on the boundary too
/// (removing it would pinch the apex) by moving the apex off the edge, to the side of its other
/// faces, by the shortest distance (1e-6 to 1/4 of the edge's length) that shapes its faces
/// as well as any (a smallest angle of 20 degrees is enough). Removed tips are dropped from the points (the others keep their order).
/// `face_data` (one value per face, may be null) follows the faces; a flipped pair keeps the
/// values of the two faces it replaces. Meshes without zero-area triangles are left as they
/// are, at the cost of one pass over the faces.
ZeroAreaRepair repair_zero_area(
  TriMesh& mesh, std::vector<int>* face_data = nullptr, bool move_boundary_apexes = false);

} // namespace srmesh
