// srmesh remesh IN -o OUT [--target-vertices N | --sites M] [--levels L] ...
#include "cli.h"
#include "progress.h"
#include "remesh_pipeline.h"
#include "render.h"
#include "stats_report.h"

#include "vtkSRMeshQuality.h"

#include <vtkPolyData.h>

#include <cerrno>
#include <cstdlib>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace
{
using srmesh::cli::Failure;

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
"  --density-floor F    CVT density rho = (F + min(D / mean D, C))^G (see srmesh segment)\n"
       "  --density-exponent G\n"
       "  --density-clamp C\n"
       "  --stitch MODE        merge (default: shared sides merged on their mid-curve) or paper\n"
       "                       (the paper's Q/R strips and corner faces; makes slivers)\n"
       "  --relax-iterations R tangential relaxation sweeps after stitching (default 10)\n"
"  --snap-threshold T   snap vertices onto input points farther than T x bbox diagonal\n"
       "                       from the result (default 0.008; 0 = off)\n"
       "  --pin-threshold P    when input points lie farther than P x bbox diagonal from the\n"
       "                       result, pin sites there and run again (up to twice; kept only\n"
       "                       when it misses less; default 0.009; 0 = one pass)\n"
       "  --no-repair          no edge flips / vertex moves for the last bad triangles\n"
       "  --no-features        do not keep sharp creases (feature lines) on the output\n"
       "  --feature-angle A    dihedral angle (degrees) of a feature edge (default 45)\n"
       "  --stats FILE.json    write the statistics of `srmesh stats OUT --ref IN --json`\n"
       "  --render FILE.png    write a picture of the result (needs X: run under xvfb-run -a)\n"
       "  --keep-stages DIR    write clean.vtp, curvature.vtp, segments.vtp, patches.vtp,\n"
       "                       submeshes.vtp and remeshed.vtp into DIR\n"
       "  --quiet              no progress bars (they are off anyway when stderr is no terminal)\n";
}

int remesh_main(int argc, char** argv)
{
  srmesh::cli::Args args("remesh", argc, argv, { "quiet", "no-repair", "no-features" });
  if (args.help())
  {
    print_help();
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string in_path = args.positionals()[0];
  const std::string out = args.require("output");
  srmesh::cli::claim_output(out);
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
  const double snap = args.get_double("snap-threshold", 0.008, 0.0, 1.0);
  const double pin = args.get_double("pin-threshold", 0.009, 0.0, 1.0);
  const bool no_repair = args.flag("no-repair");
  const bool no_features = args.flag("no-features");
  const double feature_angle = args.get_double("feature-angle", 45.0, 1.0, 179.0);
  const double density_floor = args.get_double("density-floor", -1.0, 0.0, 1e6);
  const double density_exponent = args.get_double("density-exponent", -1.0, 0.001, 100.0);
  const double density_clamp = args.get_double("density-clamp", -1.0, 0.001, 1e6);
  const std::string stats_path = args.get("stats", "");
  const std::string render_path = args.get("render", "");
  const std::string stages = args.get("keep-stages", "");
  if (args.has("stats"))
  {
    srmesh::cli::claim_output(stats_path, { "json" });
  }
  if (args.has("render"))
  {
    srmesh::cli::claim_output(render_path, { "png" });
  }
  const bool bars = srmesh::cli::progress_wanted(args.flag("quiet"));
  args.finish();

  if (!render_path.empty() && !std::getenv("DISPLAY"))
  {
    throw srmesh::cli::processing_error("--render needs an X display (DISPLAY is not set): run "
                                        "under 'xvfb-run -a' (Debian's VTK has no OSMesa/EGL)");
  }
  auto input = srmesh::cli::read_mesh(in_path);
  srmesh::cli::RemeshSettings settings;
  settings.target_vertices = has_target ? target_arg : 0;
  settings.sites = has_sites ? sites_arg : 0;
  settings.levels = levels;
  settings.lloyd_iterations = lloyd;
  settings.seed = seed;
  settings.paper_strips = stitch == "paper";
  settings.relax_iterations = relax;
  settings.snap_threshold = snap;
  settings.repair = !no_repair;
  settings.features = !no_features;
  settings.feature_angle = feature_angle;
  settings.pin_threshold = pin;
  settings.keep_stages = !stages.empty();
  settings.density_floor = density_floor;
  settings.density_exponent = density_exponent;
  settings.density_clamp = density_clamp;
  settings.progress_bars = bars;
  const srmesh::cli::RemeshPipeline pipeline = srmesh::cli::run_remesh(input, settings);
  vtkPolyData* result = pipeline.result();
  std::cerr << "remesh: " << result->GetNumberOfPoints() << " vertices, "
            << result->GetNumberOfPolys() << " triangles from " << pipeline.sites
            << " sites (" << pipeline.segments << " segments) in " << pipeline.seconds << " s\n";
  if (!stages.empty())
  {
    srmesh::cli::write_stages(pipeline, stages);
  }
  if (!stats_path.empty())
  {
    auto quality = vtkSmartPointer<vtkSRMeshQuality>::New();
    quality->SetInputData(result);
    quality->SetReferenceData(input);
    srmesh::cli::run(quality);
    const std::string tmp = stats_path + ".tmp-" + std::to_string(::getpid());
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
