// srmesh clean IN -o OUT
#include "clean_report.h"
#include "cli.h"

#include "clean/clean.h"

#include "vtkSRClean.h"

#include <vtkPolyData.h>

#include <iostream>

namespace
{
int clean_main(int argc, char** argv)
{
  srmesh::cli::Args args("clean", argc, argv, { "no-orient" });
  const srmesh::CleanOptions d; // the defaults are the core's
  if (args.help())
  {
    std::cout
      << "usage: srmesh clean IN -o OUT [--weld-tolerance T] [--area-tolerance A]\n"
         "                    [--min-component-faces N] [--no-orient]\n\n"
         "Makes a dirty mesh manifold (the stage every remesh runs first). In order: drops\n"
         "unused points; welds equal positions; removes triangles with a repeated corner or zero\n"
         "area; removes duplicated triangles; splits non-manifold edges (faces paired by angle)\n"
         "and pinched vertices (one copy per fan); orients every component to its majority;\n"
         "drops small components. Every action is reported on stderr.\n\n"
         "  --weld-tolerance T       weld points closer than T * bbox diagonal (default "
      << d.weld_tolerance << ":\n"
         "                           exactly equal only), in [0, 0.1]\n"
         "  --area-tolerance A       zero area: |(b-a)x(c-a)| <= A * diag^2 (default "
      << d.area_tolerance << "),\n"
         "                           in [0, 0.01]\n"
         "  --min-component-faces N  drop components with fewer triangles (default "
      << d.min_component_faces << "; the\n"
         "                           largest component is always kept; 1 keeps all)\n"
         "  --no-orient              keep every face's orientation (inconsistent edges are cut)\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string out = args.require("output");
  srmesh::cli::claim_output(out);
  auto filter = vtkSmartPointer<vtkSRClean>::New();
  filter->SetWeldTolerance(args.get_double("weld-tolerance", d.weld_tolerance, 0.0, 0.1));
  filter->SetAreaTolerance(args.get_double("area-tolerance", d.area_tolerance, 0.0, 0.01));
  filter->SetMinimumComponentFaces(
    static_cast<int>(args.get_int("min-component-faces", d.min_component_faces, 1, 2147483647L)));
  filter->SetOrient(!args.flag("no-orient"));
  args.finish();
  auto mesh = srmesh::cli::read_mesh(args.positionals()[0]);
  filter->SetInputData(mesh);
  srmesh::cli::run(filter);
  srmesh::cli::print_clean_report(filter, std::cerr);
  srmesh::cli::write_mesh(filter->GetOutput(), out);
  return 0;
}
} // namespace

SRMESH_COMMAND(10, "clean", "weld, remove degenerate/duplicate faces, split non-manifold parts",
  clean_main);
