// Benchmark and measurement tool for the segmentation stage (never run by ctest).
//
//   bench_segmentation [--sites M] [--iterations K] [--seed S] [--floor F] [--exponent G]
//                      [--clamp C] [--paper] MESH...
//
// For each mesh prints vertices, sites requested/obtained, seconds per stage (read,
// curvature, Lloyd, invariants, total including I/O), whether every segment is a disk, the
// Spearman rank correlation between segment area and the segment's area-weighted mean
// Curvature_Density, and the size gradation between neighbouring segments (median and 90th
// percentile of max(area)/min(area) over adjacent segment pairs).
#include "cli.h"
#include "vtkSRMeshConvertInternal.h"

#include "curvature/curvature.h"
#include "mesh/topology.h"
#include "segment/segmentation.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace
{

vtkSmartPointer<vtkPolyData> read(const std::string& path)
{
  return srmesh::cli::read_mesh(path);
}

std::vector<double> ranks(const std::vector<double>& x)
{
  std::vector<int> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < idx.size();)
  {
    std::size_t j = i;
    while (j + 1 < idx.size() && x[idx[j + 1]] == x[idx[i]])
    {
      ++j;
    }
    for (std::size_t k = i; k <= j; ++k)
    {
      r[idx[k]] = 0.5 * (i + j);
    }
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b)
{
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

double quantile(std::vector<double> x, double q)
{
  if (x.empty())
  {
    return 0.0;
  }
  std::sort(x.begin(), x.end());
  return x[static_cast<std::size_t>(q * (x.size() - 1))];
}

} // namespace

int main(int argc, char** argv)
{
  srmesh::SegmentationOptions options;
  options.sites = 300;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return std::string(argv[++i]); };
    if (a == "--sites")
      options.sites = std::stoi(next());
    else if (a == "--iterations")
      options.lloyd_iterations = std::stoi(next());
    else if (a == "--seed")
      options.seed = std::stoull(next());
    else if (a == "--floor")
      options.density_floor = std::stod(next());
    else if (a == "--exponent")
      options.density_exponent = std::stod(next());
    else if (a == "--clamp")
      options.density_clamp = std::stod(next());
    else if (a == "--paper")
      options.density_mode = srmesh::DensityMode::Paper;
    else
      files.push_back(a);
  }
  std::printf("%-26s %7s %5s %5s %6s %6s %6s %6s %6s %5s %4s %5s %7s %6s %6s\n", "mesh", "verts",
    "sites", "segs", "read", "curv", "lloyd", "invar", "total", "iters", "spl", "disks", "rank",
    "nbmed", "nb90");
  std::printf("(strict = segments whose type-I faces form one manifold disk with one boundary loop "
              "covering all the segment's vertices)\n");
  for (const std::string& file : files)
  {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    vtkSmartPointer<vtkPolyData> pd = read(file);
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(pd);
    const double t_read = std::chrono::duration<double>(Clock::now() - t0).count();
    srmesh::Segmentation seg;
    try
    {
      seg = srmesh::segment_mesh(mesh, options);
    }
    catch (const srmesh::Error& e)
    {
      std::printf("%-26s error: %s\n", file.c_str(), e.what());
      continue;
    }
    const double t_total = std::chrono::duration<double>(Clock::now() - t0).count();
    const int m = static_cast<int>(seg.sites.size());
    const std::vector<bool> disk = srmesh::segment_is_disk(mesh, seg.label, m);
    const int disks = static_cast<int>(std::count(disk.begin(), disk.end(), true));
    // Segment areas and area-weighted mean density.
    const std::vector<double> area = srmesh::mixed_vertex_areas(mesh);
    std::vector<double> seg_area(m, 0.0), seg_d(m, 0.0);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (seg.label[v] >= 0)
      {
        seg_area[seg.label[v]] += area[v];
        seg_d[seg.label[v]] += area[v] * seg.density[v];
      }
    }
    for (int i = 0; i < m; ++i)
    {
      seg_d[i] = seg_area[i] > 0 ? seg_d[i] / seg_area[i] : 0.0;
    }
    std::set<std::pair<int, int>> adjacent;
    for (const srmesh::Face& f : mesh.faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = seg.label[f[k]], b = seg.label[f[(k + 1) % 3]];
        if (a != b)
        {
          adjacent.insert({ std::min(a, b), std::max(a, b) });
        }
      }
    }
    std::vector<double> ratio;
    for (const auto& p : adjacent)
    {
      const double lo = std::min(seg_area[p.first], seg_area[p.second]);
      const double hi = std::max(seg_area[p.first], seg_area[p.second]);
      ratio.push_back(lo > 0 ? hi / lo : 1e9);
    }
    // Strict disks: the segment's type-I faces are one edge-connected manifold disk with one
    // boundary loop and every vertex of the segment is on one of them.
    std::vector<std::vector<srmesh::Face>> seg_faces(m);
    for (const srmesh::Face& f : mesh.faces)
    {
      if (seg.label[f[0]] == seg.label[f[1]] && seg.label[f[1]] == seg.label[f[2]])
      {
        seg_faces[seg.label[f[0]]].push_back(f);
      }
    }
    std::vector<int> seg_nv(m, 0);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (seg.label[v] >= 0)
      {
        ++seg_nv[seg.label[v]];
      }
    }
    int strict = 0;
    for (int i = 0; i < m; ++i)
    {
      if (seg_faces[i].empty())
      {
        continue;
      }
      std::map<int, int> remap;
      srmesh::TriMesh sub;
      for (srmesh::Face f : seg_faces[i])
      {
        for (int& v : f)
        {
          auto it = remap.find(v);
          if (it == remap.end())
          {
            it = remap.emplace(v, static_cast<int>(sub.points.size())).first;
            sub.points.push_back(mesh.points[v]);
          }
          v = it->second;
        }
        sub.faces.push_back(f);
      }
      const srmesh::Topology t(sub);
      std::vector<int> fc;
      const bool covers = static_cast<int>(sub.points.size()) == seg_nv[i];
      const bool manifold = t.face_components(fc) == 1 && t.is_manifold();
      const bool disk = t.euler_characteristic() == 1 && t.boundary_loops().size() == 1;
      if (covers && manifold && disk)
      {
        ++strict;
      }
      else if (std::getenv("SRMESH_BENCH_WHY"))
      {
        std::fprintf(stderr, "segment %d: covers %d (%zu of %d vertices) manifold %d disk %d\n", i,
          int(covers), sub.points.size(), seg_nv[i], int(manifold), int(disk));
      }
    }
    bool monotone = true;
    for (std::size_t i = 1; i < seg.lloyd_energy.size(); ++i)
    {
      monotone = monotone && seg.lloyd_energy[i] <= seg.lloyd_energy[i - 1];
    }
    std::string name = file.substr(file.find_last_of('/') + 1);
    std::printf("%-26s %7d %5d %5d %6.2f %6.2f %6.2f %6.2f %6.2f %5d %4d %5s %7.3f %6.2f %6.2f "
                "strict %d/%d%s\n",
      name.c_str(), mesh.num_vertices(), options.sites, m, t_read, seg.seconds_curvature,
      seg.seconds_lloyd, seg.seconds_invariants, t_total, seg.lloyd_iterations_done,
      seg.split_rounds, disks == m ? "all" : std::to_string(disks).c_str(),
      spearman(seg_area, seg_d), quantile(ratio, 0.5), quantile(ratio, 0.9), strict, m,
      monotone ? "" : " ENERGY-INCREASED");
    std::fflush(stdout);
  }
  return 0;
}
