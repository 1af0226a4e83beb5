// The Lloyd relaxation of the CVT (paper 2.1): sites move to the vertex nearest their region's
// weighted centroid, in steps that never raise the energy of eq. 3.
#include "segment/segmentation_internal.h"

#include <algorithm>
#include <utility>

namespace srmesh
{
namespace segmentation_internal
{
namespace
{

/// Lloyd step: each site moves to the vertex of its region closest to the region's weighted
/// centroid (paper 2.1). Regions without weight keep their site.
std::vector<int> lloyd_step(const TriMesh& mesh, const std::vector<double>& weight,
  const std::vector<int>& sites, const std::vector<int>& label)
{
  const int m = static_cast<int>(sites.size());
  std::vector<Vec3> sum(m, Vec3::Zero());
  std::vector<double> w(m, 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (label[v] >= 0)
    {
      sum[label[v]] += weight[v] * mesh.points[v];
      w[label[v]] += weight[v];
    }
  }
  std::vector<Vec3> centroid(m);
  std::vector<double> best(m, kInf);
  std::vector<int> next = sites;
  for (int i = 0; i < m; ++i)
  {
    if (w[i] > 0.0)
    {
      centroid[i] = sum[i] / w[i];
      best[i] = (mesh.points[sites[i]] - centroid[i]).squaredNorm();
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    const int i = label[v];
    if (i >= 0 && w[i] > 0.0)
    {
      const double d = (mesh.points[v] - centroid[i]).squaredNorm();
      if (d < best[i])
      {
        best[i] = d;
        next[i] = v;
      }
    }
  }
  return next;
}

/// The sites that `moved` moves, largest decrease of their region's energy (under the current
/// labelling) first, as (energy change, site index).
std::vector<std::pair<double, int>> moves_by_gain(const TriMesh& mesh,
  const std::vector<double>& weight, const std::vector<int>& sites,
  const std::vector<int>& moved, const std::vector<int>& label)
{
  const int n = mesh.num_vertices();
  std::vector<std::pair<double, int>> gain;
  std::vector<double> e_old(sites.size(), 0.0), e_new(sites.size(), 0.0);
  for (int v = 0; v < n; ++v)
  {
    const int i = label[v];
    if (i >= 0 && moved[i] != sites[i])
    {
      e_old[i] += weight[v] * (mesh.points[v] - mesh.points[sites[i]]).squaredNorm();
      e_new[i] += weight[v] * (mesh.points[v] - mesh.points[moved[i]]).squaredNorm();
    }
  }
  for (std::size_t i = 0; i < sites.size(); ++i)
  {
    if (moved[i] != sites[i])
    {
      gain.emplace_back(e_new[i] - e_old[i], static_cast<int>(i));
    }
  }
  std::sort(gain.begin(), gain.end());
  return gain;
}

/// One Lloyd iteration: the moves of lloyd_step (pinned sites stay), all tried at once; when
/// the geodesic relabelling undoes the Euclidean decrease (eq. 3 is Euclidean, the labels are
/// geodesic), the better half of the moves is retried, a few times. Only the regions of the
/// moved sites are marched again. Updates `sites`, `fm` and `energy` and returns true when a
/// set of moves does not raise the energy; otherwise keeps the old state (so the relaxation is
/// monotone by construction) and returns false.
bool lloyd_iteration(const TriMesh& mesh, const FastMarching& marching,
  const std::vector<double>& weight, const std::vector<char>& pinned, std::vector<int>& sites,
  FastMarchingResult& fm, double& energy)
{
  std::vector<int> moved = lloyd_step(mesh, weight, sites, fm.source);
  for (std::size_t i = 0; i < pinned.size(); ++i)
  {
    if (pinned[i])
    {
      moved[i] = sites[i];
    }
  }
  const std::vector<std::pair<double, int>> gain =
    moves_by_gain(mesh, weight, sites, moved, fm.source);
  for (std::size_t count = gain.size(); count > 0; count /= 2)
  {
    std::vector<int> next = sites;
    for (std::size_t j = 0; j < count; ++j)
    {
      next[gain[j].second] = moved[gain[j].second];
    }
    FastMarchingResult fm_next = marching.run_incremental(fm, sites, next);
    const double e_next = cvt_energy(mesh, weight, next, fm_next.source);
    if (e_next <= energy)
    {
      sites = std::move(next);
      fm = std::move(fm_next);
      energy = e_next;
      return true;
    }
    if (count < gain.size() / 8)
    {
      break;
    }
  }
  return false;
}

} // namespace

double cvt_energy(const TriMesh& mesh, const std::vector<double>& weight,
  const std::vector<int>& sites, const std::vector<int>& label)
{
  double e = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (label[v] >= 0)
    {
      e += weight[v] * (mesh.points[v] - mesh.points[sites[label[v]]]).squaredNorm();
    }
  }
  return e;
}

FastMarchingResult lloyd_relaxation(const TriMesh& mesh, const FastMarching& marching,
  const std::vector<double>& weight, const std::vector<char>& pinned,
  const SegmentationOptions& options, std::vector<int>& sites, Segmentation& result)
{
  FastMarchingResult fm = marching.run(sites);
  double energy = cvt_energy(mesh, weight, sites, fm.source);
  const int iterations = options.lloyd_iterations;
  bool stalled = false;
  for (int it = 0; it < iterations; ++it)
  {
    if (!stalled)
    {
      stalled = !lloyd_iteration(mesh, marching, weight, pinned, sites, fm, energy);
      result.lloyd_iterations_done += stalled ? 0 : 1;
    }
    result.lloyd_energy.push_back(energy);
    report_progress(options.progress, 0.05 + 0.75 * (it + 1) / std::max(1, iterations));
  }
  return fm;
}

} // namespace segmentation_internal
} // namespace srmesh
