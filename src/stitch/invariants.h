// The topological invariants every stitching pass keeps: a manifold, consistently oriented mesh
// with the Euler characteristic and the number of boundary loops it started with.
#pragma once

#include "mesh/tri_mesh.h"

#include <string>

namespace srmesh
{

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

} // namespace srmesh
