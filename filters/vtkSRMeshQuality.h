/**
 * @class   vtkSRMeshQuality
 * @brief   triangle quality, mesh statistics and two-sided distance to a reference surface
 *
 * The measuring instrument of srmesh (the paper's Table 2). For every triangle computes
 * - `Quality` Q_t = (6 / sqrt(3)) * inradius / longest edge (1 = equilateral, 0 = degenerate;
 *   Frey & Borouchaki, the paper's [4]);
 * - `MinAngle`: its smallest interior angle in degrees.
 * `Quality` becomes the active cell scalars. Over the whole mesh the filter computes Qmin,
 * Qavg, theta_min, theta_min_avg, pct_theta_lt_30 (percent of triangles with smallest angle
 * under 30 degrees), regular_vertex_pct (interior valence 6 / boundary valence 4 over the
 * vertices faces use), irregular_vertices, boundary_loops, nonmanifold_edges, euler (V - E + F
 * over used vertices) and degenerate_triangles (twice the area at most DegenerateTolerance
 * times the squared bounding-box diagonal).
 *
 * With a reference surface on input port 1 (SetReferenceData / SetReferenceConnection) it also
 * measures the two-sided Hausdorff and RMS distances between the input and the reference from
 * points sampled over both surfaces (vertices plus NumberOfSamples area-weighted points per
 * side), in model units and in percent of the reference's bounding-box diagonal, and counts
 * the folded triangles: those whose normal is more than 90 degrees from the normal of the
 * reference triangle nearest to their centroid (folded_triangles, and folded_triangles_pct in
 * percent of the triangles). The output then has the cell array `Folded` (int, 1 for a folded
 * triangle, else 0).
 *
 * The statistics are readable after Update() through the getters (GetQmin(), ...) and as
 * one-tuple field-data arrays of the output named exactly like the keys of `srmesh stats
 * --json` (`Qmin`, `Qavg`, ..., `hausdorff_pct_diag`, `rms_pct_diag`, `folded_triangles`,
 * `folded_triangles_pct`).
 *
 * Polygons are triangulated (the output then holds the triangles); lines and vertices are
 * dropped. Empty input or non-finite coordinates: an error is reported and the filter returns 0.
 */
#ifndef vtkSRMeshQuality_h
#define vtkSRMeshQuality_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkAlgorithmOutput;

class SRMESHFILTERS_EXPORT vtkSRMeshQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkSRMeshQuality* New();
  vtkTypeMacro(vtkSRMeshQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Optional reference surface (input port 1) for the Hausdorff / RMS distances.
   */
  void SetReferenceData(vtkPolyData* reference);
  void SetReferenceConnection(vtkAlgorithmOutput* output);
  ///@}

  ///@{
  /**
   * A triangle is degenerate when twice its area is at most DegenerateTolerance * D^2, D the
   * bounding-box diagonal of the input points. Default 1e-12.
   */
  vtkSetClampMacro(DegenerateTolerance, double, 0.0, 1.0);
  vtkGetMacro(DegenerateTolerance, double);
  ///@}

  ///@{
  /**
   * Area-weighted sample points per surface for the distances, in addition to the vertices.
   * Default 0 = automatic: clamp(4 * triangles of the larger mesh, 50000, 1000000). More than
   * 10 million (about 0.5 GB per surface) is refused: the filter reports an error.
   */
  vtkSetClampMacro(NumberOfSamples, int, 0, 100000000);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * Worker threads of the distance computation. Default 0 = all hardware threads.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Statistics of the last Update() (see the class description for the definitions).
   */
  vtkGetMacro(NumberOfUsedVertices, int);
  vtkGetMacro(NumberOfTriangles, int);
  vtkGetMacro(Qmin, double);
  vtkGetMacro(Qavg, double);
  vtkGetMacro(ThetaMin, double);
  vtkGetMacro(ThetaMinAvg, double);
  vtkGetMacro(PctThetaLt30, double);
  vtkGetMacro(RegularVertexPct, double);
  vtkGetMacro(IrregularVertices, int);
  vtkGetMacro(BoundaryLoops, int);
  vtkGetMacro(NonmanifoldEdges, int);
  vtkGetMacro(Euler, int);
  vtkGetMacro(DegenerateTriangles, int);
  ///@}

  ///@{
  /**
   * Distances of the last Update(); valid when HasDistance is true (a reference was given).
   * Hausdorff = max of the two one-sided maxima; Rms = max of the two one-sided RMS values.
   */
  vtkGetMacro(HasDistance, bool);
  vtkGetMacro(Hausdorff, double);
  vtkGetMacro(Rms, double);
  vtkGetMacro(HausdorffPctDiag, double);
  vtkGetMacro(RmsPctDiag, double);
  vtkGetMacro(ReferenceDiagonal, double);
  ///@}

  ///@{
  /**
   * Folded triangles of the last Update(), valid when HasDistance is true: triangles whose
   * normal is more than 90 degrees from that of the reference triangle nearest to their
   * centroid, as a count and in percent of the triangles.
   */
  vtkGetMacro(FoldedTriangles, int);
  vtkGetMacro(FoldedTrianglesPct, double);
  ///@}

protected:
  vtkSRMeshQuality();
  ~vtkSRMeshQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double DegenerateTolerance = 1e-12;
  int NumberOfSamples = 0;
  int NumberOfThreads = 0;

  int NumberOfUsedVertices = 0;
  int NumberOfTriangles = 0;
  double Qmin = 0;
  double Qavg = 0;
  double ThetaMin = 0;
  double ThetaMinAvg = 0;
  double PctThetaLt30 = 0;
  double RegularVertexPct = 0;
  int IrregularVertices = 0;
  int BoundaryLoops = 0;
  int NonmanifoldEdges = 0;
  int Euler = 0;
  int DegenerateTriangles = 0;
  bool HasDistance = false;
  double Hausdorff = 0;
  double Rms = 0;
  double HausdorffPctDiag = 0;
  double RmsPctDiag = 0;
  double ReferenceDiagonal = 0;
  int FoldedTriangles = 0;
  double FoldedTrianglesPct = 0;

private:
  vtkSRMeshQuality(const vtkSRMeshQuality&) = delete;
  void operator=(const vtkSRMeshQuality&) = delete;
};

#endif
