// Passes on the output's boundary: slivers over boundary edges are dropped, boundary edges that
// cut across a hole of the input are split on the input's rim.
#pragma once

#include "mesh/tri_mesh.h"

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace srmesh
{

class SurfaceProjector;

struct BoundaryApexOptions
{
  /// A triangle over a boundary edge whose apex angle exceeds this (degrees) is dropped.
  /// Default 150.
  double min_apex_angle = 150.0;
  /// Passes (each drops at most one triangle per vertex). Default 4.
  int passes = 4;
};

/// An interior vertex lying almost on a boundary edge (its angle in the triangle over that edge
/// above `min_apex_angle` degrees) makes a sliver no flip can remove (boundary edges never flip):
/// the triangle is dropped, so the vertex joins the boundary, and the vertex is moved onto the
/// input's boundary. One face and one edge fewer: the Euler characteristic and the boundary loops
/// are kept. Likewise an ear (a boundary vertex with a single triangle and an angle there above
/// `min_apex_angle`) is dropped with its tip, and the vertices are renumbered. `face_data` (one
/// value per face, optional) follows the faces. Up to `passes` passes (one triangle per vertex
/// and pass). Returns the number of triangles dropped.
int absorb_boundary_apexes(TriMesh& mesh, const SurfaceProjector& surface,
  const BoundaryApexOptions& options = {}, std::vector<int>* face_data = nullptr);

/// The input's boundary loops, for the search of the rim vertex an output boundary edge (a
/// chord) cuts across.
class InputRim
{
public:
  explicit InputRim(const SurfaceProjector& surface);

  /// The input rim between the loop vertices nearest a and b (on one loop, the shorter way
  /// round): its vertex farthest from the segment [a, b], when farther than `tau` (else -1).
  int farthest_vertex(const Vec3& pa, const Vec3& pb, double tau) const;

private:
  // The loop vertex nearest the input boundary point closest to p; the first in loop order on
  // a tie (coincident copies of a split vertex lie on different loops). A search in a grid of
  // the loop vertices.
  int nearest_loop_vertex(const Vec3& p) const;
  static double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b);
  Eigen::Vector3i cell_of(const Vec3& p) const;
  static std::uint64_t cell_key(const Eigen::Vector3i& c);

  const SurfaceProjector& surface_;
  const TriMesh& input_;
  std::vector<std::vector<int>> loops_;
  std::vector<std::pair<int, int>> where_; ///< per input vertex: its loop and place in it
  double cell_ = 1.0;
  Vec3 origin_ = Vec3::Zero();
  Eigen::Vector3i cells_ = Eigen::Vector3i::Ones(); ///< the grid's extent in cells
  /// Per cell: (order in the loops, vertex) of the loop vertices in it.
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> grid_;
};

struct HoleChordOptions
{
  /// A boundary edge whose middle lies farther than this from the input's boundary (fraction
  /// of the input's bounding-box diagonal) is a chord across a hole. Default 0.004 (0.4 %).
  /// 0 disables.
  double threshold = 0.004;
  /// Both halves of a split keep a smallest angle of at least this (degrees). Default 12.
  double min_angle = 12.0;
  /// Passes (each handles at most one edge per face). Default 2.
  int passes = 2;
};

/// Boundary edges that cut across a hole of the input (a chord of a round hole: the edge's middle
/// farther than `threshold` x the input's bounding-box diagonal from the input's boundary). The
/// input rim between the input boundary vertices nearest the edge's ends (the shorter way round)
/// is searched for its vertex farthest from the edge, and
/// - when the triangle's centroid lies over the hole (farther than `threshold` from the input,
///   which lies beside it: more than 45 degrees from the triangle's normal, where under a curved
///   part of the input it lies along the normal; whichever arc the edge cuts off) and
///   its apex is not on the boundary, the triangle goes and its apex moves onto the input's
///   boundary, when its other triangles keep their orientation and a smallest angle of
///   min(`min_angle`, before);
/// - when the triangle's apex already sits there, the triangle goes (it covers part of the hole;
///   the apex joins the boundary: one face and one edge fewer, Euler characteristic and loops
///   kept), unless the apex is on the boundary already;
/// - otherwise the edge is split at that rim vertex, when both halves face the way the triangle
///   did and keep a smallest angle of `min_angle` degrees (the new vertex and face are appended).
/// At most one edge per face and pass, up to `passes` passes; `face_data` follows. Returns the
/// number of splits and triangles dropped.
int split_far_boundary_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const HoleChordOptions& options = {}, std::vector<int>* face_data = nullptr);

} // namespace srmesh
