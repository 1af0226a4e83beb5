// srmesh curvature IN -o OUT.vtp
#include "cli.h"

#include "vtkSRCurvature.h"

#include <vtkPolyData.h>

#include <iostream>

namespace
{
int curvature_main(int argc, char** argv)
{
  srmesh::cli::Args args("curvature", argc, argv, {});
  if (args.help())
  {
    std::cout << "usage: srmesh curvature IN -o OUT\n\n"
                 "Discrete curvature per vertex (Meyer et al. 2003): point arrays Gauss_Curvature\n"
                 "(angle deficit / mixed area), Mean_Curvature (cotangent Laplacian, signed by the\n"
                 "normal), Curvature_Density = |K| + |H| (paper eq. 4) and Vertex_Area.\n"
                 "OUT should be .vtp to keep the arrays.\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string out = args.require("output");
  srmesh::cli::claim_output(out);
  args.finish();
  auto mesh = srmesh::cli::read_mesh(args.positionals()[0]);
  auto filter = vtkSmartPointer<vtkSRCurvature>::New();
  filter->SetInputData(mesh);
  srmesh::cli::run(filter);
  srmesh::cli::write_mesh(filter->GetOutput(), out);
  return 0;
}
} // namespace

SRMESH_COMMAND(20, "curvature", "per-vertex Gaussian/mean curvature and density D = |K| + |H|",
  curvature_main);
