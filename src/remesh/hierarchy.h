// The semi-regular hierarchy of a remeshed surface: the base mesh (the layout's control mesh,
// at fitted positions) and its L Loop levels, each level's points the first points of the next.
// Built from a mesh whose connectivity is the L-fold 1-to-4 split of the base mesh, with every
// vertex's place on the base mesh (BaseCoordinate); checked by check_subdivision_connectivity.
#pragma once

#include "mesh/tri_mesh.h"
#include "patch/patch_layout.h"

#include <array>
#include <string>
#include <vector>

namespace srmesh
{

/// Levels 0 (the base mesh) .. L (the output). Level k + 1 keeps the points of level k as its
/// first points (same ids, same positions: every level interpolates the finest one, so every
/// level lies on the fitted surface) and splits every triangle (a, b, c) of level k into
/// (a, m_ab, m_ca), (b, m_bc, m_ab), (c, m_ca, m_bc), (m_ab, m_bc, m_ca).
struct SemiRegularHierarchy
{
  std::vector<TriMesh> levels;
  /// Per level, per point: the two point ids of the level below of the edge the point was
  /// inserted on, or {-1, -1} for a point of the level below (all of level 0).
  std::vector<std::vector<std::array<int, 2>>> parent_edge;
  /// Per face of the finest level: the segment (patch) of its base triangle.
  std::vector<int> face_segment;
  /// Point id in the finest level of every vertex of the mesh it was built from.
  std::vector<int> new_id;

  int num_levels() const { return static_cast<int>(levels.size()) - 1; }
};

/// Builds the hierarchy of `mesh`, whose vertex v sits at `base[v]` on the control mesh of
/// `layout`, refined `levels` times. The finest level has the points of `mesh` renumbered
/// (coarser levels first, then by the order in `mesh`) and the triangles of the split, in the
/// order of the base triangles. Throws ProcessingError when `mesh` does not have exactly that
/// connectivity (the message says what differs).
SemiRegularHierarchy build_hierarchy(const TriMesh& mesh, const std::vector<BaseCoordinate>& base,
  const PatchLayout& layout, int levels);

/// Checks that `fine` is the 1-to-4 split of `coarse` given its parent edges: the first points
/// of `fine` are those of `coarse` with {-1, -1}, every other point has a parent edge of
/// `coarse` (no two the same edge), and the triangles of `fine` are exactly the four children
/// of every triangle of `coarse` (orientation kept). Returns "" when it holds, else what fails
/// first.
std::string check_subdivision_connectivity(const TriMesh& coarse, const TriMesh& fine,
  const std::vector<std::array<int, 2>>& parent_edge);

} // namespace srmesh
