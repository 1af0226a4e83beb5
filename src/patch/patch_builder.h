// Stage 3: one polygon patch per segment (paper 3.1) as a conforming layout.
//
// The boundary of every segment is traced as the contour of the indicator of its label (it runs
// through the faces that carry the label and another one, crossing the edges with exactly one end
// in the segment). Corners sit where the neighbour along the contour changes (type III faces,
// each its own corner by default, see cluster_corners), arcs are the contour pieces between them and are shared
// by the two segments they separate. Mesh holes are closed by a virtual "outside" label per
// boundary loop, so segments on an open boundary get Boundary corners and arcs with right = -1.
// Short arcs are contracted, and patches with fewer than six corners get corners by the paper's
// median rule (largest gap first, index (k+1)/2 for odd k, k/2+1 for even k), added on the arc
// and so shared with the neighbour.
#pragma once

#include "mesh/tri_mesh.h"
#include "patch/patch_layout.h"
#include "segment/segmentation.h"

namespace srmesh
{

struct PatchOptions
{
  /// Target number of corners per patch for the median rule (paper: 6). Range 3..12.
  int target_corners = 6;
  /// Arcs shorter than this fraction of the median arc length are contracted to one corner when
  /// that keeps the layout valid (patch-geometry note: < 0.35 x median makes slivers). 0 = never.
  double merge_ratio = 0.35;
  /// Median rule: among the sides of a patch, prefer arcs whose neighbour also lacks corners (or
  /// the mesh boundary) before the largest gap; false = the paper's largest-gap order only.
  bool prefer_deficient_neighbors = true;
  /// Merge type III faces that share an edge into one corner before anything else (paper 2.3's
  /// "corner face" clusters). Off (default): every type III face is its own corner and adjacent
  /// ones are joined by one-point arcs, which the short-arc contraction then merges only where
  /// the layout stays valid (clustering can make a segment meet the same corner twice).
  bool cluster_corners = false;
  ProgressCallback progress;
};

/// Builds the patch layout of a segmented mesh. The mesh must be manifold and consistently
/// oriented; `seg.label` must satisfy the Segmentation invariants (every segment a disk).
/// Throws InvalidInput / InvalidParameter for bad input, ProcessingError when no valid layout can
/// be built (the message says why); never returns a layout whose control mesh is broken.
PatchLayout build_patches(const TriMesh& mesh, const Segmentation& seg,
  const PatchOptions& options = PatchOptions());

/// The control mesh of a layout: vertices = patch centres then corners (see
/// PatchLayout::center_vertex / corner_vertex), faces = fans (centre, c_i, c_{i+1}) per patch in
/// the patches' counter-clockwise order (face order: patch 0's sides, patch 1's sides, ...).
TriMesh control_mesh(const PatchLayout& layout);

/// Checks that the control mesh is manifold, consistently oriented and has the same Euler
/// characteristic, boundary loop count and component count as `mesh`; throws ProcessingError
/// with the reason otherwise.
void verify_layout(const TriMesh& mesh, const PatchLayout& layout);

} // namespace srmesh
