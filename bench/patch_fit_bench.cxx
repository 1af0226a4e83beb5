// Measures stages 3-4 on real meshes: patch_fit_bench MESH [SITES=300] [LEVELS...]
// Environment (for parameter studies): SR_TANGENT_WEIGHT, SR_FAIRNESS, SR_ITERATIONS override
// the FitOptions defaults.
// The segmentation is the test-only graph-geodesic nearest-site labelling of farthest-point
// sites (tests/test_labelling.h), or with SR_CVT=1 the CVT segmentation of src/segment
// (segment_mesh, default options).
#include "cli.h"
#include "../tests/test_labelling.h"

#include "fit/subdivision_fit.h"
#include "mesh/closest_point.h"
#include "patch/patch_builder.h"
#include "segment/segmentation.h"

#include "vtkSRMeshConvertInternal.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <string>

using namespace srmesh;

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: patch_fit_bench MESH [SITES] [LEVELS...]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int sites = argc > 2 ? std::atoi(argv[2]) : 300;
  std::vector<int> levels;
  for (int i = 3; i < argc; ++i)
  {
    levels.push_back(std::atoi(argv[i]));
  }
  if (levels.empty())
  {
    levels = { 1, 2 };
  }
  const TriMesh mesh = srmesh::cli::read_trimesh(path);
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  Segmentation seg;
  if (getenv("SR_CVT"))
  {
    SegmentationOptions so;
    so.sites = sites;
    seg = segment_mesh(mesh, so);
  }
  else
  {
    seg = test::dijkstra_segmentation(mesh, sites);
  }
  const int bad = test::count_non_disks(mesh, seg.label, static_cast<int>(seg.sites.size()));
  auto t1 = clock::now();
  std::printf("%s: %d vertices, %d faces, %d sites, %d non-disk segments, labelling %.2f s\n",
    path.c_str(), mesh.num_vertices(), mesh.num_faces(), sites, bad,
    std::chrono::duration<double>(t1 - t0).count());
  const PatchLayout layout = build_patches(mesh, seg);
  auto t2 = clock::now();
  std::map<int, int> hist, orig;
  int hex = 0, minc = 1000;
  for (const Patch& p : layout.patches)
  {
    const int n = static_cast<int>(p.sides.size());
    ++hist[n];
    ++orig[p.original_corners];
    hex += n == 6;
    minc = std::min(minc, n);
  }
  std::printf("patches: %zu, corners %zu, arcs %zu, hexagons %.1f%%, min corners %d, %.3f s\n  "
              "corner histogram:",
    layout.patches.size(), layout.corners.size(), layout.arcs.size(),
    100.0 * hex / layout.patches.size(), minc, std::chrono::duration<double>(t2 - t1).count());
  for (auto& kv : hist)
  {
    std::printf(" %d:%d", kv.first, kv.second);
  }
  std::printf("\n  before median rule:");
  for (auto& kv : orig)
  {
    std::printf(" %d:%d", kv.first, kv.second);
  }
  std::printf("\n");
  {
    std::vector<double> len;
    for (const PatchArc& a : layout.arcs)
    {
      double l = 0.0;
      for (size_t i = 1; i < a.polyline.size(); ++i)
      {
        l += (a.polyline[i] - a.polyline[i - 1]).norm();
      }
      len.push_back(l);
    }
    std::vector<double> sorted = len;
    std::sort(sorted.begin(), sorted.end());
    const double med = sorted[sorted.size() / 2];
    int below10 = 0, below35 = 0;
    for (double l : len)
    {
      below10 += l < 0.1 * med;
      below35 += l < 0.35 * med;
    }
    std::printf("  arcs shorter than 0.1 / 0.35 x median: %d / %d of %zu; shortest %.3f x median\n",
      below10, below35, len.size(), sorted.front() / med);
  }
  const double diag = bounding_box_diagonal(mesh.points);
  ClosestPointQuery query(mesh);
  for (int L : levels)
  {
    FitOptions fo;
    fo.levels = L;
    if (getenv("SR_TANGENT_WEIGHT"))
    {
      fo.tangent_weight = std::atof(getenv("SR_TANGENT_WEIGHT"));
    }
    if (getenv("SR_FAIRNESS"))
    {
      fo.fairness = std::atof(getenv("SR_FAIRNESS"));
    }
    if (getenv("SR_ITERATIONS"))
    {
      fo.max_iterations = std::atoi(getenv("SR_ITERATIONS"));
    }
    auto t3 = clock::now();
    const auto subs = fit_submeshes(mesh, seg, layout, fo);
    auto t4 = clock::now();
    long long tris = 0;
    bool counts_ok = true, monotone = true;
    double sum = 0.0, worst = 0.0, first = 0.0, last = 0.0;
    long long nv = 0, inv = 0, small_angles = 0, small_boundary = 0, small_corner = 0,
              small_at_corner_vertex = 0;
    double min_angle = 180.0;
    double isum = 0.0;
    double iters = 0;
    for (size_t s = 0; s < subs.size(); ++s)
    {
      const Submesh& sm = subs[s];
      tris += sm.mesh.num_faces();
      counts_ok &= sm.mesh.num_faces() ==
        static_cast<int>(layout.patches[s].sides.size()) << (2 * L);
      for (size_t i = 1; i < sm.fit_error.size(); ++i)
      {
        monotone &= sm.fit_error[i] <= sm.fit_error[i - 1];
      }
      if (getenv("DBG") && sm.fit_error.back() > 1e-3)
      {
        double q = 0;
        for (const Vec3& p : sm.mesh.points) q += query.closest(p).distance2;
        std::printf("patch 0: fit_error %g, measured %g, nv %d\n", sm.fit_error.back(), std::sqrt(q / sm.mesh.num_vertices()) / diag, sm.mesh.num_vertices());
        for (double e : sm.fit_error) std::printf(" %g", e);
        std::printf("\n");
      }
      for (const Face& f : sm.mesh.faces)
      {
        for (int k = 0; k < 3; ++k)
        {
          const Vec3 a = sm.mesh.points[f[(k + 1) % 3]] - sm.mesh.points[f[k]];
          const Vec3 b = sm.mesh.points[f[(k + 2) % 3]] - sm.mesh.points[f[k]];
          const double ang = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
          min_angle = std::min(min_angle, ang);
          small_angles += ang < 10.0;
          const bool touches = sm.corner[f[0]] >= 0 || sm.arc[f[0]] >= 0 || sm.corner[f[1]] >= 0 ||
            sm.arc[f[1]] >= 0 || sm.corner[f[2]] >= 0 || sm.arc[f[2]] >= 0;
          small_boundary += (ang < 10.0 && touches);
          const bool at_corner = sm.corner[f[0]] >= 0 || sm.corner[f[1]] >= 0 || sm.corner[f[2]] >= 0;
          small_corner += (ang < 10.0 && at_corner);
          small_at_corner_vertex += (ang < 10.0 && sm.corner[f[k]] >= 0);
        }
      }
      first += sm.fit_error.front();
      last += sm.fit_error.back();
      iters += sm.fit_error.size() - 1;
      for (int v = 0; v < sm.mesh.num_vertices(); ++v)
      {
        const Vec3& p = sm.mesh.points[v];
        const double d2 = query.closest(p).distance2;
        if (sm.corner[v] < 0 && sm.arc[v] < 0)
        {
          isum += d2;
          ++inv;
        }
        sum += d2;
        worst = std::max(worst, std::sqrt(d2));
        ++nv;
      }
    }
    std::printf("L=%d: %lld triangles (counts %s), FitError %s, mean FitError %.3g%% -> %.3g%%, "
                "%.1f iterations/patch, RMS distance to input %.4f%% of diagonal (interior vertices "
                "%.4f%%, max %.3f%%), fit %.2f s\n",
      L, tris, counts_ok ? "ok" : "WRONG", monotone ? "monotone" : "NOT MONOTONE",
      100.0 * first / subs.size(), 100.0 * last / subs.size(), iters / subs.size(),
      100.0 * std::sqrt(sum / nv) / diag, 100.0 * std::sqrt(isum / std::max(1LL, inv)) / diag,
      100.0 * worst / diag,
      std::chrono::duration<double>(t4 - t3).count());
    std::printf("  submesh min angle %.2f deg, %lld angles < 10 deg (%lld in triangles touching the "
                "boundary, %lld touching a corner, %lld of them the angle at the corner)\n",
      min_angle, small_angles, small_boundary, small_corner, small_at_corner_vertex);
  }
  return 0;
}
