#include "remesh_pipeline.h"

#include "clean_report.h"
#include "cli.h"
#include "progress.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>

namespace srmesh
{
namespace cli
{

RemeshRun run_remesh(vtkPolyData* input, RemeshOptions options, bool bars, bool report)
{
  RemeshRun run;
  run.input = input;
  ProgressBar bar("remesh", bars);
  if (bars)
  {
    options.progress = [&bar](const std::string& stage, double fraction) {
      bar.set_label(stage);
      bar.show(fraction);
      return true;
    };
  }
  if (report)
  {
    const int min_faces = options.clean.min_component_faces;
    options.cleaned = [min_faces](const CleanResult& c) {
      print_clean_report(c, min_faces, std::cerr);
    };
    options.log = [](const std::string& note) { std::cerr << "remesh: " << note << "\n"; };
  }
  try
  {
    run.core = remesh(bridge::to_trimesh(input), options);
  }
  catch (const InvalidInput& e)
  {
    throw input_error(e.what());
  }
  catch (const InvalidParameter& e)
  {
    throw usage_error(e.what());
  }
  catch (const Error& e)
  {
    throw processing_error(e.what());
  }
  run.cleaned = bridge::clean_to_polydata(run.core.clean, input);
  run.mesh = bridge::remesh_to_polydata(run.core);
  return run;
}

const std::vector<std::string>& stage_file_names()
{
  static const std::vector<std::string> names = { "clean.vtp", "curvature.vtp", "segments.vtp",
    "patches.vtp", "submeshes.vtp", "remeshed.vtp", "stitch-passes" };
  return names;
}

void prepare_stage_directory(const std::string& dir)
{
  prepare_output_directory("--keep-stages", dir, stage_file_names());
}

namespace
{
// DIR/stitch-passes/NN-<pass>.vtp: the mesh after each stitching pass of the kept pass, and
// DIR/stitch-passes/passes.tsv: one line per pass, its number, name, count, folded triangles
// and wall time.
void write_stitch_passes(const StitchResult& stitch, const std::string& dir)
{
  const std::string sub = dir + "/stitch-passes";
  const int made = make_output_directory(sub);
  if (made != 0)
  {
    throw processing_error("cannot create '" + sub + "': " + std::strerror(made));
  }
  std::ostringstream table;
  table << "pass\tname\tcount\tfolded\tseconds\n";
  for (std::size_t i = 0; i < stitch.passes.size(); ++i)
  {
    table << i + 1 << "\t" << stitch.passes[i].name << "\t" << stitch.passes[i].count << "\t"
          << stitch.passes[i].folded << "\t" << stitch.passes[i].seconds << "\n";
  }
  write_output_file(sub + "/passes.tsv", table.str());
  for (std::size_t i = 0; i < stitch.pass_meshes.size() && i < stitch.passes.size(); ++i)
  {
    char number[16];
    std::snprintf(number, sizeof number, "%02zu", i + 1);
    write_mesh(bridge::to_polydata(stitch.pass_meshes[i]),
      sub + "/" + number + "-" + stitch.passes[i].name + ".vtp");
  }
}
} // namespace

void write_stages(const RemeshRun& run, const std::string& dir)
{
  for (const bridge::StageOutput& s : bridge::stages_to_polydata(run.core, run.input))
  {
    write_mesh(s.data, dir + "/" + s.name + ".vtp");
  }
  write_mesh(run.result(), dir + "/remeshed.vtp");
  write_stitch_passes(run.core.stitch, dir);
}

} // namespace cli
} // namespace srmesh
