#include "remesh_pipeline.h"

#include "clean_report.h"
#include "cli.h"
#include "progress.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <iostream>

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

void write_stages(const RemeshRun& run, const std::string& dir)
{
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
  {
    throw processing_error("cannot create '" + dir + "': " + std::strerror(errno));
  }
  for (const bridge::StageOutput& s : bridge::stages_to_polydata(run.core, run.input))
  {
    write_mesh(s.data, dir + "/" + s.name + ".vtp");
  }
  write_mesh(run.result(), dir + "/remeshed.vtp");
}

} // namespace cli
} // namespace srmesh
