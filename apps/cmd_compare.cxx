// srmesh compare IN [--target-vertices N] [--json] [--histogram PNG] [--out-dir DIR] ...
// The paper's Table 2 and Figure 10 on the user's own mesh (issue 6): srmesh against the peers
// (QEM, CGAL isotropic remeshing, CVT clustering) on the same cleaned input at the same vertex
// count, every row measured by the code of `srmesh stats` (vtkSRMeshQuality, input as reference).
#include "cli.h"
#include "vtkSRMeshConvertInternal.h"
#include "histogram.h"
#include "peers.h"
#include "remesh_pipeline.h"
#include "stats_report.h"

#include "compare/cvt_clustering.h"
#include "segment/segmentation.h"

#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"
#include "vtkSRMeshQuality.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
// Headers of the rendering modules, so that vtk_module_autoinit registers their OpenGL
// implementations in this executable (the histogram code lives in the static srmesh_cli).
#include <vtkContextDevice2D.h>
#include <vtkRenderWindow.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using srmesh::cli::Failure;
using clock_type = std::chrono::steady_clock;

const char* const kMethods[] = { "srmesh", "qem", "cgal_isotropic", "cvt_clustering" };

void print_help()
{
  std::cout
    << "usage: srmesh compare IN [--target-vertices N] [--json] [--histogram PNG]\n"
       "                      [--out-dir DIR] [--levels L] [--seed S] [--methods LIST]\n"
       "                      [--connectivity free|semi-regular]\n\n"
       "Runs, in this process, on the same cleaned input (srmesh's cleaning stage) and at the\n"
       "same vertex count, the remeshers users compare srmesh with, and measures every result\n"
       "with the code of `srmesh stats OUT --ref IN` (the paper's Table 2; Figure 10 with\n"
       "--histogram):\n"
       "  srmesh          the whole method (as `srmesh remesh`), sites calibrated to N\n"
       "  qem             quadric-error simplification (vtkQuadricDecimation, the paper's [39]),\n"
       "                  target reduction calibrated to srmesh's vertex count (within 1%)\n"
       "  cgal_isotropic  CGAL isotropic remeshing, uniform edge length calibrated to srmesh's\n"
       "                  vertex count (absent when srmesh was built without CGAL)\n"
       "  cvt_clustering  the dual of a near-uniform CVT segmentation (density floor 1000:\n"
       "                  ACVD-like), one vertex per segment; not guaranteed manifold (the\n"
       "                  note under the table says when it is not)\n"
       "The peers are given srmesh's actual output vertex count as their target.\n\n"
       "Columns: vertices, Qmin, Qavg, theta_min, theta_min_avg, pct_theta_lt_30 (% of\n"
       "triangles with smallest angle < 30 deg), regular_vertex_pct, hausdorff_pct_diag and\n"
       "rms_pct_diag (two-sided, % of IN's bounding-box diagonal), folded_triangles_pct (% of\n"
       "triangles whose normal is more than 90 deg from that of IN's triangle nearest to their\n"
       "centroid; `folded%` in the table), seconds (the method's own run time: srmesh's whole\n"
       "pipeline including cleaning; for qem and cgal_isotropic the run that produced the mesh,\n"
       "not the calibration runs; for cvt_clustering the segmentation runs and the dual).\n"
       "Statistics are not included in seconds.\n\n"
       "options:\n"
       "  --target-vertices N  vertices wanted (default: 30% of the cleaned input's)\n"
       "  --levels L           srmesh's Loop levels per patch, 0..5 (default 1)\n"
       "  --seed S             seed of srmesh's and cvt_clustering's initial sites (default 1)\n"
       "  --connectivity C     srmesh's output connectivity, free (default) or semi-regular\n"
       "                       (as `srmesh remesh --connectivity`)\n"
       "  --methods LIST       comma-separated subset of srmesh,qem,cgal_isotropic,\n"
       "                       cvt_clustering (default all); without srmesh the peers get N\n"
       "  --json               print a JSON list, one object per method that ran, with exactly\n"
       "                       the keys method, vertices, Qmin, Qavg, theta_min, theta_min_avg,\n"
       "                       pct_theta_lt_30, regular_vertex_pct, hausdorff_pct_diag,\n"
       "                       rms_pct_diag, folded_triangles_pct, seconds; absent or failed\n"
       "                       methods are omitted\n"
       "                       (their reason goes to stderr)\n"
       "  --histogram PNG      Figure-10-style chart of every method's triangle-quality\n"
       "                       distribution (needs X: run under xvfb-run -a)\n"
       "  --out-dir DIR        keep every method's mesh as DIR/<method>.vtp\n"
       "Exit status 4 (after the table) when a method failed on this input; absent methods\n"
       "(no CGAL, target above the input's vertex count for qem/cvt_clustering) are not\n"
       "failures.\n"
       "  --no-stats           skip the measurements (timing runs; table shows vertices and\n"
       "                       seconds only)\n";
}

double since(clock_type::time_point t)
{
  return std::chrono::duration<double>(clock_type::now() - t).count();
}



struct Row
{
  std::string method;
  bool ran = false;
  std::string absent; ///< reason when the method did not run
  vtkSmartPointer<vtkPolyData> mesh;
  vtkSmartPointer<vtkSRMeshQuality> quality;
  double seconds = 0;
  std::string note;
};

// CVT clustering (ACVD-like, the paper's [38]): a near-uniform CVT segmentation of the cleaned
// mesh with `target` sites (corrected once when the disk repair added sites), dualised.
vtkSmartPointer<vtkPolyData> run_cvt_clustering(
  const srmesh::TriMesh& mesh, long target, int seed, double& seconds)
{
  const auto t0 = clock_type::now();
  srmesh::SegmentationOptions o;
  o.seed = static_cast<std::uint64_t>(seed);
  o.density_floor = 1000.0; // rho nearly constant: uniform cells, as ACVD's uniform mode
  o.density_exponent = 1.0;
  int sites = static_cast<int>(std::min<long>(target, static_cast<long>(mesh.points.size())));
  srmesh::TriMesh out;
  for (int round = 0; round < 2; ++round)
  {
    o.sites = sites;
    const srmesh::Segmentation seg = srmesh::segment_mesh(mesh, o);
    out = srmesh::cvt_clustering_mesh(mesh, seg);
    const long got = static_cast<long>(seg.sites.size());
    if (std::labs(got - target) <= std::max(1L, target / 100))
    {
      break;
    }
    const int next = std::max(1, static_cast<int>(sites - (got - target)));
    if (next == sites)
    {
      break;
    }
    sites = next;
  }
  seconds = since(t0);
  return srmesh::bridge::to_polydata(out);
}

std::vector<std::string> split_methods(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    if (std::find(std::begin(kMethods), std::end(kMethods), item) == std::end(kMethods))
    {
      throw srmesh::cli::usage_error("--methods: unknown method '" + item +
        "' (srmesh, qem, cgal_isotropic, cvt_clustering)");
    }
    if (std::find(out.begin(), out.end(), item) == out.end())
    {
      out.push_back(item);
    }
  }
  if (out.empty())
  {
    throw srmesh::cli::usage_error("--methods needs at least one method");
  }
  return out;
}

std::string fmt(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

int compare_main(int argc, char** argv)
{
  srmesh::cli::Args args("compare", argc, argv, { "json", "no-stats" });
  if (args.help())
  {
    print_help();
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string in_path = args.positionals()[0];
  const bool has_target = args.has("target-vertices");
  const long target_arg = args.get_int("target-vertices", 0, 4, 100000000);
  const int levels = static_cast<int>(args.get_int("levels", 1, 0, 5));
  const int seed = static_cast<int>(args.get_int("seed", 1, 0, INT_MAX));
  const std::string connectivity = args.get("connectivity", "free");
  if (connectivity != "free" && connectivity != "semi-regular")
  {
    throw srmesh::cli::usage_error(
      "--connectivity must be 'free' or 'semi-regular', got '" + connectivity + "'");
  }
  const std::vector<std::string> methods = split_methods(
    args.get("methods", "srmesh,qem,cgal_isotropic,cvt_clustering"));
  const bool json = args.flag("json");
  const bool no_stats = args.flag("no-stats");
  const std::string histogram = args.get("histogram", "");
  if (args.has("histogram") && histogram.empty())
  {
    throw srmesh::cli::usage_error("--histogram needs a file name");
  }
  const std::string out_dir = args.get("out-dir", "");
  if (args.has("out-dir") && out_dir.empty())
  {
    throw srmesh::cli::usage_error("--out-dir needs a directory name");
  }
  args.finish();
  if (!histogram.empty() && no_stats)
  {
    throw srmesh::cli::usage_error("--histogram needs the statistics (drop --no-stats)");
  }
  if (!histogram.empty() && !std::getenv("DISPLAY"))
  {
    throw srmesh::cli::processing_error("--histogram needs an X display (DISPLAY is not set): "
                                        "run under 'xvfb-run -a' (Debian's VTK has no OSMesa/EGL)");
  }
  // Every file this run may write is checked before the work (extension, directory, not an
  // input).
  if (!histogram.empty())
  {
    srmesh::cli::claim_output(histogram, { "png" });
  }
  if (!out_dir.empty())
  {
    const int made = srmesh::cli::make_output_directory(out_dir);
    if (made != 0 && made != EEXIST)
    {
      throw srmesh::cli::usage_error("cannot create '" + out_dir + "': " + std::strerror(made));
    }
    for (const std::string& m : methods)
    {
      srmesh::cli::claim_output(out_dir + "/" + m + ".vtp");
    }
  }

  auto input = srmesh::cli::read_mesh(in_path);
  const auto has = [&](const char* m) {
    return std::find(methods.begin(), methods.end(), m) != methods.end();
  };

  std::vector<Row> rows;
  // The cleaned input every method starts from (srmesh's own cleaning, kept from its run).
  vtkSmartPointer<vtkPolyData> cleaned;
  long target = target_arg;
  bool failed = false; // a method threw: exit 4 after the table
  srmesh::cli::RemeshRun p;
  if (has("srmesh"))
  {
    srmesh::RemeshOptions s;
    s.target_vertices = has_target ? target_arg : 0;
    s.fit.levels = levels;
    s.segmentation.seed = static_cast<std::uint64_t>(seed);
    s.connectivity = connectivity == "semi-regular" ? srmesh::Connectivity::SemiRegular
                                                    : srmesh::Connectivity::Free;
    Row r;
    r.method = "srmesh";
    try
    {
      p = srmesh::cli::run_remesh(input, s, false, !json);
    }
    catch (const Failure& f)
    {
      if (f.code != srmesh::cli::kProcessing)
      {
        throw; // usage errors (impossible target) stay errors of the command
      }
      r.absent = std::string("failed: ") + f.what();
      failed = true;
    }
    if (r.absent.empty())
    {
      r.ran = true;
      r.mesh = p.result();
      r.seconds = p.core.seconds.total;
      cleaned = p.cleaned;
      target = r.mesh->GetNumberOfPoints();
    }
    rows.push_back(r);
  }
  if (!cleaned)
  {
    auto clean = vtkSmartPointer<vtkSRClean>::New();
    clean->SetInputData(input);
    srmesh::cli::run(clean);
    cleaned = clean->GetOutput();
    if (!has_target)
    {
      target = std::max(4L, std::lround(0.3 * cleaned->GetNumberOfPoints()));
    }
  }
  if (has("srmesh") && rows[0].ran)
  {
    const srmesh::RemeshSeconds& t = p.core.seconds;
    std::cerr << "compare: srmesh stages (s): clean " << fmt(t.clean, 2) << ", curvature "
              << fmt(t.curvature, 2) << ", segmentation " << fmt(t.segmentation, 2)
              << ", patches " << fmt(t.patches, 2) << ", fit " << fmt(t.fit, 2) << ", stitch "
              << fmt(t.stitch, 2) << "\n";
  }
  if (target > cleaned->GetNumberOfPoints() && (has("qem") || has("cvt_clustering")))
  {
    std::cerr << "compare: warning: the target (" << target << ") is above the cleaned input's "
              << cleaned->GetNumberOfPoints() << " vertices; qem and cvt_clustering cannot "
              << "refine and are reported absent\n";
  }

  if (has("qem"))
  {
    Row r;
    r.method = "qem";
    try
    {
      srmesh::peers::PeerInfo info;
      r.mesh = srmesh::peers::run_qem(cleaned, static_cast<int>(target), &info);
      r.seconds = info.last_run_seconds;
      r.ran = true;
      r.note = std::to_string(info.passes) + " calibration run(s), target reduction " +
        fmt(info.parameter, 4);
    }
    catch (const std::exception& e)
    {
      r.absent = e.what();
      failed = failed || target <= cleaned->GetNumberOfPoints();
    }
    rows.push_back(r);
  }
  if (has("cgal_isotropic"))
  {
    Row r;
    r.method = "cgal_isotropic";
    if (!srmesh::peers::cgal_available())
    {
      r.absent = "srmesh was built without CGAL";
    }
    else
    {
      try
      {
        srmesh::peers::PeerInfo info;
        r.mesh = srmesh::peers::run_cgal_isotropic(cleaned, static_cast<int>(target), 5, &info);
        r.seconds = info.last_run_seconds;
        r.ran = true;
        r.note = std::to_string(info.passes) + " calibration run(s), edge length " +
          fmt(info.parameter, 6);
      }
      catch (const std::exception& e)
      {
        r.absent = std::string("failed: ") + e.what();
        failed = true;
      }
    }
    rows.push_back(r);
  }
  if (has("cvt_clustering"))
  {
    Row r;
    r.method = "cvt_clustering";
    try
    {
      if (target > cleaned->GetNumberOfPoints())
      {
        throw std::invalid_argument("target above the input's vertex count");
      }
      r.mesh = run_cvt_clustering(srmesh::bridge::to_trimesh(cleaned), target, seed, r.seconds);
      r.ran = true;
    }
    catch (const std::exception& e)
    {
      r.absent = e.what();
      failed = failed || target <= cleaned->GetNumberOfPoints();
    }
    rows.push_back(r);
  }

  std::vector<srmesh::cli::HistogramSeries> series;
  for (Row& r : rows)
  {
    if (!r.ran)
    {
      std::cerr << "compare: " << r.method << " absent: " << r.absent << "\n";
      continue;
    }
    if (!out_dir.empty())
    {
      srmesh::cli::write_mesh(r.mesh, out_dir + "/" + r.method + ".vtp");
    }
    if (no_stats)
    {
      continue;
    }
    r.quality = vtkSmartPointer<vtkSRMeshQuality>::New();
    r.quality->SetInputData(r.mesh);
    r.quality->SetReferenceData(input);
    srmesh::cli::run(r.quality);
    if (r.quality->GetNonmanifoldEdges() > 0 || r.quality->GetBoundaryLoops() > 0)
    {
      r.note += std::string(r.note.empty() ? "" : "; ") +
        std::to_string(r.quality->GetNonmanifoldEdges()) + " non-manifold edge(s), " +
        std::to_string(r.quality->GetBoundaryLoops()) + " boundary loop(s)";
    }
    if (!histogram.empty())
    {
      srmesh::cli::HistogramSeries hs;
      hs.name = r.method;
      vtkDataArray* q = r.quality->GetOutput()->GetCellData()->GetArray("Quality");
      if (q)
      {
        hs.values.resize(q->GetNumberOfTuples());
        for (vtkIdType i = 0; i < q->GetNumberOfTuples(); ++i)
        {
          hs.values[i] = q->GetTuple1(i);
        }
      }
      series.push_back(std::move(hs));
    }
  }

  if (json)
  {
    std::string s = "[";
    bool first = true;
    for (const Row& r : rows)
    {
      if (!r.ran)
      {
        continue;
      }
      s += first ? "\n" : ",\n";
      first = false;
      s += "  {\n    \"method\": \"" + r.method + "\",\n";
      if (r.quality)
      {
        vtkSRMeshQuality* q = r.quality;
        using srmesh::cli::json_number;
        s += "    \"vertices\": " + std::to_string(q->GetNumberOfUsedVertices()) + ",\n";
        s += "    \"Qmin\": " + json_number(q->GetQmin()) + ",\n";
        s += "    \"Qavg\": " + json_number(q->GetQavg()) + ",\n";
        s += "    \"theta_min\": " + json_number(q->GetThetaMin()) + ",\n";
        s += "    \"theta_min_avg\": " + json_number(q->GetThetaMinAvg()) + ",\n";
        s += "    \"pct_theta_lt_30\": " + json_number(q->GetPctThetaLt30()) + ",\n";
        s += "    \"regular_vertex_pct\": " + json_number(q->GetRegularVertexPct()) + ",\n";
        s += "    \"hausdorff_pct_diag\": " + json_number(q->GetHausdorffPctDiag()) + ",\n";
        s += "    \"rms_pct_diag\": " + json_number(q->GetRmsPctDiag()) + ",\n";
        s += "    \"folded_triangles_pct\": " + json_number(q->GetFoldedTrianglesPct()) + ",\n";
      }
      else
      {
        s += "    \"vertices\": " + std::to_string(r.mesh->GetNumberOfPoints()) + ",\n";
      }
      s += "    \"seconds\": " + srmesh::cli::json_number(r.seconds) + "\n  }";
    }
    std::cout << s << (first ? "]\n" : "\n]\n");
    for (const Row& r : rows)
    {
      if (r.ran && !r.note.empty())
      {
        std::cerr << "compare: note: " << r.method << ": " << r.note << "\n";
      }
    }
  }
  else
  {
    char line[256];
    std::snprintf(line, sizeof(line), "%-15s %9s %6s %6s %9s %13s %9s %9s %11s %7s %8s %8s\n",
      "method", "vertices", "Qmin", "Qavg", "theta_min", "theta_min_avg", "%<30deg", "regular%",
      "Hausdorff%", "RMS%", "folded%", "seconds");
    std::cout << line;
    for (const Row& r : rows)
    {
      if (!r.ran)
      {
        std::snprintf(line, sizeof(line), "%-15s %s\n", r.method.c_str(),
          ("absent (" + r.absent + ")").c_str());
      }
      else if (!r.quality)
      {
        std::snprintf(line, sizeof(line),
          "%-15s %9lld %6s %6s %9s %13s %9s %9s %11s %7s %8s %8.2f\n", r.method.c_str(),
          static_cast<long long>(r.mesh->GetNumberOfPoints()), "-", "-", "-", "-", "-", "-", "-",
          "-", "-", r.seconds);
      }
      else
      {
        vtkSRMeshQuality* q = r.quality;
        std::snprintf(line, sizeof(line),
          "%-15s %9d %6.3f %6.3f %9.2f %13.2f %9.2f %9.2f %11.3f %7.3f %8.3f %8.2f\n",
          r.method.c_str(), q->GetNumberOfUsedVertices(), q->GetQmin(), q->GetQavg(),
          q->GetThetaMin(), q->GetThetaMinAvg(), q->GetPctThetaLt30(), q->GetRegularVertexPct(),
          q->GetHausdorffPctDiag(), q->GetRmsPctDiag(), q->GetFoldedTrianglesPct(), r.seconds);
      }
      std::cout << line;
    }
    for (const Row& r : rows)
    {
      if (r.ran && !r.note.empty())
      {
        std::cout << "note: " << r.method << ": " << r.note << "\n";
      }
    }
  }
  if (!histogram.empty())
  {
    if (series.empty())
    {
      throw srmesh::cli::processing_error("--histogram: no method produced a mesh");
    }
    try
    {
      srmesh::cli::render_quality_histogram(series, histogram, 20, 900, 600,
        "Triangle quality Q_t, " + std::to_string(target) + " vertices");
    }
    catch (const std::exception& e)
    {
      throw srmesh::cli::processing_error(e.what());
    }
  }
  if (failed)
  {
    // Thrown, not printed: main then writes no file of this failed run (and says which
    // existing ones were kept).
    throw srmesh::cli::processing_error("compare: at least one method failed (see its row)");
  }
  return 0;
}
} // namespace

SRMESH_COMMAND(45, "compare",
  "srmesh against QEM, CGAL isotropic remeshing and CVT clustering (Table 2, Figure 10)",
  compare_main);
