// Feature-preserving stitching for meshes with sharp creases (CAD models; issue #5).
//
// The input's feature edges (dihedral angle above a threshold) are chained into feature lines
// between feature corners. After stitching, a chain of output edges is picked along every
// feature line (a shortest path in a corridor around the line), its vertices are put onto the
// line and only slide along it afterwards; corners are pinned. Every other vertex relaxes
// tangentially and is projected onto the smooth region of the input it belongs to (the input
// faces bounded by feature edges), so no vertex is pulled across a crease and no triangle
// straddles one. This follows feature-preserving isotropic remeshing (Botsch & Kobbelt 2004,
// "A remeshing approach to multiresolution modeling"), restricted to vertex moves and local
// flips so the semi-regular connectivity is kept.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace srmesh
{

class SurfaceProjector;
struct StitchOptions;
struct StitchResult;

/// Feature lines of a mesh.
struct FeatureLines
{
  /// Polylines of input vertex ids, each from a corner to a corner (a closed loop without a
  /// corner is split into three open chains at arc-length thirds).
  std::vector<std::vector<int>> chains;
  std::vector<char> corner;      ///< per vertex: feature corner (feature valence != 2, or a sharp turn)
  std::vector<int> face_region;  ///< per face: smooth region (faces joined across non-feature edges)
  int num_regions = 0;
  int num_feature_edges = 0;
};

/// Detects the feature edges of `mesh`: interior edges whose faces' normals differ by more
/// than `angle_degrees`. Boundary edges are not features (the boundary is kept by the
/// stitcher anyway) but a feature vertex on the boundary is a corner. A feature vertex is a
/// corner where the feature graph has valence != 2 or turns by more than `corner_degrees`.
FeatureLines detect_features(const TriMesh& mesh, double angle_degrees = 45.0,
  double corner_degrees = 60.0);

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
  double split_ratio = 4.0 / 3.0;  ///< edges longer than this times the local target are split
  double collapse_ratio = 0.8;     ///< edges shorter than this times the target are collapsed
  int relax_iterations = 4;   ///< relaxation iterations after every round. Default 4.
  double relax_step = 0.5;    ///< relaxation step. Default 0.5.
};
struct FeatureOptions
{
  /// Enable the feature-preserving step. Default on.
  bool enabled = true;
  /// Dihedral angle (degrees between face normals) above which an input edge is a feature.
  /// Default 45.
  double angle = 45.0;
  /// Chains shorter than this many mean output edge lengths are ignored (noise on scans).
  /// Default 1.
  double min_chain_edges = 1.0;
  /// Chains of fewer input edges than this are ignored (isolated sharp edges of scans).
  /// Default 4.
  int min_chain_input_edges = 4;
  /// The output path of a chain may stay at most this many mean edge lengths from it.
  /// Default 1.5.
  double corridor = 1.5;
  /// Edge flips after the first relaxation improve triangles whose smallest angle is below
  /// max(this, StitchOptions::flips.max_min_angle) degrees. Default 30.
  double flip_angle = 30.0;
  /// The last vertex moves improve triangles whose smallest angle is below this. Default 30.
  double repair_angle = 30.0;
  /// Local remeshing of the band around the lines (remesh_feature_band); iterations = 0
  /// turns it off.
  FeatureBandOptions band;
};

/// The output's vertices constrained by the feature lines.
struct FeatureConstraints
{
  enum Kind : char
  {
    Smooth = 0,
    OnLine = 1,
    Corner = 2,
  };
  std::vector<char> kind;       ///< per output vertex
  std::vector<int> chain;       ///< per output vertex: chain of an OnLine vertex, else -1
  std::vector<int> region;      ///< per output vertex: input region it projects onto (-1 any)
  /// per OnLine vertex: its two neighbours along the line (-1 elsewhere)
  std::vector<std::array<int, 2>> line_neighbors;
  /// Output edges along the feature lines (never flipped).
  std::vector<std::array<int, 2>> line_edges;
  /// Target position of every Corner vertex (the input corner).
  std::vector<Vec3> corner_position;
  int chains_found = 0;         ///< chains reproduced by an output edge path
  int chains_skipped = 0;       ///< chains too short or without a path in their corridor
  bool any() const;
};

/// Projection of points onto the input's feature lines and smooth regions.
class FeatureProjector
{
public:
  FeatureProjector(const TriMesh& input, const FeatureLines& lines);
  ~FeatureProjector();
  const FeatureLines& lines() const { return *lines_; }
  const TriMesh& input() const { return *input_; }
  /// Closest point on chain `c`.
  Vec3 onto_chain(int c, const Vec3& p) const;
  /// Distance from p to chain `c`.
  double distance_to_chain(int c, const Vec3& p) const;
  /// Closest point on the faces of region `r` (all faces when r < 0); `normal` receives the
  /// unit normal of the face hit.
  Vec3 onto_region(int r, const Vec3& p, Vec3* normal = nullptr, int* face = nullptr) const;

private:
  const TriMesh* input_;
  const FeatureLines* lines_;
  std::vector<Vec3> face_normals_;
  std::vector<std::unique_ptr<ClosestPointQuery>> region_query_;
  std::unique_ptr<ClosestPointQuery> all_query_;
};

/// Picks output edge paths along the feature lines, moves their vertices onto the lines and
/// labels every vertex. `mesh` must already lie on the input surface.
FeatureConstraints constrain_to_features(TriMesh& mesh, const FeatureProjector& features,
  const FeatureOptions& options = {});

/// Tangential relaxation that respects `constraints`: corners stay, line vertices move along
/// their line, smooth vertices move in the tangent plane and back onto their region. A move that
/// flips a triangle is undone. Returns the number of rejected moves.
int relax_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& constraints, int iterations, double step,
  const std::vector<char>& fixed = {});

/// Edge flips that improve triangles whose smallest angle is below `max_min_angle` degrees;
/// never flips an edge joining two constrained vertices, and never creates an interior
/// vertex of valence < 4. Returns the number of flips.
int flip_with_features(TriMesh& mesh, const FeatureConstraints& constraints,
  double max_min_angle = 25.0, double min_gain = 1.0, int passes = 3);

/// Moves smooth vertices of triangles whose smallest angle is below `max_min_angle` to the best
/// of a few positions towards their neighbours' centroid (projected onto their region).
int optimize_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features,
  const FeatureConstraints& constraints, double max_min_angle = 20.0, int passes = 4);

/// A smooth vertex whose angle in a triangle over a line edge (a, b) exceeds `min_apex_angle`
/// degrees lies almost on the line: the edge is flipped away and the vertex joins the line
/// between a and b. Returns the number of such vertices.
int absorb_flat_apexes(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
  double min_apex_angle = 130.0);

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

/// How good a finished mesh is, in the terms of the project's acceptance targets: mean shape
/// quality (target >= 0.85), smallest angle (>= 10 degrees), share of triangles with a smallest
/// angle under 30 degrees (<= 2 %), the largest distance from an input vertex to the mesh
/// (<= 1.5 % of the input's bounding-box diagonal) and regular vertices (>= 70 %); `failures`
/// counts the targets missed.
struct FinishScore
{
  double mean_quality = 0;
  double min_angle = 0;
  double pct_under_30 = 0;
  double max_distance_pct = 0;
  double regular_pct = 0;
  int failures = 0;
};
FinishScore score_finish(const TriMesh& input, const TriMesh& mesh);
/// The feature-preserving finish is kept over the ordinary one when it misses fewer targets;
/// on a tie when its distance is 20 % smaller, not when it is 10 % larger, else when its mean
/// quality is not lower.
bool prefer_features(const FinishScore& feat, const FinishScore& plain);

/// The stitcher's last steps (relax, flip, relax, snap, repair) with feature constraints, for a
/// stitched mesh `out` already projected onto `input`. Returns false (and leaves `out`
/// untouched) when `input` has no feature line the output can follow; the caller then runs
/// its ordinary steps.
bool finish_with_features(TriMesh& out, const TriMesh& input, const SurfaceProjector& projector,
  const StitchOptions& options, StitchResult& result);

} // namespace srmesh
