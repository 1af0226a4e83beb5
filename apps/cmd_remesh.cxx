// srmesh remesh IN -o OUT [--target-vertices N | --sites M] [--levels L] ...
#include "cli.h"
#include "hierarchy_io.h"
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
#include <sstream>
#include <unistd.h>

namespace
{
using srmesh::cli::Failure;

std::string num(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

void print_help()
{
  const srmesh::RemeshOptions d; // every default is the core's
  std::cout
    << "usage: srmesh remesh IN -o OUT [--target-vertices N | --sites M] [--levels L]\n"
       "                     [--lloyd-iterations K] [--seed S] [--stats FILE.json]\n"
       "                     [--render FILE.png] [--keep-stages DIR] [--quiet]\n"
       "                     [--connectivity free|semi-regular] [--hierarchy DIR]\n\n"
       "Curvature-adapted semi-regular remeshing (the paper's whole method): clean the input,\n"
       "curvature, CVT segmentation + geodesic labelling, one polygon patch per segment, Loop\n"
       "subdivision + SDM fitting of every patch, stitching, tangential relaxation.\n\n"
       "  --target-vertices N  vertices wanted in the output (default: "
    << num(100 * d.default_target_fraction)
    << "% of the input's);\n"
       "                       the number of sites is calibrated to reach it (within ~5%)\n"
       "  --sites M            use exactly M sites instead (no calibration)\n"
       "  --levels L           Loop levels per patch, 0..5 (default "
    << d.fit.levels
    << ", the paper's)\n"
       "  --lloyd-iterations K Lloyd iterations (default "
    << d.segmentation.lloyd_iterations
    << ", the paper's)\n"
       "  --seed S             seed of the initial sites (default "
    << d.segmentation.seed
    << "); same seed, same output\n"
       "  --density-floor F    CVT density rho = (F + min(D / mean D, C))^G (defaults F "
    << num(d.segmentation.density_floor) << ", G " << num(d.segmentation.density_exponent)
    << ", C " << num(d.segmentation.density_clamp)
    << ")\n"
       "  --density-exponent G\n"
       "  --density-clamp C\n"
       "  --stitch MODE        merge (default: shared sides merged on their mid-curve) or paper\n"
       "                       (the paper's Q/R strips and corner faces; makes slivers)\n"
       "  --relax-iterations R tangential relaxation sweeps after stitching (default "
    << d.stitch.relax.iterations << "; x" << d.stitch.keep_connectivity_relax_factor
    << " with --connectivity semi-regular)\n"
       "  --snap-threshold T   snap vertices onto input points farther than T x bbox diagonal\n"
       "                       from the result (default "
    << num(d.stitch.snap.threshold)
    << "; 0 = off)\n"
       "  --normal-fit R       rounds of the fit along the normals: vertices move along their\n"
       "                       normals towards the least squares of both distances to the\n"
       "                       input (default "
    << d.stitch.normal_fit.rounds
    << "; 0 = every vertex on the input)\n"
       "  --bad-regions R      rounds of the local remeshing around the triangles still under\n"
       "                       30 degrees after the flips (splits, collapses, flips, relaxation;\n"
       "                       default "
    << d.stitch.bad_regions.band.iterations
    << "; 0 = off)\n"
       "  --pin-threshold P    when input points lie farther than P x bbox diagonal from the\n"
       "                       result, pin sites there and run again (up to "
    << d.pin_rounds
    << " times; kept only\n"
       "                       when it misses less; default "
    << num(d.pin_threshold)
    << "; 0 = one pass)\n"
       "  --sampling R         resample the input before the segmentation: split its edges\n"
       "                       longer than R x the output's edge length (surface kept;\n"
       "                       default "
    << num(d.sampling_edge_ratio)
    << "; 0 = segment the input's own triangulation)\n"
       "  --connectivity C     free (default): the finish flips, splits and collapses edges for\n"
       "                       better triangles, giving up the subdivision hierarchy;\n"
       "                       semi-regular: the output is the Loop (1-to-4) split of a base\n"
       "                       mesh, --levels times, and the finish only moves vertices\n"
       "  --hierarchy DIR      with semi-regular: write DIR/level0.vtp (the base mesh) ..\n"
       "                       DIR/levelL.vtp (= OUT), each level's points the first points of\n"
       "                       the next, the point array ParentEdge (the two points of the\n"
       "                       coarser level a point was inserted between; -1 -1 for inherited\n"
       "                       points), and DIR/levels.json (srmesh stats of every level)\n"
       "  --threads N          worker threads (default 0: all hardware threads); the output\n"
       "                       is the same for every N\n"
       "  --no-repair          no edge flips / vertex moves for the last bad triangles\n"
       "  --no-features        do not keep sharp creases (feature lines) on the output\n"
       "  --feature-angle A    dihedral angle (degrees) of a feature edge (default "
    << num(d.stitch.features.angle)
    << ")\n"
       "  --stats FILE.json    write the statistics of `srmesh stats OUT --ref IN --json`\n"
       "  --render FILE.png    write a picture of the result (needs X: run under xvfb-run -a)\n"
       "  --keep-stages DIR    write clean.vtp, curvature.vtp, segments.vtp, patches.vtp,\n"
       "                       submeshes.vtp, remeshed.vtp and stitch-passes/NN-PASS.vtp (the\n"
       "                       mesh after each stitching pass) of the kept pass into DIR, with\n"
       "                       stitch-passes/passes.tsv (each pass's name, count, triangles\n"
       "                       folded against the cleaned input and seconds)\n"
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
  srmesh::RemeshOptions o;
  o.target_vertices = args.get_int("target-vertices", 0, 4, 100000000);
  o.sites = args.get_int("sites", 0, 1, 10000000);
  o.fit.levels = static_cast<int>(args.get_int("levels", o.fit.levels, 0, 5));
  o.segmentation.lloyd_iterations =
    static_cast<int>(args.get_int("lloyd-iterations", o.segmentation.lloyd_iterations, 0, 1000));
  o.segmentation.seed = static_cast<std::uint64_t>(
    args.get_int("seed", static_cast<long>(o.segmentation.seed), 0, INT_MAX));
  const std::string stitch = args.get("stitch", "merge");
  if (stitch != "merge" && stitch != "paper")
  {
    throw srmesh::cli::usage_error("--stitch must be 'merge' or 'paper', got '" + stitch + "'");
  }
  o.stitch.mode = stitch == "paper" ? srmesh::StitchMode::PaperStrips
                                    : srmesh::StitchMode::MergeMidCurve;
  o.stitch.relax.iterations =
    static_cast<int>(args.get_int("relax-iterations", o.stitch.relax.iterations, 0, 1000));
  o.stitch.snap.threshold = args.get_double("snap-threshold", o.stitch.snap.threshold, 0.0, 1.0);
  o.stitch.normal_fit.rounds =
    static_cast<int>(args.get_int("normal-fit", o.stitch.normal_fit.rounds, 0, 100));
  o.stitch.bad_regions.band.iterations = static_cast<int>(
    args.get_int("bad-regions", o.stitch.bad_regions.band.iterations, 0, 100));
  o.pin_threshold = args.get_double("pin-threshold", o.pin_threshold, 0.0, 1.0);
  o.threads = static_cast<int>(args.get_int("threads", o.threads, 0, 1024));
  o.sampling_edge_ratio = args.get_double("sampling", o.sampling_edge_ratio, 0.0, 10.0);
  o.stitch.flip = !args.flag("no-repair");
  o.stitch.features.enabled = !args.flag("no-features");
  o.stitch.features.angle =
    args.get_double("feature-angle", o.stitch.features.angle, 1.0, 179.0);
  o.segmentation.density_floor =
    args.get_double("density-floor", o.segmentation.density_floor, 0.0, 1e6);
  o.segmentation.density_exponent =
    args.get_double("density-exponent", o.segmentation.density_exponent, 0.001, 100.0);
  o.segmentation.density_clamp =
    args.get_double("density-clamp", o.segmentation.density_clamp, 0.001, 1e6);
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
  const std::string connectivity = args.get("connectivity", "free");
  if (connectivity != "free" && connectivity != "semi-regular")
  {
    throw srmesh::cli::usage_error(
      "--connectivity must be 'free' or 'semi-regular', got '" + connectivity + "'");
  }
  o.connectivity = connectivity == "semi-regular" ? srmesh::Connectivity::SemiRegular
                                                  : srmesh::Connectivity::Free;
  const std::string hierarchy = args.get("hierarchy", "");
  if (args.has("hierarchy") && o.connectivity != srmesh::Connectivity::SemiRegular)
  {
    throw srmesh::cli::usage_error("--hierarchy needs --connectivity semi-regular");
  }
  const bool bars = srmesh::cli::progress_wanted(args.flag("quiet"));
  args.finish();

  if (!render_path.empty() && !std::getenv("DISPLAY"))
  {
    throw srmesh::cli::processing_error("--render needs an X display (DISPLAY is not set): run "
                                        "under 'xvfb-run -a' (Debian's VTK has no OSMesa/EGL)");
  }
  if (!stages.empty())
  {
    srmesh::cli::prepare_stage_directory(stages);
  }
  if (!hierarchy.empty())
  {
    srmesh::cli::prepare_hierarchy_directory(hierarchy);
  }
  auto input = srmesh::cli::read_mesh(in_path);
  o.keep_stages = !stages.empty();
  const srmesh::cli::RemeshRun pipeline = srmesh::cli::run_remesh(input, o, bars);
  vtkPolyData* result = pipeline.result();
  std::cerr << "remesh: " << result->GetNumberOfPoints() << " vertices, "
            << result->GetNumberOfPolys() << " triangles from " << pipeline.core.sites
            << " sites (" << pipeline.core.segments << " segments, " << pipeline.core.full_runs
            << " fit/stitch runs) in " << pipeline.core.seconds.total << " s\n";
  const srmesh::RemeshSeconds& t = pipeline.core.seconds;
  std::cerr << "remesh: seconds: clean " << t.clean << ", curvature " << t.curvature
            << ", sampling " << t.sampling << " (" << pipeline.core.sampled_points
            << " points), segmentation " << t.segmentation << " (" << pipeline.core.segmentations
            << " runs), patches " << t.patches << ", fit " << t.fit << ", stitch " << t.stitch
            << "\n";
  const srmesh::RemeshMemory& m = pipeline.core.peak_mb;
  std::cerr << "remesh: peak MB after: clean " << m.clean << ", curvature " << m.curvature
            << ", sampling " << m.sampling << ", segmentation " << m.segmentation << ", patches "
            << m.patches << ", fit " << m.fit << ", stitch " << m.stitch << "\n";
  if (!stages.empty())
  {
    srmesh::cli::write_stages(pipeline, stages);
  }
  if (!hierarchy.empty())
  {
    srmesh::cli::write_hierarchy(pipeline.core.hierarchy, input, hierarchy);
  }
  if (!stats_path.empty())
  {
    auto quality = vtkSmartPointer<vtkSRMeshQuality>::New();
    quality->SetInputData(result);
    quality->SetReferenceData(input);
    srmesh::cli::run(quality);
    srmesh::cli::write_output_file(
      stats_path, srmesh::cli::stats_json(srmesh::cli::stats_rows(quality)) + "\n");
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
