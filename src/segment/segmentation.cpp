// segment_mesh: the driver of the segmentation, one step per file (see segmentation_internal.h).
#include "segment/segmentation.h"

#include "curvature/curvature.h"
#include "segment/segmentation_internal.h"

#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace srmesh
{
namespace
{

using namespace segmentation_internal;

void check_options(const SegmentationOptions& o, int used)
{
  if (o.sites < 1)
  {
    throw InvalidParameter(
      "segmentation: the number of sites must be at least 1 (got " + std::to_string(o.sites) + ")");
  }
  if (o.lloyd_iterations < 0)
  {
    throw InvalidParameter("segmentation: the number of Lloyd iterations must be at least 0 (got " +
      std::to_string(o.lloyd_iterations) + ")");
  }
  if (o.sites > used)
  {
    throw InvalidParameter("segmentation: " + std::to_string(o.sites) +
      " sites requested but the mesh has only " + std::to_string(used) + " used vertices");
  }
  if (o.density_mode == DensityMode::Adapted)
  {
    if (!(o.density_floor >= 0.0) || !std::isfinite(o.density_floor))
    {
      throw InvalidParameter("segmentation: the density floor must be finite and >= 0");
    }
    if (!(o.density_exponent > 0.0) || !std::isfinite(o.density_exponent))
    {
      throw InvalidParameter("segmentation: the density exponent must be finite and > 0");
    }
    if (!(o.density_clamp > 0.0))
    {
      throw InvalidParameter("segmentation: the density clamp must be > 0");
    }
  }
  if (o.max_split_rounds < 1)
  {
    throw InvalidParameter("segmentation: the number of split rounds must be at least 1");
  }
}

// Number of vertices used by a face.
int count_used_vertices(const Topology& topo, int n)
{
  int used = 0;
  for (int v = 0; v < n; ++v)
  {
    used += topo.is_used(v) ? 1 : 0;
  }
  return used;
}

/// The curvature density D of every vertex (options.curvature_density when given, else
/// computed) into `density`; returns the mixed vertex areas.
std::vector<double> curvature_density_and_areas(
  const TriMesh& mesh, const SegmentationOptions& options, std::vector<double>& density)
{
  const int n = mesh.num_vertices();
  std::vector<double> area;
  if (options.curvature_density.empty())
  {
    CurvatureResult curv = compute_curvature(mesh);
    density = std::move(curv.density);
    area = std::move(curv.area);
  }
  else
  {
    if (static_cast<int>(options.curvature_density.size()) != n)
    {
      throw InvalidParameter("segmentation: the curvature density has " +
        std::to_string(options.curvature_density.size()) + " values for " + std::to_string(n) +
        " vertices");
    }
    density = options.curvature_density;
    area = mixed_vertex_areas(mesh);
  }
  return area;
}

/// The CVT weight of every vertex, area x rho (0 on unused vertices); sharp creases are taken
/// out of the curvature density first when options.crease_angle asks for it.
std::vector<double> site_weights(const TriMesh& mesh, const Topology& topo,
  const std::vector<double>& density, const std::vector<double>& area,
  const SegmentationOptions& options)
{
  const int n = mesh.num_vertices();
  const std::vector<double> rho = cvt_density(
    options.crease_angle > 0.0 && options.density_mode == DensityMode::Adapted
      ? crease_free_density(mesh, topo, density, options.crease_angle)
      : density,
    area, options);
  std::vector<double> weight(n, 0.0);
  for (int v = 0; v < n; ++v)
  {
    weight[v] = topo.is_used(v) ? area[v] * rho[v] : 0.0;
  }
  return weight;
}

} // namespace

Segmentation segment_mesh(const TriMesh& mesh, const SegmentationOptions& options)
{
  validate_mesh(mesh);
  const Topology topo(mesh);
  check_options(options, count_used_vertices(topo, mesh.num_vertices()));
  const ProgressCallback& progress = options.progress;
  report_progress(progress, 0.0);

  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t0)
  { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto t0 = Clock::now();
  Segmentation result;
  // 1. Curvature density D and vertex areas.
  const std::vector<double> area = curvature_density_and_areas(mesh, options, result.density);
  report_progress(progress, 0.05);
  result.seconds_curvature = seconds_since(t0);
  t0 = Clock::now();

  // 2. Initial sites from the CVT weights, pinned sites in place.
  const std::vector<double> weight = site_weights(mesh, topo, result.density, area, options);
  std::vector<int> comp;
  const int num_comp = vertex_components(mesh, comp);
  std::vector<int> sites =
    initial_sites(mesh.points, weight, area, comp, num_comp, options.sites, options.seed);
  const std::vector<char> pinned = pin_sites(mesh, comp, options.pinned_sites, sites);

  // 3. Lloyd relaxation and the geodesic labelling of its final sites (eq. 6).
  const FastMarching marching(mesh, topo);
  FastMarchingResult fm =
    lloyd_relaxation(mesh, marching, weight, pinned, options, sites, result);
  result.seconds_lloyd = seconds_since(t0);
  t0 = Clock::now();

  // 4. Invariants: connected segments whose subcomplex is a disk.
  std::vector<int> label = std::move(fm.source);
  std::vector<double> distance = std::move(fm.distance);
  result.split_rounds =
    make_segments_disks(mesh, topo, marching, options, sites, label, distance);

  // 5. Result, face and vertex types.
  for (std::size_t i = 0; i < sites.size(); ++i)
  {
    distance[sites[i]] = 0.0;
  }
  result.sites = std::move(sites);
  result.label = std::move(label);
  result.distance = std::move(distance);
  classify_faces_and_vertices(mesh, result.label, result.face_type, result.vertex_type);
  result.seconds_invariants = seconds_since(t0);
  report_progress(progress, 1.0);
  return result;
}

} // namespace srmesh
