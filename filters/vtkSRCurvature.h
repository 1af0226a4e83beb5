/**
 * @class   vtkSRCurvature
 * @brief   discrete Gaussian and mean curvature and the paper's curvature density
 *
 * Stage 1 of srmesh. For every vertex of a triangle mesh computes
 * - `Gauss_Curvature` K: angle deficit over the mixed Voronoi area (Meyer et al. 2003);
 *   boundary vertices use pi minus the angle sum;
 * - `Mean_Curvature` H: half the length of the cotangent Laplacian over twice the mixed area,
 *   signed by the vertex normal (a sphere with outward faces has H = +1/r);
 * - `Curvature_Density` D = |K| + |H| (paper eq. 4-5), in the model's own units;
 * - `Vertex_Area`: the mixed Voronoi area (used as the vertex weight by the segmentation).
 * `Curvature_Density` becomes the active point scalars. Polygons are triangulated on the fly;
 * the output keeps the input's points, cells and data.
 *
 * Empty input or non-finite coordinates: an error is reported and the filter returns 0.
 */
#ifndef vtkSRCurvature_h
#define vtkSRCurvature_h

#include "SRMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SRMESHFILTERS_EXPORT vtkSRCurvature : public vtkPolyDataAlgorithm
{
public:
  static vtkSRCurvature* New();
  vtkTypeMacro(vtkSRCurvature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSRCurvature() = default;
  ~vtkSRCurvature() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSRCurvature(const vtkSRCurvature&) = delete;
  void operator=(const vtkSRCurvature&) = delete;
};

#endif
