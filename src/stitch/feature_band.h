// Local isotropic remeshing of the band of vertices around the feature lines.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class SurfaceProjector;
class FeatureProjector;
struct FeatureConstraints;

/// Local isotropic remeshing of the band around the feature lines (Botsch & Kobbelt 2004
/// restricted to the vertices within `rings` rings of a line or corner vertex): long edges are
/// split, short ones collapsed, edges flipped towards valence 6, then relax_with_features. The
/// semi-regular connectivity is kept away from the creases; next to them the rows of vertices
/// left by the patch layout rarely match the spacing along the line, and only a change of
/// connectivity makes those triangles well shaped. Target edge lengths are the mesh's own local
/// lengths (mean incident edge length, smoothed over the neighbours), so the curvature-adapted
/// density is kept. Line edges are split into line edges; a line vertex only collapses onto a
/// neighbour along its line, corners and boundary vertices never move or go.
struct FeatureBandOptions
{
  int rings = 2;              ///< band width in rings of vertices around the lines. Default 2.
  int iterations = 6;         ///< split/collapse/flip/relax rounds. Default 6.
  int flip_passes = 3;        ///< valence flip passes per round. Default 3.
  /// A valence flip may not leave the pair's smallest angle below min(this, before). Default 15.
  double flip_min_angle = 15.0;
  double split_ratio = 4.0 / 3.0;  ///< edges longer than this times the local target are split
  double collapse_ratio = 0.8;     ///< edges shorter than this times the target are collapsed
  /// A collapse or a split may not leave a triangle with a smallest angle below min(this,
  /// before) (degrees). Default 8.
  double collapse_min_angle = 8.0;
  /// With an input guard (remesh_bad_regions): a collapse or relaxation move may not leave an
  /// input point that one of the old triangles was nearest to farther from the new triangles
  /// than it was and than this times the local target edge length. Default 0 (no guard).
  double guard_tolerance = 0.0;
  /// The same for a valence flip. Default 0 (no guard).
  double flip_guard_tolerance = 0.0;
  /// Passes of smoothing of the target edge lengths over the neighbours (smoothed_edge_lengths):
  /// the mesh's own local lengths carry the density the segmentation chose, and also the
  /// unevenness of the patches (remesh_bad_regions smooths 10 times to take it out). Default 2.
  int target_smoothing = 2;
  /// Boundary edges are split and collapsed too (new vertices on the input's boundary, a
  /// boundary loop keeps at least three vertices), and interior edges at the boundary flip and
  /// collapse onto it: the merge leaves the boundary with the input's own spacing, often a tenth
  /// of the target edge on a scan's small holes. Needs the SurfaceProjector's boundary (see
  /// BandRemesher::edit_boundary). Default false (boundary vertices are never edited).
  bool boundary_edits = false;
  /// A collapse along the boundary may not make a boundary edge whose points (at 1/4, 1/2, 3/4)
  /// lie farther than this from the input's boundary (fraction of the input's bounding-box
  /// diagonal; the threshold of split_far_boundary_edges, so that pass finds nothing to split
  /// again). Default 0.004.
  double boundary_tolerance = 0.004;
  int relax_iterations = 4;   ///< relaxation iterations after every round. Default 4.
  double relax_step = 0.5;    ///< relaxation step. Default 0.5.
};

struct FeatureBandResult
{
  int splits = 0;
  int collapses = 0;
  int flips = 0;
  int band_vertices = 0;  ///< vertices in the band at the first round
};
/// `face_data` (optional, one value per face) follows the faces: a split face's halves keep
/// its value. Unused vertices are removed at the end and `fc` is renumbered with the mesh.
FeatureBandResult remesh_feature_band(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, FeatureConstraints& fc, const FeatureBandOptions& options = {},
  std::vector<int>* face_data = nullptr);


} // namespace srmesh
