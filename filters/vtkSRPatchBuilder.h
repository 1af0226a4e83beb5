/**
 * @class   vtkSRPatchBuilder
 * @brief   one polygon patch per segment (paper 3.1) as a conforming layout
 *
 * Stage 3 of srmesh. Input: a segmented triangle mesh (manifold, consistently oriented) with the
 * point array `SegmentId` (segment of every vertex) and the field array `SiteVertexId` (site
 * vertex of every segment); an optional point array `GeodesicDistance` (geodesic distance of each vertex
 * to its own site) places the boundary points where the two distance fields balance.
 *
 * The boundary of every segment is traced as the contour of its label; corners sit where the
 * neighbour changes (type III faces), arcs between corners are shared by the two
 * segments they separate (or the mesh boundary: Boundary corners where it enters and leaves a
 * segment). Arcs shorter than MergeRatio x the median arc are contracted; patches with fewer than
 * TargetCorners corners get corners on their sides by the paper's median rule (largest gap first,
 * index (k+1)/2 for odd k, k/2+1 for even k); such a corner is shared with the neighbour.
 *
 * Output: the control mesh (points: patch centres, then corners, then the arc polylines' points)
 * with the fan triangles (centre, c_i, c_{i+1}) of every patch and one line cell per arc, and
 * every layout field as arrays (see vtkSRLayoutInternal.h): cell arrays SegmentId, SideIndex,
 * ArcId, ArcReversed, ArcLeft, ArcRight; point arrays PatchCenter, SiteVertexId, CornerId,
 * CornerKind (0 junction, 1 median, 2 boundary), CornerMeshFace, ArcId, ArcPointIndex; field
 * array OriginalCorners.
 *
 * Missing arrays, a non-manifold input or a layout that cannot be built: an error is reported
 * and the filter returns 0.
 */
#ifndef vtkSRPatchBuilder_h
#define vtkSRPatchBuilder_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SRMESHFILTERS_EXPORT vtkSRPatchBuilder : public vtkPolyDataAlgorithm
{
public:
  static vtkSRPatchBuilder* New();
  vtkTypeMacro(vtkSRPatchBuilder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Corners every patch should have after the median rule (paper: 6). Range 3..12, default 6.
   */
  vtkSetClampMacro(TargetCorners, int, 3, 12);
  vtkGetMacro(TargetCorners, int);
  ///@}

  ///@{
  /**
   * Arcs shorter than this fraction of the median arc length are contracted into one corner
   * when the layout stays valid. Range 0..0.95 (0 = never), default 0.35.
   */
  vtkSetClampMacro(MergeRatio, double, 0.0, 0.95);
  vtkGetMacro(MergeRatio, double);
  ///@}

  ///@{
  /**
   * Median rule: add corners first on arcs whose neighbour also lacks corners (pairs the
   * deficits, since an added corner is shared); off = the paper's largest-gap order only.
   * Default on.
   */
  vtkSetMacro(PreferDeficientNeighbors, bool);
  vtkGetMacro(PreferDeficientNeighbors, bool);
  vtkBooleanMacro(PreferDeficientNeighbors, bool);
  ///@}

protected:
  vtkSRPatchBuilder();
  ~vtkSRPatchBuilder() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetCorners;
  double MergeRatio;
  bool PreferDeficientNeighbors;

private:
  vtkSRPatchBuilder(const vtkSRPatchBuilder&) = delete;
  void operator=(const vtkSRPatchBuilder&) = delete;
};

#endif
