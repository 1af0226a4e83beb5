// Mesh quality statistics (the paper's Table 2, after Frey & Borouchaki [4]), two-sided
// surface distances (Hausdorff / RMS, Cignoni et al. "Metro" style sampling, the paper's [40])
// and the triangles folded against a reference surface.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

class ClosestPointQuery;

/// Shape quality of one triangle: Q = (6 / sqrt(3)) * inradius / longest edge, 1 for an
/// equilateral triangle, 0 for a degenerate one (zero area or zero longest edge).
double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c);

/// Smallest interior angle of a triangle in degrees (in [0, 60]). Angles are measured with
/// atan2(|u x v|, u . v), exact for slivers; a corner with a zero-length side counts as 0.
double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Default relative tolerance of degenerate_triangle().
constexpr double kDegenerateTolerance = 1e-12;

/// The one zero-area predicate of srmesh (`srmesh stats`, the remesher's repair and its output
/// check): |(b - a) x (c - a)| (twice the area) is at most tolerance * diag^2, `diag` the
/// bounding-box diagonal of the mesh.
inline bool degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c, double diag,
  double tolerance = kDegenerateTolerance)
{
  return (b - a).cross(c - a).norm() <= tolerance * diag * diag;
}

struct QualityOptions
{
  /// A triangle is degenerate (degenerate_triangle()) when twice its area is at most
  /// degenerate_tolerance * D^2, D the bounding-box diagonal of the mesh's points.
  double degenerate_tolerance = kDegenerateTolerance;
  /// Report progress through this callback (optional).
  ProgressCallback progress;
};

/// Per-triangle values and the whole-mesh statistics of `srmesh stats`.
struct QualityResult
{
  std::vector<double> quality;   ///< Q_t of every face
  std::vector<double> min_angle; ///< smallest angle of every face, degrees

  int vertices = 0;           ///< vertices used by at least one face
  int triangles = 0;          ///< faces
  double q_min = 0;           ///< min Q_t
  double q_avg = 0;           ///< mean Q_t (unweighted)
  double theta_min = 0;       ///< min over faces of the smallest angle, degrees
  double theta_min_avg = 0;   ///< mean over faces of the smallest angle, degrees
  double pct_theta_lt_30 = 0; ///< percent of faces whose smallest angle is < 30 degrees
  /// Percent of used vertices that are regular: valence 6 inside, valence 4 on a boundary
  /// (valence = number of distinct edge neighbours; boundary = on an edge with one face).
  double regular_vertex_pct = 0;
  int irregular_vertices = 0;  ///< used vertices that are not regular
  int boundary_loops = 0;      ///< Topology::boundary_loops() (split at pinched vertices)
  int nonmanifold_edges = 0;   ///< edges with three or more faces
  int euler = 0;               ///< V - E + F over used vertices
  int degenerate_triangles = 0; ///< see QualityOptions::degenerate_tolerance
};

/// Computes every per-face value and statistic. Throws InvalidInput on an invalid mesh.
QualityResult compute_quality(const TriMesh& mesh, const QualityOptions& options = {});

struct DistanceOptions
{
  /// Points sampled over each surface (area-weighted, deterministic), in addition to its
  /// vertices. 0 = automatic: clamp(4 * faces of the larger mesh, 50000, 1000000).
  int samples = 0;
  /// Worker threads for the closest-point queries (0 = all hardware threads).
  int threads = 0;
  ProgressCallback progress;
};

struct DistanceResult
{
  double reference_diagonal = 0; ///< bounding-box diagonal of the reference
  double hausdorff = 0;          ///< max(h(mesh->ref), h(ref->mesh)), model units
  double rms = 0;                ///< max of the two one-sided RMS distances, model units
  double hausdorff_mesh_to_ref = 0, hausdorff_ref_to_mesh = 0;
  double rms_mesh_to_ref = 0, rms_ref_to_mesh = 0;
  double hausdorff_pct_diag = 0; ///< 100 * hausdorff / reference_diagonal
  double rms_pct_diag = 0;       ///< 100 * rms / reference_diagonal
  int samples_mesh = 0, samples_ref = 0; ///< points measured from each side
  std::vector<char> folded;      ///< 1 for each face of the mesh folded against the reference
  int folded_triangles = 0;      ///< faces folded against the reference (folded_triangles())
  double folded_triangles_pct = 0; ///< 100 * folded_triangles / faces of the mesh
};

/// Two-sided distance between `mesh` and `reference`: points sampled over each surface (its
/// vertices plus `samples` area-weighted points) are projected onto the other surface. Also
/// counts the faces of `mesh` folded against `reference` (folded_triangles()).
/// Throws InvalidInput on an invalid mesh, InvalidParameter on negative counts.
DistanceResult compute_distance(const TriMesh& mesh, const TriMesh& reference,
  const DistanceOptions& options = {});

/// Faces of `mesh` folded against a reference surface: 1 where the face's normal is more than
/// 90 degrees from the normal of the reference triangle nearest to the face's centroid (their
/// dot product is negative), else 0. A face of zero area, or whose nearest reference triangle
/// has zero area, is not folded. `reference` answers closest-point queries on the reference;
/// `threads` workers share the faces (0 = all hardware threads). Independent of the input's
/// triangulation: a flat reference split any way folds the same faces.
std::vector<char> folded_triangles(const TriMesh& mesh, const ClosestPointQuery& reference,
  int threads = 1);

/// Whether face `f` of `mesh` is folded against the reference: the entry folded_triangles()
/// gives it.
bool face_folded_against(const TriMesh& mesh, int f, const ClosestPointQuery& reference);

/// The same test for the triangle (a, b, c), e.g. one an edit would make.
bool triangle_folded_against(const Vec3& a, const Vec3& b, const Vec3& c,
  const ClosestPointQuery& reference);

/// The number of 1 entries of folded_triangles().
int count_folded(const std::vector<char>& folded);

/// The sample points compute_distance() measures from: the vertices used by faces, then
/// `count` points distributed over the faces in proportion to their area (error diffusion
/// over the face order, low-discrepancy positions inside each face). Deterministic.
std::vector<Vec3> sample_surface(const TriMesh& mesh, int count);

} // namespace srmesh
