// The semi-regular hierarchy as files: DIR/level0.vtp (the base mesh) ... DIR/levelL.vtp (the
// output), each with the 2-component point array ParentEdge, and DIR/levels.json with the
// statistics of every level (`srmesh remesh --hierarchy DIR`); and the check of such a folder
// (`srmesh stats MESH --hierarchy DIR`).
#pragma once

#include "remesh/hierarchy.h"

#include <vtkPolyData.h>

#include <string>

namespace srmesh
{
namespace cli
{

/// Checks `directory` before any work: creates it when missing (its parent must exist); a
/// usage error when it cannot be made or written, or already holds level0.vtp .. level6.vtp
/// (the levels allowed) or levels.json.
void prepare_hierarchy_directory(const std::string& directory);

/// Writes every level (ParentEdge as a vtkIntArray of 2 components) and levels.json (one
/// `srmesh stats --ref` object per level, distances against `reference`).
void write_hierarchy(const SemiRegularHierarchy& hierarchy, vtkPolyData* reference,
  const std::string& directory);

/// What check_hierarchy_directory found.
struct HierarchyCheck
{
  int levels = -1;     ///< L (level0 .. levelL read); -1 when no level file was found
  std::string problem; ///< "" when every level is the 1-to-4 split of the one below and MESH
                       ///< has the finest level's points (in order, to 1e-6 of the diagonal)
                       ///< and triangles
};

/// Reads DIR/level0.vtp, level1.vtp, ... (up to the first missing one) and checks every pair
/// (check_subdivision_connectivity) and that `mesh` has the finest level's points and
/// triangles.
HierarchyCheck check_hierarchy_directory(const std::string& directory, vtkPolyData* mesh);

} // namespace cli
} // namespace srmesh
