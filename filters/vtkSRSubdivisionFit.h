/**
 * @class   vtkSRSubdivisionFit
 * @brief   SDM Loop-subdivision surface fitting of every patch (paper 3.2)
 *
 * Stage 4 of srmesh. Input port 0: the patch layout from vtkSRPatchBuilder; input port 1: the
 * segmented mesh (point array SegmentId, field array SiteVertexId). For every patch
 * (independently, on NumberOfThreads threads; the result does not depend on it): the segment is
 * normalised into [0,1]^3, the patch fan is Loop-refined Levels times with OpenSubdiv (corners
 * infinitely sharp, sharp boundary), and the interior control points minimise the squared
 * distance energy (Wang, Pottmann & Liu 2006) of the limit points to the segment, with
 * tangent weight TangentWeight and membrane fairness Fairness, for at most MaxIterations
 * iterations (stopping when the improvement is below Tolerance). The side control points are
 * fitted once per arc so the boundary limit points interpolate the arc polyline at uniform arc
 * length: both submeshes of an arc have the same boundary vertices.
 *
 * Output: all submeshes (each: corners x 4^Levels triangles at their limit positions) in one
 * polydata: cell array SegmentId; point arrays SegmentId, CornerId (layout corner or -1), ArcId
 * (layout arc of a non-corner boundary vertex or -1), ArcParam (1 .. 2^Levels - 1 from the arc's
 * corner0, or -1); field arrays FitError (RMS distance of the limit points to the segment over
 * the input's bounding-box diagonal: for each segment in order, before fitting and after every
 * accepted iteration, non-increasing) and FitErrorOffsets (segment s owns
 * FitError[FitErrorOffsets[s] .. FitErrorOffsets[s+1])).
 *
 * Missing inputs or arrays, or a layout that does not match the mesh: an error is reported and
 * the filter returns 0.
 */
#ifndef vtkSRSubdivisionFit_h
#define vtkSRSubdivisionFit_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SRMESHFILTERS_EXPORT vtkSRSubdivisionFit : public vtkPolyDataAlgorithm
{
public:
  static vtkSRSubdivisionFit* New();
  vtkTypeMacro(vtkSRSubdivisionFit, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Loop subdivision levels of every patch (paper: 1). Range 0..6 (larger values are clamped),
   * default 1. An output of more than 10 million triangles (sum over the patches of their
   * sides x 4^Levels) is refused before anything is allocated: the filter reports an error.
   */
  vtkSetClampMacro(Levels, int, 0, 6);
  vtkGetMacro(Levels, int);
  ///@}

  ///@{
  /** Cap on the SDM iterations per patch. Range 0..1000, default 10. */
  vtkSetClampMacro(MaxIterations, int, 0, 1000);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /** Stop when an iteration improves the RMS error by less than this fraction. Default 1e-3. */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** SDM tangent weight in [0, 1] (constant; 1 = point distance). Default 0.2. */
  vtkSetClampMacro(TangentWeight, double, 0.0, 1.0);
  vtkGetMacro(TangentWeight, double);
  ///@}

  ///@{
  /** Membrane fairness weight per refined edge (normalised cube). Range 0..1, default 1e-4. */
  vtkSetClampMacro(Fairness, double, 0.0, 1.0);
  vtkGetMacro(Fairness, double);
  ///@}

  ///@{
  /** Worker threads. Range 1..64, default 2. */
  vtkSetClampMacro(NumberOfThreads, int, 1, 64);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkSRSubdivisionFit();
  ~vtkSRSubdivisionFit() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Levels;
  int MaxIterations;
  double Tolerance;
  double TangentWeight;
  double Fairness;
  int NumberOfThreads;

private:
  vtkSRSubdivisionFit(const vtkSRSubdivisionFit&) = delete;
  void operator=(const vtkSRSubdivisionFit&) = delete;
};

#endif
