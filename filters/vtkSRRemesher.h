/**
 * @class   vtkSRRemesher
 * @brief   the whole srmesh method in one filter: a curvature-adapted semi-regular remesh
 *
 * Runs what `srmesh remesh` runs (srmesh::remesh() of the core, bit for bit): cleaning
 * (vtkSRClean's defaults), curvature D = |K| + |H|, curvature-adapted CVT segmentation with
 * fast-marching labels, one polygon patch per segment, Loop subdivision + SDM fitting of every
 * patch (Levels levels), stitching with relaxation and repair, the zero-area repair and a
 * validity check. The number of sites is calibrated so the output has about TargetVertices
 * vertices (or NumberOfSites is used as is); a segmentation whose later stages fail is drawn
 * again from the next seed (up to three times); when input points stay farther than
 * PinThreshold from the result, sites are pinned there and the later stages run again (kept
 * only when it lowers the Hausdorff distance).
 *
 * Use the stage filters (vtkSRClean ... vtkSRStitcher) for pipelines that want to change or
 * inspect one stage; with KeepStages on, this filter keeps the intermediate results of the
 * kept pass (GetStageOutput).
 *
 * Output: a manifold triangle mesh with the cleaned input's Euler characteristic and boundary
 * loops; cell array `SegmentId` (patch of each face); field arrays with the stitcher's counts
 * (`MergedVertices`, `Flips`, `SnappedVertices`, `FarEdgeSplits`, ...) and the run's
 * (`RemeshSites`, `RemeshSegments`, `RemeshPinned`, `RemeshFullRuns`, `RemeshSeed`,
 * `ZeroAreaFlips`, `ZeroAreaRemoved`, `ZeroAreaNudged`).
 *
 * With Connectivity SEMI_REGULAR the output is the Levels-fold Loop (1-to-4) split of a base
 * mesh (the patch fans) and stitching only moves vertices (no flip, split or collapse):
 * output port 0 then also has the point array `ParentEdge` (2 integer components: the two
 * points of the level below of the edge a point was inserted on, -1 -1 for the points of the
 * level below, which come first), and output port 1 is the base mesh (level 0). With FREE
 * (the default) the finish may flip, split and collapse edges and port 1 is empty.
 *
 * Progress is reported over the whole run (ProgressText names the stage); AbortExecute stops
 * it. Errors (reported, filter returns 0, empty output): nothing usable after cleaning, a target
 * far above what Levels can give, an output over 10 million triangles, every seed failing.
 */
#ifndef vtkSRRemesher_h
#define vtkSRRemesher_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For the stage outputs
#include <string> // For Notes

class SRMESHFILTERS_EXPORT vtkSRRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkSRRemesher* New();
  vtkTypeMacro(vtkSRRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum StitchModes
  {
    MERGE_MID_CURVE = 0,
    PAPER_STRIPS = 1
  };

  enum Connectivities
  {
    FREE = 0,
    SEMI_REGULAR = 1
  };

  ///@{
  /// Vertices wanted in the output; 0 (the default): 30% of the cleaned input's vertices.
  vtkSetClampMacro(TargetVertices, int, 0, VTK_INT_MAX);
  vtkGetMacro(TargetVertices, int);
  ///@}

  ///@{
  /// > 0: exactly this many sites, no calibration to TargetVertices. Default 0.
  vtkSetClampMacro(NumberOfSites, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfSites, int);
  ///@}

  ///@{
  /// Loop levels per patch, 0..5. Default 1 (the paper's).
  vtkSetClampMacro(Levels, int, 0, 5);
  vtkGetMacro(Levels, int);
  ///@}

  ///@{
  /// Lloyd iterations of the segmentation. Default 15 (the paper's).
  vtkSetClampMacro(LloydIterations, int, 0, 1000);
  vtkGetMacro(LloydIterations, int);
  ///@}

  ///@{
  /// Seed of the initial sites; the same seed gives the same output. Default 1.
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// CVT density rho = (DensityFloor + min(D / mean D, DensityClamp))^DensityExponent.
  /// Defaults 2, 1, 20 (see vtkSRSegmentation).
  vtkSetClampMacro(DensityFloor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DensityFloor, double);
  vtkSetClampMacro(DensityExponent, double, 1e-6, 100.0);
  vtkGetMacro(DensityExponent, double);
  vtkSetClampMacro(DensityClamp, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(DensityClamp, double);
  ///@}

  ///@{
  /// How neighbouring patches are joined (see vtkSRStitcher). Default MERGE_MID_CURVE.
  vtkSetClampMacro(StitchMode, int, MERGE_MID_CURVE, PAPER_STRIPS);
  vtkGetMacro(StitchMode, int);
  void SetStitchModeToMergeMidCurve() { this->SetStitchMode(MERGE_MID_CURVE); }
  void SetStitchModeToPaperStrips() { this->SetStitchMode(PAPER_STRIPS); }
  ///@}

  ///@{
  /// Tangential relaxation sweeps after stitching. Default 10.
  vtkSetClampMacro(RelaxationIterations, int, 0, 1000);
  vtkGetMacro(RelaxationIterations, int);
  ///@}

  ///@{
  /// Snap vertices onto input points farther than this fraction of the bounding-box diagonal
  /// from the result. Default 0.008; 0 disables snapping.
  vtkSetClampMacro(SnapThreshold, double, 0.0, 1.0);
  vtkGetMacro(SnapThreshold, double);
  ///@}

  ///@{
  /// Rounds of the fit along the normals (vertices move along their normals towards the least
  /// squares of both distances between the result and the input; before the snap and again at
  /// the end of the finish). Default 2; 0 disables it and leaves every vertex on the input.
  vtkSetClampMacro(NormalFitRounds, int, 0, 100);
  vtkGetMacro(NormalFitRounds, int);
  ///@}

  ///@{
  /// Rounds of the local remeshing around the triangles still under 30 degrees after the
  /// flips of both finishes (splits, collapses, valence flips and relaxation of the band
  /// around them, or of the whole mesh when over a fifth of the triangles touch a bad one;
  /// the boundary too, along the input's rim; an edit is refused where an input point would
  /// get farther away than half an edge).
  /// Default 6; 0 disables it. Not used with the semi-regular connectivity.
  vtkSetClampMacro(BadRegionRounds, int, 0, 100);
  vtkGetMacro(BadRegionRounds, int);
  ///@}

  ///@{
  /// Edge flips and local repairs of the last bad triangles. Default on.
  vtkSetMacro(RepairBadTriangles, vtkTypeBool);
  vtkGetMacro(RepairBadTriangles, vtkTypeBool);
  vtkBooleanMacro(RepairBadTriangles, vtkTypeBool);
  ///@}

  ///@{
  /// Keep sharp creases (dihedral angle over FeatureAngle degrees) as output edge chains; they
  /// are then not curvature for the segmentation. Defaults on, 45.
  vtkSetMacro(PreserveFeatures, vtkTypeBool);
  vtkGetMacro(PreserveFeatures, vtkTypeBool);
  vtkBooleanMacro(PreserveFeatures, vtkTypeBool);
  vtkSetClampMacro(FeatureAngle, double, 1.0, 179.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Pin sites at input points farther than this fraction of the diagonal from the first
  /// result and run the later stages again (up to twice). Default 0.009; 0 = one pass.
  vtkSetClampMacro(PinThreshold, double, 0.0, 1.0);
  vtkGetMacro(PinThreshold, double);
  ///@}

  ///@{
  /// Resampling before the segmentation: input edges longer than this times the output's
  /// edge length are split (and flat regions flipped to Delaunay) without moving the surface,
  /// so a coarse or sliver input does not shape the segments. Default 2; 0 = off.
  vtkSetClampMacro(SamplingEdgeRatio, double, 0.0, 10.0);
  vtkGetMacro(SamplingEdgeRatio, double);
  ///@}

  ///@{
  /// Worker threads (0: all hardware threads). The output is the same for every value.
  /// Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Keep the kept pass's stage results for GetStageOutput. Default off.
  vtkSetMacro(KeepStages, vtkTypeBool);
  vtkGetMacro(KeepStages, vtkTypeBool);
  vtkBooleanMacro(KeepStages, vtkTypeBool);
  ///@}

  ///@{
  /// FREE: the finish may edit the connectivity for better triangles; SEMI_REGULAR: the output
  /// is the Levels-fold 1-to-4 split of the base mesh (port 1). Default FREE.
  vtkSetClampMacro(Connectivity, int, FREE, SEMI_REGULAR);
  vtkGetMacro(Connectivity, int);
  void SetConnectivityToFree() { this->SetConnectivity(FREE); }
  void SetConnectivityToSemiRegular() { this->SetConnectivity(SEMI_REGULAR); }
  ///@}

  /// The base mesh of the last update with SEMI_REGULAR (output port 1; empty with FREE).
  vtkPolyData* GetBaseMesh() { return this->GetOutput(1); }

  /// With KeepStages, after an update: the output of stage `name`, as the stage filters give
  /// it: "clean" (vtkSRClean), "curvature" (vtkSRCurvature), "segments" (vtkSRSegmentation),
  /// "patches" (vtkSRPatchBuilder), "submeshes" (vtkSRSubdivisionFit). Null otherwise.
  vtkPolyData* GetStageOutput(const char* name);

  ///@{
  /// Of the last update: sites of the kept segmentation, segments made (the disk rule may add
  /// some), sites pinned at missed tips, fit + stitch runs, seconds.
  vtkGetMacro(NumberOfSitesUsed, int);
  vtkGetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfPinnedSites, int);
  vtkGetMacro(NumberOfFullRuns, int);
  vtkGetMacro(Seconds, double);
  /// The run's notes (seed retries, the pinned pass, repairs), one per line.
  const char* GetNotes() { return this->Notes.c_str(); }
  ///@}

protected:
  vtkSRRemesher();
  ~vtkSRRemesher() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TargetVertices;
  int NumberOfSites;
  int Levels;
  int LloydIterations;
  int Seed;
  double DensityFloor;
  double DensityExponent;
  double DensityClamp;
  int StitchMode;
  int RelaxationIterations;
  double SnapThreshold;
  int NormalFitRounds;
  int BadRegionRounds;
  vtkTypeBool RepairBadTriangles;
  vtkTypeBool PreserveFeatures;
  double FeatureAngle;
  double PinThreshold;
  double SamplingEdgeRatio;
  int NumberOfThreads;
  int Connectivity;
  vtkTypeBool KeepStages = 0;

  int NumberOfSitesUsed = 0;
  int NumberOfSegments = 0;
  int NumberOfPinnedSites = 0;
  int NumberOfFullRuns = 0;
  double Seconds = 0;
  std::string Notes;

private:
  vtkSRRemesher(const vtkSRRemesher&) = delete;
  void operator=(const vtkSRRemesher&) = delete;
  struct StageOutputs;
  std::unique_ptr<StageOutputs> Stages;
};

#endif
