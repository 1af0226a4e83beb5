/**
 * @class   vtkSRStitcher
 * @brief   stitches fitted submeshes into one watertight semi-regular mesh (paper section 4)
 *
 * Stage 5 of srmesh. Inputs:
 * - port 0: the fitted submeshes (output of vtkSRSubdivisionFit);
 * - port 1: the patch layout (output of vtkSRPatchBuilder);
 * - port 2: the input surface (the segmented mesh, output of vtkSRSegmentation).
 *
 * In the default mode (MergeMidCurve) both submesh boundaries of every shared patch side are
 * brought onto their mid-curve and merged vertex by vertex: the layout is conforming, so every
 * strip S1S2S3S4 has L1 == L2 and the paper's Q/R rule reduces to merging. The mode
 * PaperStrips keeps the boundaries apart and triangulates each strip by the Q/R rule (direct,
 * between and remained faces) and each corner hole by corner faces, as in the paper; it is
 * kept for comparison (it makes slivers). Every vertex is then projected onto the input surface
 * (boundary vertices onto its boundary) and a tangential relaxation that keeps the
 * connectivity improves the triangle shapes (RelaxationIterations sweeps); edges of the few
 * badly shaped triangles are flipped, input points the result misses (narrow grooves, tips,
 * creases) pull the nearest vertex onto themselves (snapping), and the last bad triangles are
 * repaired by vertex moves, edges far from the input are flipped or split, and every triangle
 * under 30 degrees gets a local repair (docs/stitching-repair.md).
 *
 * Output: one manifold triangle mesh with the input's Euler characteristic and boundary loops,
 * cell array `SegmentId` (-1 for strip and corner faces), field arrays `MergedVertices`,
 * `StripFaces`, `CornerFaces`, `Flips`, `SnappedVertices`, `FarEdgeFlips`, `FarEdgeSplits`
 * (each split adds one vertex and two faces), `RepairMoves`, `RepairFlips`.
 */
#ifndef vtkSRStitcher_h
#define vtkSRStitcher_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SRMESHFILTERS_EXPORT vtkSRStitcher : public vtkPolyDataAlgorithm
{
public:
  static vtkSRStitcher* New();
  vtkTypeMacro(vtkSRStitcher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum StitchModes
  {
    MERGE_MID_CURVE = 0,
    PAPER_STRIPS = 1
  };

  ///@{
  /// How neighbouring submeshes are joined. Default MERGE_MID_CURVE.
  vtkSetClampMacro(StitchMode, int, MERGE_MID_CURVE, PAPER_STRIPS);
  vtkGetMacro(StitchMode, int);
  void SetStitchModeToMergeMidCurve() { this->SetStitchMode(MERGE_MID_CURVE); }
  void SetStitchModeToPaperStrips() { this->SetStitchMode(PAPER_STRIPS); }
  ///@}

  ///@{
  /// Project every vertex onto the input surface before relaxing. Default on.
  vtkSetMacro(ProjectOntoSurface, vtkTypeBool);
  vtkGetMacro(ProjectOntoSurface, vtkTypeBool);
  vtkBooleanMacro(ProjectOntoSurface, vtkTypeBool);
  ///@}

  ///@{
  /// Sweeps of tangential relaxation (0 = none). Default 10.
  vtkSetClampMacro(RelaxationIterations, int, 0, 1000);
  vtkGetMacro(RelaxationIterations, int);
  ///@}

  ///@{
  /// Fraction of the way to the tangential target moved per sweep. Default 0.5.
  vtkSetClampMacro(RelaxationStep, double, 0.01, 1.0);
  vtkGetMacro(RelaxationStep, double);
  ///@}

  ///@{
  /// Snapping (last step): input points farther than SnapThreshold x the input's bbox diagonal
  /// from the result pull the nearest suitable vertex onto themselves, when its triangles keep
  /// a smallest angle of at least SnapMinAngle degrees. Defaults 0.008 and 15; 0 disables.
  vtkSetClampMacro(SnapThreshold, double, 0.0, 1.0);
  vtkGetMacro(SnapThreshold, double);
  vtkSetClampMacro(SnapMinAngle, double, 0.0, 60.0);
  vtkGetMacro(SnapMinAngle, double);
  ///@}

  ///@{
  /// Rounds of the fit along the normals (fit_along_normals: vertices move along their normals
  /// towards the least squares of both distances between the result and the input; before the
  /// snap and again at the end of both finishes). Default 2; 0 disables it.
  vtkSetClampMacro(NormalFitRounds, int, 0, 100);
  vtkGetMacro(NormalFitRounds, int);
  ///@}

  ///@{
  /// Rounds of the local remeshing around the triangles still under 30 degrees after the
  /// flips of both finishes (remesh_bad_regions: splits, collapses, valence flips and
  /// relaxation of the band around them, or of the whole mesh when over a fifth of the
  /// triangles touch a bad one; the boundary too, along the input's rim; an edit is refused
  /// where an input point would get farther away than half an edge). Default 6; 0 disables it.
  vtkSetClampMacro(BadRegionRounds, int, 0, 100);
  vtkGetMacro(BadRegionRounds, int);
  ///@}

  ///@{
  /// Flip the edges of badly shaped triangles and repair the last ones by vertex moves.
  /// Default on.
  vtkSetMacro(RepairBadTriangles, vtkTypeBool);
  vtkGetMacro(RepairBadTriangles, vtkTypeBool);
  vtkBooleanMacro(RepairBadTriangles, vtkTypeBool);
  ///@}

  ///@{
  /// Feature preservation (CAD meshes): input edges whose face normals differ by more than
  /// FeatureAngle degrees form feature lines; output edge chains are put onto them and the
  /// relaxation keeps every other vertex on its side of the crease (docs/features.md).
  /// Defaults: on, 45 degrees.
  vtkSetMacro(PreserveFeatures, vtkTypeBool);
  vtkGetMacro(PreserveFeatures, vtkTypeBool);
  vtkBooleanMacro(PreserveFeatures, vtkTypeBool);
  vtkSetClampMacro(FeatureAngle, double, 1.0, 179.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Check after every stitching pass that the mesh stays manifold and consistently oriented
  /// with its Euler characteristic and boundary loops (always on in Debug builds); a broken
  /// invariant fails the filter with a message naming the pass. When on, the output's field
  /// data gets `InvariantChecks` (number of passes checked). Default off.
  vtkSetMacro(CheckInvariants, vtkTypeBool);
  vtkGetMacro(CheckInvariants, vtkTypeBool);
  vtkBooleanMacro(CheckInvariants, vtkTypeBool);
  ///@}

  ///@{
  /// Add the passes run, in order, to the output's field data: `StitchPassNames` (strings),
  /// `StitchPassCounts` (what each changed) and `StitchPassFolded` (triangles folded against the
  /// input surface after each: normal more than 90 degrees from that of the input triangle
  /// nearest to their centroid; measuring them does not change the output). Default off.
  vtkSetMacro(ReportPasses, vtkTypeBool);
  vtkGetMacro(ReportPasses, vtkTypeBool);
  vtkBooleanMacro(ReportPasses, vtkTypeBool);
  ///@}

  /// Convenience: set the layout (port 1) and the input surface (port 2).
  void SetLayoutConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

protected:
  vtkSRStitcher();
  ~vtkSRStitcher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int StitchMode;
  vtkTypeBool ProjectOntoSurface;
  int RelaxationIterations;
  double RelaxationStep;
  double SnapThreshold;
  double SnapMinAngle;
  int NormalFitRounds;
  int BadRegionRounds;
  vtkTypeBool RepairBadTriangles;
  vtkTypeBool PreserveFeatures;
  double FeatureAngle;
  vtkTypeBool CheckInvariants;
  vtkTypeBool ReportPasses = 0;

private:
  vtkSRStitcher(const vtkSRStitcher&) = delete;
  void operator=(const vtkSRStitcher&) = delete;
};

#endif
