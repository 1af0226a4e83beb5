// Closest point on a triangle mesh: an axis-aligned bounding-box tree over the triangles.
#pragma once

#include "mesh/tri_mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace srmesh
{

/// Closest point on triangle (a, b, c) to p; `bary` receives its barycentric coordinates.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
  Vec3* bary = nullptr);

/// Answers closest-point queries against a fixed set of triangles (a subset of a mesh's
/// faces, or all of them). The mesh must outlive the query object. Thread-safe for queries.
class ClosestPointQuery
{
public:
  struct Hit
  {
    Vec3 point = Vec3::Zero();
    Vec3 bary = Vec3::Zero(); ///< barycentric coordinates in the hit face
    int face = -1;            ///< index into the mesh's faces
    double distance2 = 0.0;
  };

  /// All faces of `mesh`.
  explicit ClosestPointQuery(const TriMesh& mesh);
  /// Only the listed faces of `mesh`.
  ClosestPointQuery(const TriMesh& mesh, std::vector<int> faces);

  /// Closest point on the surface. Throws ProcessingError when there are no triangles.
  Hit closest(const Vec3& p) const;
  /// Closest point searched no farther than sqrt(max_distance2); face = -1 when none.
  Hit closest_within(const Vec3& p, double max_distance2) const;

  /// Closest point on the triangles that face the way `normal` does (a positive dot product
  /// of their normal with it); face = -1 when none does. A thin part's other side is skipped.
  Hit closest_facing(const Vec3& p, const Vec3& normal) const;

  bool empty() const { return tree_->faces.empty(); }
  /// The mesh whose faces the query answers with.
  const TriMesh& mesh() const { return *mesh_; }

private:
  /// An inner node of the tree with the boxes of its two children, so a visit reads one record.
  /// A child >= 0 is an inner node, a child < 0 the leaf ~child of Tree::leaves.
  struct Inner
  {
    Vec3 lo[2], hi[2];
    int child[2];
  };
  struct Tree
  {
    std::vector<int> faces;              ///< face indices in leaf order
    std::vector<Face> corners;           ///< their corners, in the same order
    /// Their planes in the same order, in single precision: unit normal n and offset n.a (a
    /// corner; all 0 for a triangle of zero area). A triangle whose plane is
    /// farther from the query point than the best distance found plus a slack cannot be nearer,
    /// and is not measured. The slack, 1e-6 of the coordinates' magnitude (`reach`, the box's
    /// diagonal and the query point's), is far above the rounding of the stored planes.
    std::vector<std::array<float, 4>> planes;
    double reach = 0.0; ///< largest absolute coordinate of the box plus its diagonal
    std::vector<Inner> inner;
    std::vector<std::array<int, 2>> leaves; ///< range [begin, end) of faces per leaf
    int root = 0;                        ///< encoded like Inner::child
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< box of the root
  };
  struct Builder;
  struct Memo;
  static std::shared_ptr<const Tree> build(const TriMesh& mesh, std::vector<int> faces);
  /// Depth-first search for the closest point on the faces `accept(corners)` admits.
  template <class Accept>
  void search(const Vec3& p, Hit& best, const Accept& accept) const;

  const TriMesh* mesh_;
  std::shared_ptr<const Tree> tree_; ///< immutable, shared by copies and by the memo
};

} // namespace srmesh
