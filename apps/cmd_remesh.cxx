// srmesh remesh IN -o OUT [--target-vertices N | --sites M] [--levels L] ...
#include "cli.h"
#include "clean_report.h"
#include "progress.h"
#include "render.h"
#include "stats_report.h"

#include "remesh/remesh.h"

#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRMeshQuality.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPolyData.h>

#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>

namespace
{
using srmesh::cli::Failure;

// The control mesh a patch builder produced, as a core mesh (for the vertex-count prediction).
srmesh::TriMesh control_of(vtkPolyData* patches)
{
  srmesh::TriMesh m;
  m.points.resize(patches->GetNumberOfPoints());
  for (vtkIdType i = 0; i < patches->GetNumberOfPoints(); ++i)
  {
    double p[3];
    patches->GetPoint(i, p);
    m.points[i] = srmesh::Vec3(p[0], p[1], p[2]);
  }
  auto it = vtk::TakeSmartPointer(patches->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      m.faces.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    }
  }
  return m;
}

void make_directory(const std::string& dir)
{
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
  {
    throw srmesh::cli::processing_error("cannot create '" + dir + "': " + std::strerror(errno));
  }
}

void print_help()
{
  std::cout
    << "usage: srmesh remesh IN -o OUT [--target-vertices N | --sites M] [--levels L]\n"
       "                     [--lloyd-iterations K] [--seed S] [--stats FILE.json]\n"
       "                     [--render FILE.png] [--keep-stages DIR] [--quiet]\n\n"
       "Curvature-adapted semi-regular remeshing (the paper's whole method): clean the input,\n"
       "curvature, CVT segmentation + geodesic labelling, one polygon patch per segment, Loop\n"
       "subdivision + SDM fitting of every patch, stitching, tangential relaxation.\n\n"
       "  --target-vertices N  vertices wanted in the output (default: 30% of the input's);\n"
       "                       the number of sites is calibrated to reach it (within ~5%)\n"
       "  --sites M            use exactly M sites instead (no calibration)\n"
       "  --levels L           Loop levels per patch, 0..5 (default 1, the paper's)\n"
       "  --lloyd-iterations K Lloyd iterations (default 15, the paper's)\n"
       "  --seed S             seed of the initial sites (default 1); same seed, same output\n"
       "  --stitch MODE        merge (default: shared sides merged on their mid-curve) or paper\n"
       "                       (the paper's Q/R strips and corner faces; makes slivers)\n"
       "  --relax-iterations R tangential relaxation sweeps after stitching (default 10)\n"
       "  --stats FILE.json    write the statistics of `srmesh stats OUT --ref IN --json`\n"
       "  --render FILE.png    write a picture of the result (needs X: run under xvfb-run -a)\n"
       "  --keep-stages DIR    write clean.vtp, curvature.vtp, segments.vtp, patches.vtp,\n"
       "                       submeshes.vtp and remeshed.vtp into DIR\n"
       "  --quiet              no progress bars (they are off anyway when stderr is no terminal)\n";
}

int remesh_main(int argc, char** argv)
{
  srmesh::cli::Args args("remesh", argc, argv, { "quiet" });
  if (args.help())
  {
    print_help();
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string in_path = args.positionals()[0];
  const std::string out = args.require("output");
  const bool has_target = args.has("target-vertices");
  const bool has_sites = args.has("sites");
  if (has_target && has_sites)
  {
    throw srmesh::cli::usage_error("--target-vertices and --sites exclude each other");
  }
  const long target_arg = args.get_int("target-vertices", 0, 4, 100000000);
  const long sites_arg = args.get_int("sites", 0, 1, 10000000);
  const int levels = static_cast<int>(args.get_int("levels", 1, 0, 5));
  const int lloyd = static_cast<int>(args.get_int("lloyd-iterations", 15, 0, 1000));
  const int seed = static_cast<int>(args.get_int("seed", 1, 0, INT_MAX));
  const std::string stitch = args.get("stitch", "merge");
  if (stitch != "merge" && stitch != "paper")
  {
    throw srmesh::cli::usage_error("--stitch must be 'merge' or 'paper', got '" + stitch + "'");
  }
  const int relax = static_cast<int>(args.get_int("relax-iterations", 10, 0, 1000));
  const std::string stats_path = args.get("stats", "");
  const std::string render_path = args.get("render", "");
  const std::string stages = args.get("keep-stages", "");
  const bool bars = srmesh::cli::progress_wanted(args.flag("quiet"));
  args.finish();

  auto input = srmesh::cli::read_mesh(in_path);
  const auto t_start = std::chrono::steady_clock::now();

  auto clean = vtkSmartPointer<vtkSRClean>::New();
  clean->SetInputData(input);
  srmesh::cli::run(clean, srmesh::cli::kInput);
  srmesh::cli::print_clean_report(clean, std::cerr);
  const long used = clean->GetOutput()->GetNumberOfPoints();
  const long target = has_target ? target_arg : std::max(4L, std::lround(0.3 * used));
  if (has_target && target > 4L * used * (1L << (2 * levels)))
  {
    throw srmesh::cli::usage_error("--target-vertices " + std::to_string(target) +
      " is far above what " + std::to_string(levels) + " level(s) can give from " +
      std::to_string(used) + " input vertices");
  }
  // Memory guard: the output has about 3 * 4^L vertices per site.
  const double per_site = 3.0 * std::pow(4.0, levels);
  const double expected = has_sites ? per_site * sites_arg : double(target);
  if (expected > 5e7)
  {
    throw srmesh::cli::usage_error("the output would have about " +
      std::to_string(static_cast<long long>(expected)) +
      " vertices (over 50 million, several GB): lower --levels or the target");
  }

  auto curvature = vtkSmartPointer<vtkSRCurvature>::New();
  curvature->SetInputConnection(clean->GetOutputPort());
  auto segmentation = vtkSmartPointer<vtkSRSegmentation>::New();
  segmentation->SetInputConnection(curvature->GetOutputPort());
  segmentation->SetLloydIterations(lloyd);
  segmentation->SetSeed(seed);
  auto patches = vtkSmartPointer<vtkSRPatchBuilder>::New();
  patches->SetInputConnection(segmentation->GetOutputPort());
  auto fit = vtkSmartPointer<vtkSRSubdivisionFit>::New();
  fit->SetInputConnection(0, patches->GetOutputPort());
  fit->SetInputConnection(1, segmentation->GetOutputPort());
  fit->SetLevels(levels);
  auto stitcher = vtkSmartPointer<vtkSRStitcher>::New();
  stitcher->SetInputConnection(0, fit->GetOutputPort());
  stitcher->SetInputConnection(1, patches->GetOutputPort());
  stitcher->SetInputConnection(2, segmentation->GetOutputPort());
  stitcher->SetStitchMode(stitch == "paper" ? vtkSRStitcher::PAPER_STRIPS : vtkSRStitcher::MERGE_MID_CURVE);
  stitcher->SetRelaxationIterations(relax);

  {
    srmesh::cli::ProgressBar bar(curvature, "curvature", bars);
    srmesh::cli::run(curvature);
  }
  // Sites: exactly --sites, or calibrated to the target: segment with the first guess, predict
  // the output size from the patch layout (exact: V' = V + E per Loop level), correct once.
  int sites = has_sites ? static_cast<int>(sites_arg)
                        : srmesh::initial_sites_for_target(target, levels);
  for (int run = 0; run < (has_sites ? 1 : 2); ++run)
  {
    sites = static_cast<int>(std::min<long>(sites, used));
    segmentation->SetNumberOfSites(sites);
    {
      srmesh::cli::ProgressBar bar(segmentation, "segmentation", bars);
      srmesh::cli::run(segmentation);
    }
    {
      srmesh::cli::ProgressBar bar(patches, "patches", bars);
      srmesh::cli::run(patches);
    }
    if (has_sites)
    {
      break;
    }
    const long predicted =
      srmesh::predicted_refined_vertices(control_of(patches->GetOutput()), levels);
    const double ratio = double(target) / double(std::max(1L, predicted));
    if (std::abs(ratio - 1.0) <= 0.04)
    {
      break;
    }
    const int next = static_cast<int>(std::lround(sites * ratio));
    if (next == sites || next < 1)
    {
      break;
    }
    sites = next;
  }
  {
    srmesh::cli::ProgressBar bar(fit, "fitting", bars);
    srmesh::cli::run(fit);
  }
  {
    srmesh::cli::ProgressBar bar(stitcher, "stitching", bars);
    srmesh::cli::run(stitcher);
  }
  vtkPolyData* result = stitcher->GetOutput();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::cerr << "remesh: " << result->GetNumberOfPoints() << " vertices, "
            << result->GetNumberOfPolys() << " triangles from " << sites << " sites in "
            << seconds << " s\n";

  if (!stages.empty())
  {
    make_directory(stages);
    srmesh::cli::write_mesh(clean->GetOutput(), stages + "/clean.vtp");
    srmesh::cli::write_mesh(curvature->GetOutput(), stages + "/curvature.vtp");
    srmesh::cli::write_mesh(segmentation->GetOutput(), stages + "/segments.vtp");
    srmesh::cli::write_mesh(patches->GetOutput(), stages + "/patches.vtp");
    srmesh::cli::write_mesh(fit->GetOutput(), stages + "/submeshes.vtp");
    srmesh::cli::write_mesh(result, stages + "/remeshed.vtp");
  }
  if (!stats_path.empty())
  {
    auto quality = vtkSmartPointer<vtkSRMeshQuality>::New();
    quality->SetInputData(result);
    quality->SetReferenceData(input);
    srmesh::cli::run(quality);
    const std::string tmp = stats_path + ".tmp";
    {
      std::ofstream f(tmp);
      f << srmesh::cli::stats_json(srmesh::cli::stats_rows(quality)) << "\n";
      if (!f)
      {
        throw srmesh::cli::processing_error("cannot write '" + stats_path + "'");
      }
    }
    if (std::rename(tmp.c_str(), stats_path.c_str()) != 0)
    {
      std::remove(tmp.c_str());
      throw srmesh::cli::processing_error("cannot write '" + stats_path + "': " + std::strerror(errno));
    }
  }
  if (!render_path.empty())
  {
    srmesh::cli::RenderOptions ro;
    ro.edges = true;
    srmesh::cli::render_to_png(result, ro, render_path);
  }
  srmesh::cli::write_mesh(result, out);
  return 0;
}
} // namespace

SRMESH_COMMAND(40, "remesh", "the whole method: a curvature-adapted semi-regular mesh", remesh_main);
