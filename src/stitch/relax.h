// Tangential relaxation that keeps the connectivity: every vertex moves towards the centroid of
// its neighbours within the tangent plane of the input surface, then back onto the input
// surface (interior vertices) or the input's boundary curves (boundary vertices). This is the
// final step of stitching (see README, "Stitching"): it improves triangle shapes without
// changing valences, so the semi-regular structure is kept.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"

#include <memory>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace srmesh
{

/// The input surface, prepared once for projections: closest point on its triangles and on
/// its boundary edges, and its face normals.
class Topology;

/// Key of the undirected edge (a, b): (max << 32) | min.
std::uint64_t edge_key(int a, int b);

/// The two vertices joined to each boundary vertex by boundary edges (-1 where there are none;
/// a vertex with more than two boundary edges keeps the last two seen).
std::vector<std::array<int, 2>> boundary_neighbors(const Topology& topo);

/// Adjacency for the passes that flip edges and keep it up to date as they go: every edge
/// (edge_key) -> its faces {f, g} (g = -1 on a boundary edge, -2 when the edge has three or more
/// faces: never flipped), and the valence (number of distinct edges) of every vertex.
struct FlipAdjacency
{
  std::unordered_map<std::uint64_t, std::array<int, 2>> edge_faces;
  std::vector<int> valence;
};
FlipAdjacency flip_adjacency(const TriMesh& mesh);

class SurfaceProjector
{
public:
  explicit SurfaceProjector(const TriMesh& surface);
  ~SurfaceProjector();

  struct Projection
  {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ(); ///< unit normal of the face hit (input orientation)
    int face = -1;
  };
  Projection onto_surface(const Vec3& p) const;
  /// Closest point on the input's boundary edges; `ok` false when the input is closed.
  Vec3 onto_boundary(const Vec3& p, bool* ok = nullptr) const;
  bool has_boundary() const { return boundary_query_ != nullptr; }
  const TriMesh& surface() const { return *surface_; }

private:
  const TriMesh* surface_;
  std::vector<Vec3> face_normals_;
  ClosestPointQuery surface_query_;
  TriMesh boundary_edges_; ///< each boundary edge (a, b) stored as a degenerate triangle (a, b, b)
  std::unique_ptr<ClosestPointQuery> boundary_query_;
};

struct RelaxOptions
{
  /// Number of relaxation sweeps (0 disables; default 10).
  int iterations = 10;
  /// Fraction of the way to the tangential target moved per sweep (0, 1]; default 0.5.
  double step = 0.5;
  /// Vertices that must not move (e.g. none by default); size 0 or mesh size.
  std::vector<char> fixed;
  ProgressCallback progress;
};

struct RelaxResult
{
  int moves_rejected = 0; ///< moves undone because they would have flipped a triangle
};

struct FlipOptions
{
  /// Only triangles whose smallest angle is below this (degrees) are looked at. Default 25.
  double max_min_angle = 25.0;
  /// A flip must raise the smaller of the two triangles' smallest angles by this (degrees).
  double min_gain = 1.0;
  /// Passes over the bad triangles (default 3).
  int passes = 3;
  /// Extra gain (degrees) a flip needs per unit it adds to the valence deviation sum
  /// |valence - 6| (boundary |valence - 4|) of its four vertices. Default 0 (not used).
  double valence_penalty = 0.0;
  /// When set, a flip may not make the new edge run farther from this surface (largest
  /// distance of its points at 1/4, 1/2, 3/4) than max(`max_error`, the old edge's).
  const SurfaceProjector* surface = nullptr;
  double max_error = 0.0;
  /// At most this many flips in all (worst triangles first); -1: no limit (default).
  int max_flips = -1;
};

/// Flips interior edges of badly shaped triangles when the flip raises the smallest angle of
/// the pair (a local Delaunay improvement): the edge opposite the triangle's largest angle,
/// never creating an interior vertex of valence < 4 (boundary: < 3), a duplicate edge, or a fold (the new triangles
/// must face the way the old ones did). Changes the connectivity only where triangles are bad,
/// so regularity is kept almost everywhere. Returns the number of flips.
int flip_bad_edges(TriMesh& mesh, const FlipOptions& options = {});

/// Removes the faces f with drop[f] set (faces past the end of `drop` stay), keeping the order
/// of the rest; `face_data` (one entry per face, optional) follows. Points are left as they are.
void remove_faces(TriMesh& mesh, const std::vector<char>& drop, std::vector<int>* face_data);

/// An interior vertex lying almost on a boundary edge (its angle in the triangle over that edge
/// above `min_apex_angle` degrees) makes a sliver no flip can remove (boundary edges never flip):
/// the triangle is dropped, so the vertex joins the boundary, and the vertex is moved onto the
/// input's boundary. One face and one edge fewer: the Euler characteristic and the boundary loops
/// are kept. Likewise an ear (a boundary vertex with a single triangle and an angle there above
/// `min_apex_angle`) is dropped with its tip, and the vertices are renumbered. `face_data` (one
/// value per face, optional) follows the faces. Returns the number of triangles dropped.
int absorb_boundary_apexes(TriMesh& mesh, const SurfaceProjector& surface,
  double min_apex_angle = 150.0, std::vector<int>* face_data = nullptr);

/// Moves the vertices of triangles whose smallest angle is below `max_min_angle` (degrees) to
/// the position, among candidates between the vertex and the centroid of its neighbours
/// (projected onto the surface), that maximises the smallest angle of its triangles; keeps the
/// connectivity. Boundary vertices are left alone. Returns the number of vertices moved.
int optimize_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  double max_min_angle = 20.0, int passes = 4);

struct RepairOptions
{
  /// Triangles whose smallest angle is below this (degrees) are repaired. Default 30 (the
  /// acceptance bound of issue 5 counts triangles under 30 degrees).
  double target_angle = 30.0;
  /// Rounds of (vertex moves, then valence-aware flips). Default 6.
  int rounds = 6;
  /// Edge flips between the vertex moves. A flip must raise the smaller smallest angle of
  /// the pair by `flip_gain` degrees plus `valence_penalty` degrees per unit it adds to the
  /// valence deviation sum |valence - 6| (boundary: |valence - 4|) of its four vertices, so
  /// flips among regular vertices are only taken for very bad triangles. Defaults 1 and 6.
  bool flips = true;
  double flip_gain = 1.0;
  double valence_penalty = 6.0;
  /// Vertices that must not move (e.g. snapped onto missed input points); size 0 or mesh size.
  std::vector<char> fixed;
  /// When > 0, a `fixed` vertex may still shift this far (fraction of its mean edge length)
  /// per round in the tangent plane, without projection onto the surface. Default 0.
  double fixed_radius = 0.0;
  /// Flips may not make an edge run farther than this from the input (fraction of the
  /// input's bounding-box diagonal) unless the old one did. Default 0.004 (see FlipOptions).
  double max_edge_error = 0.004;
  /// When a triangle is still under this (degrees) after the rounds, more rounds follow with
  /// `fixed` ignored, no valence penalty and no edge-error bound, towards min(target,
  /// floor + 5). Default 12 (issue 5 requires 10). 0 disables.
  double floor_angle = 12.0;
  /// Flips in all, at most this fraction of the vertex count (at least 10): a mesh with many
  /// bad triangles (CAD creases) keeps its regularity. Default 0.01.
  double max_flip_fraction = 0.01;
  /// Vertices whose triangles' normals differ by more than this (degrees) lie on a sharp
  /// crease and are not moved. Default 60; 0 disables.
  double crease_angle = 60.0;
};

struct RepairResult
{
  int moves = 0;        ///< accepted vertex moves
  int flips = 0;        ///< edges flipped
  int bad_before = 0;   ///< triangles under target_angle before
  int bad_after = 0;    ///< and after
  double min_angle_before = 180.0;
  double min_angle_after = 180.0;
  bool floor_rounds_used = false; ///< the last-resort rounds ran
};

/// Local repair of badly shaped triangles, meant as the very last step: every vertex of a
/// triangle whose smallest angle is below `target_angle` moves, by a pattern search in the
/// tangent plane of the input surface (boundary vertices: along the input boundary), to the
/// position that minimises sum max(0, target - smallest angle)^2 over its triangles without
/// lowering their smallest angle or folding a triangle against the surface; rounds of moves
/// alternate with valence-aware flips (see RepairOptions). The moved vertex is projected onto
/// the input, so the approximation error hardly changes. Deterministic.
RepairResult repair_bad_triangles(TriMesh& mesh, const SurfaceProjector& surface,
  const RepairOptions& options = {});

/// Relaxes `mesh` in place against `surface`. Boundary vertices of `mesh` slide along the
/// input's boundary. Deterministic (Gauss-Seidel order = vertex order).
RelaxResult relax_on_surface(TriMesh& mesh, const SurfaceProjector& surface,
  const RelaxOptions& options = {});

} // namespace srmesh
