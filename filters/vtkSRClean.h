/**
 * @class   vtkSRClean
 * @brief   makes a dirty triangle mesh manifold, oriented and free of degenerate faces
 *
 * The cleaning stage that runs before remeshing (srmesh issue 7). Polygons and strips are
 * triangulated, then, in this order:
 * 1. points used by no triangle are dropped;
 * 2. points with exactly equal coordinates are welded (or closer than WeldTolerance times the
 *    bounding-box diagonal; the lowest point id keeps its position);
 * 3. triangles with a repeated corner and zero-area triangles
 *    (|(b-a)x(c-a)| <= AreaTolerance * diag^2) are removed; the crack a removed sliver leaves is
 *    closed by splitting the boundary edges its corners lie on;
 * 4. triangles with the same three points as an earlier one (either orientation) are removed;
 * 5. non-manifold edges are split: the faces around the edge are sorted by angle and glued in
 *    consistently oriented pairs (two cubes sharing an edge become two closed cubes); an odd
 *    face becomes boundary. Non-manifold (pinched) vertices get one copy per fan;
 * 6. every component is oriented consistently (BFS), to the orientation of the majority of its
 *    faces (OrientOff keeps every face as it is and cuts inconsistent edges instead); edges of
 *    non-orientable components that cannot be made consistent are cut;
 * 7. components with fewer than MinimumComponentFaces triangles are dropped (the largest
 *    component is always kept).
 * The output is manifold and consistently oriented. Point data of the input are copied to the
 * output (a welded point takes the data of the point it was welded into, a split copy the data
 * of its original). Arrays added: point `Original_Point_Id`, cell `Original_Triangle_Id` (index
 * of the input triangle after triangulation), and one 1-tuple int field-data array per count
 * (`Clean_Welded_Vertices`, `Clean_Unused_Vertices`, `Clean_Repeated_Index_Faces`,
 * `Clean_Zero_Area_Faces`, `Clean_Crack_Edges_Split`, `Clean_Duplicate_Faces`, `Clean_NonManifold_Edges`,
 * `Clean_NonManifold_Vertices`, `Clean_Split_Vertices`, `Clean_Orientation_Cuts`,
 * `Clean_Flipped_Faces`, `Clean_Components`, `Clean_Small_Components_Removed`,
 * `Clean_Small_Component_Faces_Removed`) also available through the getters after Update().
 *
 * Errors (empty input, non-finite coordinates, "nothing left after cleaning: ..."): reported
 * with vtkErrorMacro and the filter returns 0.
 */
#ifndef vtkSRClean_h
#define vtkSRClean_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SRMESHFILTERS_EXPORT vtkSRClean : public vtkPolyDataAlgorithm
{
public:
  static vtkSRClean* New();
  vtkTypeMacro(vtkSRClean, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Points closer than this fraction of the bounding-box diagonal are welded. Default 0
  /// (exactly equal positions only). Range [0, 0.1].
  vtkSetClampMacro(WeldTolerance, double, 0.0, 0.1);
  vtkGetMacro(WeldTolerance, double);
  ///@}

  ///@{
  /// A triangle with |(b-a)x(c-a)| <= AreaTolerance * diag^2 is degenerate. Default 1e-12.
  /// Range [0, 0.01].
  vtkSetClampMacro(AreaTolerance, double, 0.0, 0.01);
  vtkGetMacro(AreaTolerance, double);
  ///@}

  ///@{
  /// Components with fewer triangles are dropped (never the largest). Default 10; 1 keeps all.
  vtkSetClampMacro(MinimumComponentFaces, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumComponentFaces, int);
  ///@}

  ///@{
  /// Orient every component consistently (to its majority orientation). Default on.
  vtkSetMacro(Orient, bool);
  vtkGetMacro(Orient, bool);
  vtkBooleanMacro(Orient, bool);
  ///@}

  ///@{
  /// What the last Update() did (0 before the first run).
  vtkGetMacro(NumberOfInputPoints, int);
  vtkGetMacro(NumberOfInputTriangles, int);
  vtkGetMacro(NumberOfWeldedVertices, int);
  vtkGetMacro(NumberOfUnusedVertices, int);
  vtkGetMacro(NumberOfRepeatedIndexFaces, int);
  vtkGetMacro(NumberOfZeroAreaFaces, int);
  vtkGetMacro(NumberOfCrackEdgesSplit, int);
  vtkGetMacro(NumberOfDuplicateFaces, int);
  vtkGetMacro(NumberOfNonManifoldEdges, int);
  vtkGetMacro(NumberOfNonManifoldVertices, int);
  vtkGetMacro(NumberOfSplitVertices, int);
  vtkGetMacro(NumberOfOrientationCuts, int);
  vtkGetMacro(NumberOfFlippedFaces, int);
  vtkGetMacro(NumberOfComponents, int);
  vtkGetMacro(NumberOfSmallComponentsRemoved, int);
  vtkGetMacro(NumberOfSmallComponentFacesRemoved, int);
  /// Triangles of the k-th largest kept component (0 <= k < NumberOfComponents), else -1.
  int GetComponentSize(int k) const;
  ///@}

protected:
  vtkSRClean();
  ~vtkSRClean() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double WeldTolerance;
  double AreaTolerance;
  int MinimumComponentFaces;
  bool Orient;

  int NumberOfInputPoints = 0;
  int NumberOfInputTriangles = 0;
  int NumberOfWeldedVertices = 0;
  int NumberOfUnusedVertices = 0;
  int NumberOfRepeatedIndexFaces = 0;
  int NumberOfZeroAreaFaces = 0;
  int NumberOfCrackEdgesSplit = 0;
  int NumberOfDuplicateFaces = 0;
  int NumberOfNonManifoldEdges = 0;
  int NumberOfNonManifoldVertices = 0;
  int NumberOfSplitVertices = 0;
  int NumberOfOrientationCuts = 0;
  int NumberOfFlippedFaces = 0;
  int NumberOfComponents = 0;
  int NumberOfSmallComponentsRemoved = 0;
  int NumberOfSmallComponentFacesRemoved = 0;

private:
  vtkSRClean(const vtkSRClean&) = delete;
  void operator=(const vtkSRClean&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
