// The comparison peers of `srmesh compare` (issue 6): methods users already have, run on the
// same input at the same vertex count. No srmesh code here; the srmesh row is added by compare.
#pragma once

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace srmesh
{
namespace peers
{

/// How a peer reached its vertex count (optional output of the run_* functions).
struct PeerInfo
{
  int passes = 0;         ///< full runs of the method (calibration included)
  double parameter = 0.0; ///< final target reduction (QEM) or target edge length (CGAL)
  int vertices = 0;       ///< vertices of the returned mesh
  double last_run_seconds = 0.0; ///< wall time of the run that produced the returned mesh
};

/// Quadric-error simplification (vtkQuadricDecimation, Garland & Heckbert 1997; the paper's
/// [39]) of the triangle mesh `in` to `target_vertices` vertices. The target reduction is
/// calibrated by secant steps inside a bisection bracket (at most 8 runs) until the vertex
/// count is within 1% of the target; the closest run is returned. Throws std::invalid_argument
/// for a target outside [4, vertices of `in`].
vtkSmartPointer<vtkPolyData> run_qem(vtkPolyData* in, int target_vertices, PeerInfo* info = nullptr);

/// True when srmesh was built with CGAL (the cgal_isotropic row exists).
bool cgal_available();

/// CGAL::Polygon_mesh_processing::isotropic_remeshing (Botsch & Kobbelt 2004) with a uniform
/// target edge length L calibrated to `target_vertices`: L0 from the area, A ~ V sqrt(3)/2 L^2
/// (equilateral triangles, F ~ 2V), then corrections, each a new run from the input, while the
/// count is more than 1% off: first L <- L sqrt(V(L) / V), then secant steps on log V(log L)
/// (at most 5 runs; the closest is returned). `iterations` remeshing iterations per run. Border
/// edges are constrained (resampled to L like the rest, never flipped or smoothed off the
/// border). The input goes through srmesh's cleaning stage first (clean_mesh, no component dropped). Throws
/// std::runtime_error when CGAL is not available or cannot build a mesh from `in`, and
/// std::invalid_argument for a target below 4.
vtkSmartPointer<vtkPolyData> run_cgal_isotropic(
  vtkPolyData* in, int target_vertices, int iterations = 5, PeerInfo* info = nullptr);

} // namespace peers
} // namespace srmesh
