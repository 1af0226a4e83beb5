// Refinement of a triangle mesh that does not move its surface: long edges are split at their
// midpoints and edges inside planar regions are flipped to Delaunay. Every new point lies on an
// input edge, so sharp creases, boundaries and the surface itself are kept exactly; the input's
// points stay the first points, with their ids. The remesher runs its segmentation and patch
// layout on this sampling, so that they do not inherit a coarse or sliver triangulation.
#pragma once

#include "mesh/tri_mesh.h"

#include <array>
#include <vector>

namespace srmesh
{

struct RefineOptions
{
  /// Edges longer than this are split (> 0).
  double max_edge = 0.0;
  /// An edge is flipped only when each of its two opposite corners lies within
  /// flatness x min(edge length, max_edge) of the other triangle's plane: exact on planar
  /// regions, a bounded deviation on curved slivers (which splitting alone would turn into a
  /// quadratic number of slivers). 0: exactly coplanar pairs only (to rounding).
  double flatness = 0.02;
  /// Splitting stops (RefinedMesh::budget_spent) once the mesh has this many points.
  long max_points = 20000000;
};

struct RefinedMesh
{
  TriMesh mesh;
  /// For each point after the input's: the two points of the edge it was inserted on (its
  /// midpoint); ids may be earlier inserted points.
  std::vector<std::array<int, 2>> parents;
  int splits = 0;            ///< edges split
  int flips = 0;             ///< Delaunay flips
  bool budget_spent = false; ///< max_points reached before every edge was short enough
};

/// Splits edges longer than options.max_edge at their midpoints, longest first, and after
/// each split flips the edges around the new point that fail the Delaunay test where the two
/// triangles are flat enough (Lawson's legalisation). Orientation is kept; an edge with more
/// than two triangles is split in each of them and never flipped. A mesh with no edge longer
/// than max_edge is returned as it is.
RefinedMesh refine_without_moving(const TriMesh& mesh, const RefineOptions& options);

/// Values per point of `refined` from values per input point: a midpoint gets the mean of its
/// parents' values.
std::vector<double> interpolate_to_refined(const RefinedMesh& refined,
  const std::vector<double>& values);

} // namespace srmesh
