/**
 * @class   vtkSRSegmentation
 * @brief   curvature-adapted CVT segmentation with fast-marching geodesic labelling
 *
 * Stage 2 of srmesh (paper sections 2.1-2.3). Sites are drawn (deterministically from Seed) in
 * proportion to density x vertex area and relaxed by LloydIterations steps of Lloyd's method on
 * the surface (each site moves to the vertex of its region closest to the density-weighted
 * centroid, eq. 2-3); the density rho comes from the curvature density D = |K| + |H| (eq. 4-5):
 * - Adapted (default): rho = (DensityFloor + min(D / mean(D), DensityClamp))^DensityExponent,
 *   mean(D) the area-weighted mean over the mesh;
 * - Paper: rho = D.
 * Every vertex is labelled with its geodesically nearest site (eq. 6), by one multi-source fast
 * marching pass (Kimmel & Sethian 1998). Segments are then made connected and topological disks
 * (Euler characteristic 1); sites are added where needed, so the output may have more segments
 * than NumberOfSites.
 *
 * Output: the input mesh with point arrays `SegmentId` (int, active scalars),
 * `GeodesicDistance` (to the vertex's own site), `VertexType` (0 interior, 1 strip, 2 corner),
 * `Curvature_Density` (the input's array when present, else computed); cell array `FaceType`
 * (1 interior, 2 strip, 3 corner: number of distinct labels on the face); field arrays
 * `SiteVertexId` (vtkIdTypeArray, the site vertex of each segment) and `LloydEnergy` (energy of
 * eq. 3 after each iteration). Input polygons that are not triangles are triangulated: the
 * output then is the triangulated mesh (point data passed, cell data dropped). Unused points get
 * SegmentId -1.
 *
 * Errors (reported, filter returns 0): empty or invalid input, NumberOfSites larger than the
 * number of used points.
 */
#ifndef vtkSRSegmentation_h
#define vtkSRSegmentation_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For PinnedSites

class vtkIdList;

class SRMESHFILTERS_EXPORT vtkSRSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkSRSegmentation* New();
  vtkTypeMacro(vtkSRSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DensityModes
  {
    DENSITY_ADAPTED = 0,
    DENSITY_PAPER = 1
  };

  ///@{
  /// Number of sites (segments) requested, >= 1. Default 100.
  vtkSetClampMacro(NumberOfSites, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfSites, int);
  ///@}

  ///@{
  /// Lloyd relaxation iterations, >= 0. Default 15 (the paper's value).
  vtkSetClampMacro(LloydIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(LloydIterations, int);
  ///@}

  ///@{
  /// Seed of the random initial sites; the same seed gives the same output. Default 1.
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Density form: DENSITY_ADAPTED (default) or DENSITY_PAPER (rho = D).
  vtkSetClampMacro(DensityMode, int, DENSITY_ADAPTED, DENSITY_PAPER);
  vtkGetMacro(DensityMode, int);
  void SetDensityModeToAdapted() { this->SetDensityMode(DENSITY_ADAPTED); }
  void SetDensityModeToPaper() { this->SetDensityMode(DENSITY_PAPER); }
  ///@}

  ///@{
  /// Adapted density: floor added to D / mean(D), >= 0. Default 2.
  vtkSetClampMacro(DensityFloor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DensityFloor, double);
  ///@}

  ///@{
  /// Adapted density: exponent, > 0. Default 1.
  vtkSetClampMacro(DensityExponent, double, 1e-6, 100.0);
  vtkGetMacro(DensityExponent, double);
  ///@}

  ///@{
  /// Adapted density: upper clamp of D / mean(D), > 0. Default 20.
  vtkSetClampMacro(DensityClamp, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(DensityClamp, double);
  ///@}

  ///@{
  /// Maximum rounds of site insertion that make every segment a disk, >= 1. Default 64.
  vtkSetClampMacro(MaxSplitRounds, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxSplitRounds, int);
  ///@}

  ///@{
  /// Sharp creases (dihedral angle above this, degrees; lines of at least 12 edges) are not
  /// curvature to adapt to: their vertices and neighbours get the mean curvature density of the
  /// rest. Default 45; 0 = the density as computed (paper).
  vtkSetClampMacro(CreaseAngle, double, 0.0, 180.0);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  ///@{
  /// Pinned sites: point ids that are sites from the start and never move in the Lloyd
  /// iterations; each replaces the drawn initial site nearest to it (the number of sites stays
  /// NumberOfSites). The list is copied. Default: empty (no pinned sites). Ids that are not used
  /// points, or repeated ids, are an error.
  void SetPinnedSites(vtkIdList* ids);
  vtkIdList* GetPinnedSites();
  ///@}

protected:
  vtkSRSegmentation();
  ~vtkSRSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfSites = 100;
  int LloydIterations;
  int Seed;
  int DensityMode;
  double DensityFloor;
  double DensityExponent;
  double DensityClamp;
  int MaxSplitRounds;
  double CreaseAngle;
  vtkSmartPointer<vtkIdList> PinnedSites;

private:
  vtkSRSegmentation(const vtkSRSegmentation&) = delete;
  void operator=(const vtkSRSegmentation&) = delete;
};

#endif
