// Stage 3 data: one polygon patch per segment (paper 3.1), as a conforming layout: every patch
// side is an arc of the segment boundary shared with exactly one neighbour (or the mesh
// boundary), and both patches on an arc use the same two corners.
#pragma once

#include "mesh/tri_mesh.h"

#include <array>
#include <tuple>
#include <vector>

namespace srmesh
{

enum class CornerKind
{
  Junction = 0, ///< three or more segments meet (a type III face, or a cluster of them)
  Median = 1,   ///< added on an arc by the median rule (paper 3.1), shared by both patches
  Boundary = 2, ///< where the mesh boundary enters or leaves a segment
};

struct PatchCorner
{
  Vec3 position = Vec3::Zero(); ///< on the input surface
  CornerKind kind = CornerKind::Junction;
  int mesh_face = -1;           ///< input face the corner lies in (-1 if none)
  std::vector<int> segments;    ///< segments that have this corner
};

/// A piece of segment boundary between two corners, seen from segment `left` (the patch whose
/// counter-clockwise loop runs corner0 -> corner1); `right` is the neighbour (-1: mesh boundary).
struct PatchArc
{
  int corner0 = -1, corner1 = -1;
  int left = -1, right = -1;
  std::vector<Vec3> polyline; ///< points along the segment boundary, corner0 ... corner1
};

struct PatchSide
{
  int corner0 = -1, corner1 = -1; ///< in this patch's counter-clockwise order
  int arc = -1;                   ///< index into PatchLayout::arcs
  bool reversed = false;          ///< true when this patch runs the arc corner1 -> corner0
  int neighbor = -1;              ///< segment across the side, -1 on the mesh boundary
};

struct Patch
{
  int segment = -1;
  int site_vertex = -1;          ///< input vertex of the site (the patch centre)
  Vec3 center = Vec3::Zero();
  std::vector<PatchSide> sides;  ///< counter-clockwise; sides[i].corner1 == sides[i+1].corner0
  int original_corners = 0;      ///< corners before the median rule
};

struct PatchLayout
{
  std::vector<PatchCorner> corners;
  std::vector<PatchArc> arcs;
  std::vector<Patch> patches; ///< patches[s].segment == s

  int num_control_vertices() const
  {
    return static_cast<int>(patches.size() + corners.size());
  }
  /// Control-mesh vertex of patch s's centre: s; of corner c: patches.size() + c.
  int center_vertex(int s) const { return s; }
  int corner_vertex(int c) const { return static_cast<int>(patches.size()) + c; }
};

/// Where a refined vertex sits on the base mesh (the control mesh of the layout): up to three
/// control-mesh vertices (PatchLayout::center_vertex / corner_vertex, ascending, -1 unused) with
/// integer weights summing to 2^L, the vertex's dyadic barycentric coordinates on its fan
/// triangle. A vertex inside a fan triangle (three weights) also names its patch (redundant
/// while the centre is one of its vertices, which only that patch has; it keeps the key unique
/// should a base triangle ever lack a centre); one on a base edge or vertex does not (both
/// patches of an arc give it the same coordinate). This is what identifies a vertex across the
/// levels of the semi-regular hierarchy (remesh/hierarchy.h).
struct BaseCoordinate
{
  std::array<int, 3> vertex{ { -1, -1, -1 } };
  std::array<int, 3> weight{ { 0, 0, 0 } };
  int segment = -1;
  bool operator<(const BaseCoordinate& o) const
  {
    return std::tie(vertex, weight, segment) < std::tie(o.vertex, o.weight, o.segment);
  }
  bool operator==(const BaseCoordinate& o) const
  {
    return vertex == o.vertex && weight == o.weight && segment == o.segment;
  }
};

/// The coordinate of weights `weight` on control vertices `vertex`: zero weights dropped, the
/// rest by ascending vertex; `segment` kept only when three weights remain.
inline BaseCoordinate make_base_coordinate(
  const std::array<int, 3>& vertex, const std::array<int, 3>& weight, int segment)
{
  BaseCoordinate b;
  int k = 0;
  for (int j = 0; j < 3; ++j)
  {
    if (weight[j] > 0)
    {
      // Insertion into the sorted prefix (three entries at most).
      int i = k++;
      for (; i > 0 && b.vertex[i - 1] > vertex[j]; --i)
      {
        b.vertex[i] = b.vertex[i - 1];
        b.weight[i] = b.weight[i - 1];
      }
      b.vertex[i] = vertex[j];
      b.weight[i] = weight[j];
    }
  }
  b.segment = k == 3 ? segment : -1;
  return b;
}

/// One fitted, refined patch (paper 3.2): the patch fan Loop-subdivided L times, at its fitted
/// limit positions. Boundary vertices carry where they sit on the layout, so the stitcher can
/// match them with the neighbour's.
struct Submesh
{
  int segment = -1;
  TriMesh mesh;                 ///< sides.size() * 4^L triangles, oriented like the input
  std::vector<int> corner;      ///< per vertex: layout corner id, or -1
  std::vector<int> arc;         ///< per vertex: arc id for non-corner boundary vertices, or -1
  std::vector<int> arc_param;   ///< per vertex on an arc: 1 .. 2^L - 1 from the arc's corner0
  std::vector<double> fit_error; ///< RMS distance / bbox diagonal after each fitting iteration
  std::vector<BaseCoordinate> base; ///< per vertex: its place on the base mesh
};

} // namespace srmesh
