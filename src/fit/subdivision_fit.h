// Stage 4: SDM-based Loop subdivision surface fitting of every patch (paper 3.2).
//
// For each patch: the segment is normalised into [0,1]^3 (paper step 1); the patch fan (centre +
// corners) is Loop-refined L times with OpenSubdiv Far (corners infinitely sharp, boundary edges
// sharp, so every side is a curve between its two corners); the limit positions of the refined
// vertices are a sparse linear map of the refined control points, taken from OpenSubdiv's limit
// masks (PrimvarRefiner::Limit on sparse stencils); the interior control points then minimise the
// squared distance energy of Wang, Pottmann & Liu ("Fitting B-spline curves to point clouds by
// curvature-based squared distance minimization", ACM TOG 2006; applied to subdivision surfaces
// by Cheng, Wang et al. 2004/2008): per limit point x_i with foot point f_i and normal n_i
//   ((x_i - f_i).n_i)^2 + w_t |(x_i - f_i) - ((x_i - f_i).n_i) n_i|^2
// plus a small membrane fairness term, solved as sparse normal equations (Eigen SimplicialLDLT)
// and repeated with new foot points (paper steps 4-7).
// Boundary: the control points of each side are fitted once per ARC, in the arc's own direction,
// so that the side's limit points interpolate the arc polyline at uniform arc length (the
// boundary is a cubic B-spline: limit = (Q_{k-1} + 4 Q_k + Q_{k+1}) / 6, corners interpolated).
// Both patches of an arc therefore get exactly the same boundary vertices.
#pragma once

#include "mesh/tri_mesh.h"
#include "patch/patch_layout.h"
#include "segment/segmentation.h"

#include <functional>
#include <vector>

namespace srmesh
{

struct FitOptions
{
  /// Loop subdivision levels L of every patch (paper: 1). Range 0..6.
  int levels = 1;
  /// Cap on the SDM iterations per patch (>= 0; paper step 7). 0 = no fitting (the refined
  /// patch at its limit positions).
  int max_iterations = 10;
  /// Stop when an iteration improves the RMS error by less than this fraction.
  double tolerance = 1e-3;
  /// SDM tangent weight w_t in [0, 1] (a constant: curvature is not used; 1 = point distance).
  double tangent_weight = 0.2;
  /// Membrane fairness weight (per refined edge, in the normalised cube), >= 0.
  double fairness = 1e-4;
  /// Start the interior control points from the membrane interpolation of the boundary control
  /// points and the centre (false: from the refined coarse fan).
  bool membrane_start = true;
  /// Worker threads (>= 1); the results do not depend on it.
  int threads = 2;
  /// Refuse to run when the submeshes would have more triangles than this.
  long long max_triangles = 20000000;
  ProgressCallback progress;
};

/// Fits one submesh per patch of `layout` (submeshes[s].segment == s).
/// Throws InvalidParameter for options out of range, InvalidInput when the layout and the
/// segmentation do not match the mesh, ProcessingError when a patch cannot be refined.
std::vector<Submesh> fit_submeshes(const TriMesh& mesh, const Segmentation& seg,
  const PatchLayout& layout, const FitOptions& options = FitOptions());

/// The refined vertex positions (not limit positions) of OpenSubdiv's Loop scheme applied
/// `levels` times to a mesh (smooth boundaries: VTX_BOUNDARY_EDGE_ONLY), with its faces.
TriMesh loop_refine(const TriMesh& mesh, int levels);

/// The boundary control points of an arc at level L: Q_0 .. Q_{2^L} (Q_0 = first polyline point,
/// Q_{2^L} = last) such that the B-spline limit points (Q_{k-1} + 4 Q_k + Q_{k+1}) / 6 sit on
/// the polyline at uniform arc length k / 2^L, each moved by `project` when given (the fit
/// projects them onto the input surface: a polyline chord near a moved corner may cut through
/// it). `limits` receives those limit points.
std::vector<Vec3> fit_arc_controls(const std::vector<Vec3>& polyline, int levels,
  std::vector<Vec3>* limits = nullptr, const std::function<Vec3(const Vec3&)>& project = {});

} // namespace srmesh
