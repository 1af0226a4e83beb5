// The local isotropic remeshing the two band passes share (remesh_feature_band next to the
// feature lines, remesh_bad_regions around the bad triangles): rounds of splits, collapses and
// valence flips on a band of vertices, every change through one EdgeMesh. Internal to the
// stitching passes.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"
#include "stitch/edit_mesh.h"
#include "stitch/feature_band.h"
#include "stitch/feature_constraints.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace srmesh
{

class SurfaceProjector;
class InputRim;

// The input points each output face is nearest to, so an edit can be refused when it would
// leave one of them farther from the output than it was (and than a tolerance): the shape the
// earlier passes fitted stays.
class InputGuard
{
public:
  // `points` are sampled on the surface `input` answers closest-point queries for.
  InputGuard(const std::vector<Vec3>& points, const ClosestPointQuery& input);

  // Assigns the input points within `radius` of a face of `mesh` with a vertex in `band` to
  // the nearest such face; points farther away cannot be affected by the band's edits.
  void assign(const TriMesh& mesh, const std::vector<char>& band, double radius);

  // True when every point owned by `old_faces` of `m` stays within max(its distance to them,
  // tol) of `new_triangles` (corner positions given), and no more of the new triangles than of
  // the old ones are folded against the input (normal opposite to that of the input triangle
  // nearest to the centroid). With `same_faces`, new_triangles[i] is old_faces[i] with a corner
  // moved, and a triangle that turns by less than 30 degrees is taken to keep its side of the
  // input without a lookup (relax_on_surface's own facing test covers what that misses).
  bool keeps(const TriMesh& m, const std::vector<int>& old_faces,
    const std::vector<std::array<Vec3, 3>>& new_triangles, double tol,
    bool same_faces = false) const;

  // The edits of a round keep the ownership up to date: a face a split appends owns what its
  // parent did (the points are measured against both halves), a collapse hands the points of
  // the faces it kills to those that stay.
  void inherit(int face, int parent);
  void hand_over(int from, const std::vector<int>& to);

private:
  int folded(const std::array<Vec3, 3>& t) const;

  const std::vector<Vec3>& points_;
  const ClosestPointQuery& input_;
  std::vector<std::vector<int>> owned_;
};

/// FeatureBandOptions::boundary_tolerance in the units of `surface` (a fraction of its
/// bounding-box diagonal): how far a new boundary edge, or an input point a boundary edit
/// leaves, may be from the input's rim.
double rim_tolerance(const FeatureBandOptions& options, const SurfaceProjector& surface);

/// What one round of a BandRemesher did.
struct BandRound
{
  int splits = 0;
  int collapses = 0;
  int flips = 0;
  int changes() const { return splits + collapses + flips; }
};

// The band remeshing of one round on `mesh`: the band is the `seeds` vertices (by default the
// constrained ones) and options.rings rings around them, without boundary vertices unless
// edit_boundary was called. Line edges are split into line edges; a line vertex only collapses
// onto a neighbour along its line; corners never go. With a `guard` (remesh_bad_regions passes one
// when FeatureBandOptions::guard_tolerance > 0), collapses and flips keep the input points near
// (guard_tolerance, flip_guard_tolerance) and splits and collapses keep its ownership. compact()
// renumbers the mesh and everything that follows it (fc, targets, the per-vertex `flags`, face
// data).
class BandRemesher
{
public:
  BandRemesher(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
    const FeatureBandOptions& options, std::vector<int>* face_data, std::vector<double>& target,
    const std::vector<char>* seeds = nullptr, std::vector<char>* flags = nullptr,
    InputGuard* guard = nullptr);

  /// With FeatureBandOptions::boundary_edits and an input with a boundary: boundary edges are
  /// split (the new vertex on the input's boundary) and collapsed along the boundary (a loop
  /// keeps three vertices or more), interior vertices collapse onto boundary ones and interior
  /// edges with boundary ends flip. Otherwise boundary vertices are never edited.
  /// A boundary edge that cuts across the input's rim (farther than `tolerance`, absolute:
  /// rim_tolerance()) is split too, at the rim vertex `rim` finds farthest from it (else at the
  /// rim point nearest its middle).
  void edit_boundary(const SurfaceProjector& surface, const InputRim& rim, double tolerance);

  int band_size() const { return static_cast<int>(std::count(band_.begin(), band_.end(), 1)); }
  /// Per vertex: in the band (boundary vertices included; edited only after edit_boundary).
  const std::vector<char>& band() const { return band_; }

  int split_long();

  int collapse_short();

  int flip_valence();

  // One round: the long edges split, the short ones collapsed, then up to `flip_passes` passes
  // of valence flips (until one flips nothing).
  BandRound run_round(int flip_passes);

  // Renumbers the mesh without dead faces and unused vertices; fc, the targets and the face
  // data follow.
  void compact();

private:
  bool constrained(int v) const { return fc_.kind[v] != FeatureConstraints::Smooth; }
  bool in_band(int v) const { return band_[v] != 0 && (boundary_ || !em_.boundary(v)); }
  bool boundary_edge(int a, int b) const;
  // The vertices of x's boundary loop, counted up to `limit`; 0 when a vertex on the way has
  // other than two boundary edges.
  int boundary_loop_size(int x, int limit) const;
  // The split of the boundary edge (a, b) at a new boundary vertex.
  bool split_boundary(int a, int b);
  // Whether the segment [p, q] stays within boundary_tolerance_ of the input's boundary.
  bool near_boundary(const Vec3& p, const Vec3& q) const;
  // Whether the centroid and edge midpoints of `t` lie within boundary_tolerance_ of the input:
  // a triangle at the boundary may not span a hole (the input guard only sees input points).
  bool over_input(const std::array<Vec3, 3>& t) const;
  double edge_target(int a, int b) const { return 0.5 * (target_[a] + target_[b]); }


  // The band: the seed vertices (by default the constrained ones) and `rings` rings around.
  void mark_band(const std::vector<char>* seeds);

  // Line vertex z (if it is one) has `to` instead of `from` as its neighbour along the line.
  void relink(int z, int from, int to);

  // Region of a new smooth vertex at p between a and b.
  int region_between(int a, int b, const Vec3& p) const;

  bool split(int a, int b);

  // Collapses x into y (y stays where it is).
  bool collapse(int x, int y);

  bool flip(int a, int b);

  EdgeMesh em_;
  const FeatureProjector& fp_;
  FeatureConstraints& fc_;
  const FeatureBandOptions& o_;
  std::vector<int>* face_data_;
  std::vector<double>& target_;
  std::vector<char>* flags_; ///< per vertex, renumbered and extended (0) with the mesh

  InputGuard* guard_;
  const SurfaceProjector* boundary_ = nullptr; ///< set by edit_boundary
  const InputRim* rim_ = nullptr;              ///< set by edit_boundary
  double boundary_tolerance_ = 0.0;            ///< absolute, set by edit_boundary
  std::unordered_set<std::uint64_t> line_;
  std::vector<char> band_;
  std::vector<int> nx_, ny_;
};

} // namespace srmesh
