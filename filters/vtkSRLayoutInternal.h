// Encoding of the patch layout and the fitted submeshes as vtkPolyData arrays (private to the
// module: not wrapped). The encodings round-trip exactly (points stored as doubles).
//
// Layout polydata (output of vtkSRPatchBuilder):
// - points: patch centres (P), then corners (C), then every arc's polyline points in arc order;
// - point arrays: PatchCenter (segment of a centre point, else -1), SiteVertexId (input vertex of
//   a centre point, else -1), CornerId / CornerKind (0 Junction, 1 Median, 2 Boundary) /
//   CornerMeshFace for corner points (else -1), ArcId / ArcPointIndex for polyline points
//   (else -1);
// - cells: first one line cell per arc (its polyline points, corner0 ... corner1), then the fan
//   triangles (centre, c_i, c_{i+1}) of patch 0, 1, ... in counter-clockwise side order;
// - cell arrays: SegmentId (triangles: the patch; lines: -1), SideIndex (triangles: position in
//   the patch's side list; lines: -1), ArcId (both), ArcReversed (triangles: 1 when the patch runs
//   the arc corner1 -> corner0; lines: 0), ArcLeft / ArcRight (lines and triangles: the arc's);
// - field arrays: OriginalCorners (per patch: corners before the median rule).
// PatchCorner::segments is rebuilt from the patches (sorted).
//
// Submesh polydata (output of vtkSRSubdivisionFit): every submesh's points and triangles in
// segment order; cell array SegmentId; point arrays SegmentId, CornerId, ArcId, ArcParam (-1
// where not applicable); field arrays FitError (the whole fit: after each iteration, the RMS
// over all submeshes of their errors weighted by their vertex counts, a segment that stopped
// keeping its last value; FitError[0] is the error before the first iteration; non-increasing),
// SegmentFitError (all iterations of segment 0, then 1, ...) and SegmentFitErrorOffsets
// (num_segments + 1 entries: segment s has SegmentFitError[Offsets[s] .. Offsets[s+1])).
#pragma once

#include "patch/patch_layout.h"
#include "segment/segmentation.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace srmesh
{
namespace bridge
{

/// Segmentation from a segmented polydata: point array SegmentId, field array SiteVertexId,
/// optional point array GeodesicDistance. Throws InvalidInput when an array is missing.
Segmentation segmentation_from_polydata(vtkPolyData* input);

vtkSmartPointer<vtkPolyData> layout_to_polydata(const PatchLayout& layout);
/// Throws InvalidInput when an array is missing or inconsistent.
PatchLayout layout_from_polydata(vtkPolyData* data);

vtkSmartPointer<vtkPolyData> submeshes_to_polydata(const std::vector<Submesh>& submeshes);
/// The FitError series of the whole fit (see above).
std::vector<double> whole_fit_error(const std::vector<Submesh>& submeshes);
/// Throws InvalidInput when an array is missing or inconsistent.
std::vector<Submesh> submeshes_from_polydata(vtkPolyData* data);

} // namespace bridge
} // namespace srmesh
