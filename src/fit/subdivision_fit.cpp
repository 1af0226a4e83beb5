// fit_submeshes: the input checks, the surface of every segment, the boundary control points of
// every arc (fit_arc_controls) and the patches fitted on worker threads (patch_fitter.cpp).
#include "fit/subdivision_fit.h"

#include "fit/subdivision_fit_internal.h"
#include "mesh/threads.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace srmesh
{
namespace
{

using namespace fit_internal;

// The options in range, the segmentation and layout of the mesh's size, and the output under
// options.max_triangles.
void check_fit_inputs(const TriMesh& mesh, const Segmentation& seg, const PatchLayout& layout,
  const FitOptions& options)
{
  if (options.levels < 0 || options.levels > 6)
  {
    throw InvalidParameter("fit_submeshes: levels must be in [0, 6]");
  }
  if (options.max_iterations < 0)
  {
    throw InvalidParameter("fit_submeshes: max_iterations must be >= 0");
  }
  if (!(options.tangent_weight >= 0.0 && options.tangent_weight <= 1.0))
  {
    throw InvalidParameter("fit_submeshes: tangent_weight must be in [0, 1]");
  }
  if (!(options.fairness >= 0.0) || !(options.tolerance >= 0.0))
  {
    throw InvalidParameter("fit_submeshes: fairness and tolerance must be >= 0");
  }
  if (options.threads < 1)
  {
    throw InvalidParameter("fit_submeshes: threads must be >= 1");
  }
  if (seg.label.size() != mesh.points.size() || layout.patches.size() != seg.sites.size())
  {
    throw InvalidInput("fit_submeshes: the segmentation and the layout do not match the mesh");
  }
  long long triangles = 0;
  for (const Patch& p : layout.patches)
  {
    triangles += static_cast<long long>(p.sides.size()) << (2 * options.levels);
  }
  if (triangles > options.max_triangles)
  {
    throw InvalidParameter("fit_submeshes: " + std::to_string(triangles) +
      " triangles at this level exceed the limit of " + std::to_string(options.max_triangles));
  }
}

// The segment's own surface for the closest points: the faces with a vertex in the segment,
// plus one ring of faces around them (merged / clustered corners may sit just outside).
std::vector<std::vector<int>> segment_surfaces(const TriMesh& mesh, const Segmentation& seg, int ns)
{
  std::vector<std::vector<int>> faces(ns);
  std::vector<std::vector<int>> vertex_faces(mesh.points.size());
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertex_faces[mesh.faces[f][k]].push_back(f);
    }
  }
  std::vector<int> mark(mesh.faces.size(), -1), vmark(mesh.points.size(), -1);
  std::vector<std::vector<int>> members(ns);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (seg.label[v] >= 0 && seg.label[v] < ns)
    {
      members[seg.label[v]].push_back(v);
    }
  }
  for (int s = 0; s < ns; ++s)
  {
    std::vector<int> ring;
    for (int v : members[s])
    {
      for (int f : vertex_faces[v])
      {
        for (int k = 0; k < 3; ++k)
        {
          const int w = mesh.faces[f][k];
          if (vmark[w] != s)
          {
            vmark[w] = s;
            ring.push_back(w);
          }
        }
      }
    }
    for (int v : ring)
    {
      for (int f : vertex_faces[v])
      {
        if (mark[f] != s)
        {
          mark[f] = s;
          faces[s].push_back(f);
        }
      }
    }
    std::sort(faces[s].begin(), faces[s].end());
  }
  for (int s = 0; s < ns; ++s)
  {
    if (faces[s].empty())
    {
      throw InvalidInput("fit_submeshes: segment " + std::to_string(s) + " has no faces");
    }
  }
  return faces;
}

// Fits every patch, the calling thread and options.threads - 1 workers taking the next patch
// in turn; the first failure stops the others and is rethrown.
std::vector<Submesh> fit_patches(const PatchFitter& fitter, int ns, const FitOptions& options)
{
  std::vector<Submesh> out(ns);
  std::atomic<int> next(0);
  std::atomic<bool> stop(false);
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<int> done(0);
  // Fits patch s (the calling thread also reports progress); the first failure is kept and
  // stops every thread.
  auto fit_one = [&](int s, bool report) {
    try
    {
      out[s] = fitter.fit(s);
      if (report)
      {
        report_progress(options.progress, static_cast<double>(++done) / ns);
      }
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
      stop = true;
    }
  };
  auto work = [&]() {
    while (!stop)
    {
      const int s = next++;
      if (s >= ns)
      {
        return;
      }
      fit_one(s, false);
      ++done;
    }
  };
  // ThreadGroup: a worker that cannot be started (out of memory) is no std::terminate.
  ThreadGroup workers;
  for (int t = 1; t < std::min(options.threads, ns); ++t)
  {
    workers.run(work);
  }
  // The calling thread works too and reports progress.
  while (!stop)
  {
    const int s = next++;
    if (s >= ns)
    {
      break;
    }
    fit_one(s, true);
  }
  workers.join();
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  return out;
}

} // namespace

std::vector<Vec3> fit_arc_controls(const std::vector<Vec3>& polyline, int levels,
  std::vector<Vec3>* limits, const std::function<Vec3(const Vec3&)>& project)
{
  const int m = 1 << levels;
  // Targets at uniform arc length.
  std::vector<double> cum(polyline.size(), 0.0);
  for (size_t i = 1; i < polyline.size(); ++i)
  {
    cum[i] = cum[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  }
  const double total = cum.back();
  std::vector<Vec3> t(m + 1);
  t[0] = polyline.front();
  t[m] = polyline.back();
  size_t seg = 0;
  for (int k = 1; k < m; ++k)
  {
    const double target = total * k / m;
    while (seg + 2 < polyline.size() && cum[seg + 1] < target)
    {
      ++seg;
    }
    const double len = cum[seg + 1] - cum[seg];
    const double u = len > 0.0 ? std::min(1.0, std::max(0.0, (target - cum[seg]) / len)) : 0.0;
    t[k] = polyline[seg] + u * (polyline[seg + 1] - polyline[seg]);
    if (project)
    {
      t[k] = project(t[k]);
    }
  }
  // Solve (Q_{k-1} + 4 Q_k + Q_{k+1}) / 6 = t_k, k = 1..m-1, Q_0 = t_0, Q_m = t_m (Thomas).
  std::vector<Vec3> q(m + 1);
  q[0] = t[0];
  q[m] = t[m];
  if (m > 1)
  {
    const int nk = m - 1;
    std::vector<double> c(nk);
    std::vector<Vec3> d(nk);
    for (int i = 0; i < nk; ++i)
    {
      Vec3 rhs = 6.0 * t[i + 1];
      if (i == 0)
      {
        rhs -= q[0];
      }
      if (i == nk - 1)
      {
        rhs -= q[m];
      }
      const double denom = 4.0 - (i > 0 ? c[i - 1] : 0.0);
      c[i] = 1.0 / denom;
      d[i] = (rhs - (i > 0 ? d[i - 1] : Vec3::Zero())) / denom;
    }
    for (int i = nk - 1; i >= 0; --i)
    {
      q[i + 1] = (i + 1 < nk) ? Vec3(d[i] - c[i] * q[i + 2]) : d[i];
    }
  }
  if (limits)
  {
    *limits = t;
  }
  return q;
}

std::vector<Submesh> fit_submeshes(const TriMesh& mesh, const Segmentation& seg,
  const PatchLayout& layout, const FitOptions& options)
{
  validate_mesh(mesh);
  check_fit_inputs(mesh, seg, layout, options);
  const int ns = static_cast<int>(layout.patches.size());
  const std::vector<std::vector<int>> faces = segment_surfaces(mesh, seg, ns);
  // Boundary control points, once per arc in the arc's own direction.
  const ClosestPointQuery surface(mesh);
  std::vector<std::vector<Vec3>> controls(layout.arcs.size()), limits(layout.arcs.size());
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    controls[a] = fit_arc_controls(layout.arcs[a].polyline, options.levels, &limits[a],
      [&](const Vec3& p) { return surface.closest(p).point; });
  }
  const double diagonal = std::max(bounding_box_diagonal(mesh.points), 1e-300);
  PatchFitter fitter(mesh, seg, layout, options, controls, limits, faces, surface, diagonal);
  return fit_patches(fitter, ns, options);
}

} // namespace srmesh
