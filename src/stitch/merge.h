// The fitted submeshes joined into one mesh: shared sides merged on their mid-curve, or the
// paper's Q/R strips and corner faces between them (paper section 4).
#pragma once

#include "patch/patch_layout.h"

#include <vector>

namespace srmesh
{

enum class StitchMode
{
  /// Both submesh boundaries of a shared arc are brought onto their mid-curve and the matched
  /// vertices merged (the layout is conforming, so every strip has L1 == L2 and the Q/R rule
  /// degenerates to merging). Watertight, no strip triangles: the default.
  MergeMidCurve = 0,
  /// The paper's letter: submesh boundaries stay apart; each strip S1S2S3S4 is triangulated by
  /// the Q/R rule (direct, between and remained faces, eq. 9-10) and the holes left at the
  /// corners are closed by corner faces. Kept for comparison: it makes slivers (README).
  PaperStrips = 1,
};

struct MergeResult
{
  TriMesh mesh;
  std::vector<int> face_segment;  ///< segment of each face (-1 for strip and corner faces)
  int merged_vertices = 0;        ///< submesh vertices merged with a neighbour's
  int strip_faces = 0;            ///< faces made by the Q/R rule
  int corner_faces = 0;           ///< faces closing the holes at corners
  /// Per vertex: its place on the base mesh (Submesh::base), when every submesh has one and the
  /// merged copies agree (MergeMidCurve only); empty otherwise.
  std::vector<BaseCoordinate> base;
};

/// Joins the submeshes in the way `mode` says; vertex positions are the mean of the submesh
/// vertices merged into them. Throws InvalidInput without submeshes and ProcessingError when
/// the submeshes do not fit together.
MergeResult merge_submeshes(const PatchLayout& layout, const std::vector<Submesh>& submeshes,
  StitchMode mode);

/// Triangulates the strip between polyline `a` (a submesh boundary, S1 -> S2) and polyline `b`
/// (the neighbour's boundary, with b[0] at the S1 end) by the paper's Q/R rule:
/// Q = floor(max(L1,L2) / min(L1,L2)), R = max mod min (L = vertex counts); every vertex of the
/// shorter side heads Q "direct" faces on successive edges of the longer side, "between" faces
/// fill the gaps, the last vertex heads the R - 1 "remained" faces. Every edge of both sides is
/// used by exactly one triangle, (L1 - 1) + (L2 - 1) triangles in all. Triangles use the edges
/// of `a` in the direction b -> ... (a[i+1], a[i]) i.e. opposite to a's own direction, so a strip
/// glues to a submesh that runs a[i] -> a[i+1].
std::vector<Face> qr_strip(const std::vector<int>& a, const std::vector<int>& b);

} // namespace srmesh
