#include "remesh/remesh.h"

#include "mesh/topology.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace srmesh
{

long predicted_vertices(const PatchLayout& layout, int levels)
{
  return predicted_refined_vertices(control_mesh(layout), levels);
}

long predicted_refined_vertices(const TriMesh& control, int levels)
{
  const Topology topo(control);
  long v = 0;
  for (int i = 0; i < control.num_vertices(); ++i)
  {
    v += topo.is_used(i);
  }
  long e = topo.num_edges(), f = topo.num_faces();
  for (int l = 0; l < levels; ++l)
  {
    const long v2 = v + e;
    const long e2 = 2 * e + 3 * f;
    f *= 4;
    v = v2;
    e = e2;
  }
  return v;
}

long predicted_unshared_vertices(const std::vector<int>& sides_per_patch, int levels)
{
  long total = 0;
  for (int n : sides_per_patch)
  {
    long v = n + 1, e = 2L * n, f = n;
    for (int l = 0; l < levels; ++l)
    {
      const long v2 = v + e;
      const long e2 = 2 * e + 3 * f;
      f *= 4;
      v = v2;
      e = e2;
    }
    total += v;
  }
  return total;
}

int initial_sites_for_target(long target_vertices, int levels)
{
  const double per_site = 3.0 * std::pow(4.0, levels);
  return static_cast<int>(std::max(1.0, std::round(target_vertices / per_site)));
}

TargetedSegmentation segment_for_target(const TriMesh& mesh, long target_vertices, int levels,
  SegmentationOptions seg_options, const PatchOptions& patch_options, double tolerance)
{
  if (target_vertices < 1)
  {
    throw InvalidParameter("the target vertex count must be at least 1");
  }
  TargetedSegmentation t;
  int used = 0;
  {
    const Topology topo(mesh);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      used += topo.is_used(v);
    }
  }
  int m = std::min(initial_sites_for_target(target_vertices, levels), used);
  for (int run = 0; run < 2; ++run)
  {
    seg_options.sites = m;
    t.segmentation = segment_mesh(mesh, seg_options);
    t.layout = build_patches(mesh, t.segmentation, patch_options);
    t.sites_requested = m;
    t.predicted_vertices = predicted_vertices(t.layout, levels);
    t.runs = run + 1;
    const double ratio = double(target_vertices) / double(std::max(1L, t.predicted_vertices));
    if (std::abs(ratio - 1.0) <= tolerance)
    {
      break;
    }
    const int next = std::clamp(static_cast<int>(std::lround(m * ratio)), 1, used);
    if (next == m)
    {
      break;
    }
    m = next;
  }
  return t;
}

RemeshResult remesh(const TriMesh& mesh, const RemeshOptions& options)
{
  validate_mesh(mesh);
  if (options.levels < 0 || options.levels > 6)
  {
    throw InvalidParameter("levels must be in [0, 6]");
  }
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a) {
    return std::chrono::duration<double>(clock::now() - a).count();
  };
  auto stage = [&](const char* name) -> ProgressCallback {
    if (!options.progress)
    {
      return {};
    }
    return [&options, name](double f) { return options.progress(name, f); };
  };
  RemeshResult r;
  SegmentationOptions seg = options.segmentation;
  seg.lloyd_iterations = options.lloyd_iterations;
  seg.seed = options.seed;
  seg.progress = stage("segmentation");
  PatchOptions patches = options.patches;

  auto t0 = clock::now();
  if (options.sites > 0)
  {
    seg.sites = options.sites;
    r.segmentation = segment_mesh(mesh, seg);
    r.sites_requested = options.sites;
    r.seconds_segmentation = seconds(t0);
    t0 = clock::now();
    r.layout = build_patches(mesh, r.segmentation, patches);
  }
  else
  {
    long target = options.target_vertices;
    if (target <= 0)
    {
      const Topology topo(mesh);
      long used = 0;
      for (int v = 0; v < mesh.num_vertices(); ++v)
      {
        used += topo.is_used(v);
      }
      target = std::max(1L, std::lround(0.3 * used));
    }
    TargetedSegmentation t = segment_for_target(mesh, target, options.levels, seg, patches);
    r.segmentation = std::move(t.segmentation);
    r.layout = std::move(t.layout);
    r.sites_requested = t.sites_requested;
    r.seconds_segmentation = seconds(t0);
    t0 = clock::now();
  }
  r.seconds_patches = seconds(t0);

  t0 = clock::now();
  FitOptions fit = options.fit;
  fit.levels = options.levels;
  fit.progress = stage("fitting");
  r.submeshes = fit_submeshes(mesh, r.segmentation, r.layout, fit);
  r.seconds_fit = seconds(t0);

  t0 = clock::now();
  StitchOptions st = options.stitch;
  st.progress = stage("stitching");
  r.stitch = stitch_submeshes(mesh, r.layout, r.submeshes, st);
  r.mesh = r.stitch.mesh;
  r.seconds_stitch = seconds(t0);
  return r;
}

} // namespace srmesh
