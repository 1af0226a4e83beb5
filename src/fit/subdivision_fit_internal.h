// Private to src/fit: OpenSubdiv helpers and the per-patch fitter, one concept per file.
//   loop_subdivision.cpp  Far refiners and primvars (make_refiner, refine_positions, loop_refine)
//   patch_fitter.cpp      PatchFitter: the SDM fit of one patch, step by step
//   subdivision_fit.cpp   fit_arc_controls and fit_submeshes (checks, arc fits, worker threads)
#pragma once

#include "fit/subdivision_fit.h"

#include "mesh/closest_point.h"

#include <opensubdiv/far/topologyRefiner.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

namespace srmesh
{
namespace fit_internal
{

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// A position primvar for Far::PrimvarRefiner.
struct Point3
{
  double p[3] = { 0.0, 0.0, 0.0 };
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const Point3& s, double w)
  {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};

// A sparse stencil primvar: refining / limiting it gives the weights of the source points.
struct Stencil
{
  std::vector<std::pair<int, double>> w;
  void Clear(void* = nullptr) { w.clear(); }
  void AddWithWeight(const Stencil& s, double weight)
  {
    for (const auto& e : s.w)
    {
      w.push_back({ e.first, e.second * weight });
    }
  }
  void compact()
  {
    std::sort(w.begin(), w.end());
    std::vector<std::pair<int, double>> out;
    for (const auto& e : w)
    {
      if (!out.empty() && out.back().first == e.first)
      {
        out.back().second += e.second;
      }
      else
      {
        out.push_back(e);
      }
    }
    w.swap(out);
  }
};

using Refiner = std::unique_ptr<Far::TopologyRefiner>;

// loop_subdivision.cpp

/// A Loop topology refiner of the given faces, refined uniformly `levels` times (full topology
/// in the last level); `sharp_corners` are infinitely sharp.
Refiner make_refiner(const std::vector<int>& verts_per_face, const std::vector<int>& face_verts,
  int num_vertices, const std::vector<int>& sharp_corners,
  Sdc::Options::VtxBoundaryInterpolation boundary, int levels);

/// Refines coarse positions to the last level.
std::vector<Point3> refine_positions(
  const Far::TopologyRefiner& refiner, const std::vector<Point3>& coarse);

Point3 to_point(const Vec3& v);
inline Vec3 to_vec(const Point3& p) { return Vec3(p.p[0], p.p[1], p.p[2]); }

// patch_fitter.cpp

/// The segment's faces copied and normalised into [0,1]^3 (paper step 1), with their unit
/// normals.
struct LocalSurface
{
  TriMesh mesh;
  Vec3 lo = Vec3::Zero();
  double scale = 1.0;
  std::vector<Vec3> face_normal;
  Vec3 normalise(const Vec3& p) const { return Vec3((p - lo) / scale); }
  Vec3 denormalise(const Vec3& p) const { return Vec3(p * scale + lo); }
};

/// The level-L vertices on the patch's sides: fixed, with their boundary control points and
/// exact limit points (world coordinates) from the arc fits.
struct PatchBoundary
{
  std::vector<char> fixed;
  std::vector<Vec3> fixed_world;   ///< exact boundary limit points (world)
  std::vector<Vec3> fixed_control; ///< boundary control points (world)
};

/// Fits one patch (paper 3.2): fit(s) is the list of steps.
class PatchFitter
{
public:
  PatchFitter(const TriMesh& mesh, const Segmentation& seg, const PatchLayout& layout,
    const FitOptions& options, const std::vector<std::vector<Vec3>>& arc_controls,
    const std::vector<std::vector<Vec3>>& arc_limits, const std::vector<std::vector<int>>& faces,
    const ClosestPointQuery& surface, double diagonal);

  Submesh fit(int s) const;

private:
  LocalSurface local_surface(int s) const;
  PatchBoundary fix_boundary(const Patch& patch, const std::vector<std::vector<int>>& chains,
    int nv, Submesh& sub) const;
  std::vector<Vec3> initial_controls(const Patch& patch, const Far::TopologyRefiner& refiner,
    const PatchBoundary& boundary, const LocalSurface& local) const;
  double fit_error(const std::vector<Vec3>& x, const PatchBoundary& boundary,
    const LocalSurface& local) const;
  void sdm_iterations(const std::vector<Stencil>& lim, const std::vector<int>& unknown, int nu,
    const std::vector<std::pair<int, int>>& edges, const ClosestPointQuery& query,
    const PatchBoundary& boundary, const LocalSurface& local, std::vector<Vec3>& P,
    std::vector<Vec3>& X, Submesh& sub) const;
  bool solve_sdm_system(const std::vector<Stencil>& lim, const std::vector<int>& unknown,
    int nu, const std::vector<std::pair<int, int>>& edges, const ClosestPointQuery& query,
    const LocalSurface& local, const PatchBoundary& boundary, const std::vector<Vec3>& P,
    const std::vector<Vec3>& X, Eigen::VectorXd& sol) const;

  const TriMesh& mesh_;
  const Segmentation& seg_;
  const PatchLayout& layout_;
  const FitOptions& options_;
  const std::vector<std::vector<Vec3>>& arc_controls_;
  const std::vector<std::vector<Vec3>>& arc_limits_;
  const std::vector<std::vector<int>>& segment_faces_;
  const ClosestPointQuery& surface_;
  double diagonal_;
};

} // namespace fit_internal
} // namespace srmesh
