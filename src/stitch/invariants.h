// The topological invariants every stitching pass keeps: a manifold, consistently oriented mesh
// with the Euler characteristic and the number of boundary loops it started with; and the
// folded triangles each pass is measured for (reported, not an invariant).
#pragma once

#include "mesh/tri_mesh.h"

#include <string>

namespace srmesh
{

class SurfaceProjector;

struct MeshInvariants
{
  int euler_characteristic = 0; ///< used vertices - edges + faces
  int boundary_loops = 0;
};

/// The Euler characteristic and boundary loops of `mesh`.
MeshInvariants measure_invariants(const TriMesh& mesh);

/// The first invariant `mesh` breaks, as a sentence ("" when it keeps them all): "not manifold
/// (E non-manifold edges, V non-manifold vertices)", "not consistently oriented", "Euler
/// characteristic X, expected Y", "B boundary loops, expected C".
std::string invariant_violation(const TriMesh& mesh, const MeshInvariants& expected);

/// Throws ProcessingError("invariants broken after <pass>: <violation>") when `mesh` breaks an
/// invariant (see invariant_violation).
void check_invariants(const TriMesh& mesh, const MeshInvariants& expected,
  const std::string& pass);

/// Faces of `mesh` folded against the surface `projector` holds (folded_triangles() of
/// quality/quality.h, on the projector's closest-point tree, one thread): a face whose normal is
/// more than 90 degrees from that of the input triangle nearest to its centroid.
int count_folded_against(const TriMesh& mesh, const SurfaceProjector& projector);

} // namespace srmesh
