// Local isotropic remeshing around the triangles the plain finish leaves bad.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/feature_band.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;

/// The band remeshing of remesh_feature_band on a mesh without feature lines, around its bad
/// triangles. The snap onto missed input points and the repairs after it leave bad triangles
/// where a row of vertices has one vertex too many or too few, which no vertex move fixes. Each
/// round the band is found again: the vertices within `band.rings` rings of a triangle whose
/// smallest angle is below `bad_angle`; its long edges are split (midpoints projected onto the
/// input), short ones collapsed, edges flipped towards valence 6, then the band relaxes
/// (relax_on_surface, the rest of the mesh stays). An input guard keeps the shape the earlier
/// passes fitted: a collapse, flip or relaxation move is refused when it would leave an input
/// point (a vertex, or the centroid of an input triangle larger than an eighth of the output's
/// mean triangle) farther from the new triangles than it was from the old ones and than the
/// guard tolerance times the local target edge length.
struct BadRegionOptions
{
  /// A triangle with a smallest angle under this (degrees) is bad. Default 30.
  double bad_angle = 30.0;
  /// The remeshing: 6 rounds of splits over 1.5 and collapses under 0.9 times the local target
  /// edge length (the mesh's own, smoothed: the density is kept), 3 valence flip passes, 4
  /// relaxation sweeps; guard tolerance 0.1 for collapses and moves, 0.5 for flips. `iterations`
  /// 0 turns the pass off.
  FeatureBandOptions band = default_band();

  static FeatureBandOptions default_band()
  {
    FeatureBandOptions b;
    b.split_ratio = 1.5;
    b.collapse_ratio = 0.9;
    b.guard_tolerance = 0.1;
    b.flip_guard_tolerance = 0.5;
    return b;
  }
};

/// `held` (optional, one flag per vertex of `mesh`): vertices that neither move nor go (the
/// snapped ones); it is renumbered with the mesh, as is `face_data` (one value per face; split
/// faces' halves keep theirs). Unused vertices are removed. Boundary vertices are never split,
/// collapsed or flipped away; in the relaxation they slide along the input's boundary.
FeatureBandResult remesh_bad_regions(TriMesh& mesh, const SurfaceProjector& surface,
  const BadRegionOptions& options = {}, std::vector<char>* held = nullptr,
  std::vector<int>* face_data = nullptr);

} // namespace srmesh
