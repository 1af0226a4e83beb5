#include "peers.h"

#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace srmesh
{
namespace peers
{

vtkSmartPointer<vtkPolyData> run_qem(vtkPolyData* in, int target_vertices, PeerInfo* info)
{
  if (!in || in->GetNumberOfPolys() == 0)
  {
    throw std::invalid_argument("qem: the input has no triangles");
  }
  const vtkIdType nv = in->GetNumberOfPoints();
  if (target_vertices < 4 || target_vertices > nv)
  {
    throw std::invalid_argument("qem: target of " + std::to_string(target_vertices) +
      " vertices is outside [4, " + std::to_string(nv) + "]");
  }
  auto run = [&](double reduction) {
    auto q = vtkSmartPointer<vtkQuadricDecimation>::New();
    q->SetInputData(in);
    q->SetTargetReduction(reduction);
    q->Update();
    vtkSmartPointer<vtkPolyData> out = q->GetOutput();
    return out;
  };
  // Reduction r is on triangles; V_out ~ V (1 - r) on closed meshes. Secant steps in the
  // bracket [lo, hi] (vertex count decreases with r), bisection when a step leaves it.
  double lo = 0.0, hi = 1.0;
  double r = std::clamp(1.0 - static_cast<double>(target_vertices) / nv, 0.0, 0.999999);
  vtkSmartPointer<vtkPolyData> best;
  double best_r = r;
  long best_err = -1;
  double best_seconds = 0.0;
  int passes = 0;
  for (; passes < 8;)
  {
    const auto t0 = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkPolyData> out = run(r);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++passes;
    const long v = out->GetNumberOfPoints();
    const long err = std::labs(v - target_vertices);
    if (best_err < 0 || err < best_err)
    {
      best = out;
      best_err = err;
      best_r = r;
      best_seconds = seconds;
    }
    if (err <= target_vertices / 100)
    {
      break;
    }
    if (v > target_vertices)
    {
      lo = r;
    }
    else
    {
      hi = r;
    }
    double next = v > 0 ? 1.0 - (1.0 - r) * static_cast<double>(target_vertices) / v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi))
    {
      next = 0.5 * (lo + hi);
    }
    r = next;
  }
  if (info)
  {
    info->passes = passes;
    info->parameter = best_r;
    info->vertices = static_cast<int>(best->GetNumberOfPoints());
    info->last_run_seconds = best_seconds;
  }
  return best;
}

#ifndef SRMESH_HAVE_CGAL
bool cgal_available()
{
  return false;
}

vtkSmartPointer<vtkPolyData> run_cgal_isotropic(vtkPolyData*, int, int, PeerInfo*)
{
  throw std::runtime_error("cgal_isotropic: srmesh was built without CGAL");
}
#else
bool cgal_available()
{
  return true;
}
// run_cgal_isotropic: apps/peers_cgal.cxx (its own translation unit: CGAL is heavy).
#endif

} // namespace peers
} // namespace srmesh
