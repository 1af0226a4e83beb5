// Local isotropic remeshing around the triangles the plain finish leaves bad.
#pragma once

#include "mesh/tri_mesh.h"
#include "stitch/feature_band.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;
class FeatureProjector;
struct FeatureConstraints;

/// The band remeshing of remesh_feature_band on a mesh without feature lines, around its bad
/// triangles. The snap onto missed input points and the repairs after it leave bad triangles
/// where a row of vertices has one vertex too many or too few, which no vertex move fixes. Each
/// round the band is found again: the vertices within `band.rings` rings of a triangle whose
/// smallest angle is below `bad_angle` (the whole mesh when such triangles are everywhere, see
/// whole_mesh_share); its long edges are split (midpoints projected onto the
/// input), short ones collapsed, edges flipped towards valence 6, then the band relaxes
/// (relax_on_surface, the rest of the mesh stays). The target edge lengths are the mesh's own,
/// smoothed `band.target_smoothing` times, so the density stays and the jumps of size between
/// neighbouring patches go. An input guard keeps the shape the earlier passes fitted (on when
/// band.guard_tolerance > 0): a collapse, flip or relaxation move is refused when it would leave
/// an input point (a vertex, or the centroid of an input triangle larger than an eighth of the
/// output's mean triangle) farther from the new triangles than it was from the old ones and than
/// the guard tolerance (flips: flip_guard_tolerance) times the local target edge length, or when
/// more of the new triangles than of the old ones would be folded against the input.
struct BadRegionOptions
{
  /// A triangle with a smallest angle under this (degrees) is bad. Default 30.
  double bad_angle = 30.0;
  /// When more than this share of the triangles has a corner on a bad one at the start of a
  /// round, the band of that round is the whole mesh: the defects are everywhere, and rings
  /// around each would leave the triangles between them as uneven as the patches made them.
  /// 0 keeps the band local. Default 0.2.
  double whole_mesh_share = 0.2;
  /// The remeshing: 6 rounds of splits over 4/3 and collapses under 0.8 times the local target
  /// edge length (the mesh's own, smoothed 10 times), 3 valence flip passes, 4 relaxation
  /// sweeps; guard tolerance 0.5 for collapses, moves and flips; boundary edits on.
  /// `iterations` 0 turns the pass off.
  FeatureBandOptions band = default_band();

  static FeatureBandOptions default_band()
  {
    FeatureBandOptions b;
    b.guard_tolerance = 0.5;
    b.flip_guard_tolerance = 0.5;
    b.target_smoothing = 10;
    b.boundary_edits = true;
    return b;
  }
};

/// `vertex_flags` (optional, one flag per vertex; shorter when vertices were added since it was
/// made, which get 0) follow the mesh: resized, renumbered, 0 for new vertices, as the snapped
/// flags the later passes hold must. No vertex is held: the guard keeps the input points a
/// snapped vertex sits on (holding the snapped vertices gave a mean Qavg 0.01 lower and 1.2
/// points more triangles under 30 degrees on 11 hard runs). `face_data` (one value per face) follows the faces: split faces'
/// halves keep theirs. Unused vertices are removed. The boundary is remeshed too
/// (band.boundary_edits): boundary edges split onto the input's rim (long ones at their middle,
/// those cutting across the rim, and their ends seeded into the band, at the rim vertex
/// farthest from them) and collapse along it; a loop keeps three vertices, a new boundary edge
/// stays within band.boundary_tolerance of the rim, a triangle at the boundary may not span a
/// hole, and a collapse along the boundary or a relaxation move of a boundary vertex keeps the
/// input points within that tolerance too. In the relaxation boundary vertices slide along the
/// input's boundary.
FeatureBandResult remesh_bad_regions(TriMesh& mesh, const SurfaceProjector& surface,
  const BadRegionOptions& options = {}, std::vector<char>* vertex_flags = nullptr,
  std::vector<int>* face_data = nullptr);

/// The same on a mesh with feature lines (the feature finish): as in remesh_feature_band, line
/// edges are split into line edges, a line vertex only collapses onto a neighbour along its
/// line, corners never go, and the band relaxes with relax_with_features (line vertices along
/// their line, smooth ones within their region). `fc` is renumbered with the mesh. With no line
/// or corner vertex in `fc` this is the overload above.
FeatureBandResult remesh_bad_regions(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, FeatureConstraints& fc, const BadRegionOptions& options,
  std::vector<char>* vertex_flags = nullptr, std::vector<int>* face_data = nullptr);

} // namespace srmesh
