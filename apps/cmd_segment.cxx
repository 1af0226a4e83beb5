// srmesh segment IN -o OUT.vtp --sites M [--lloyd-iterations K] [--seed S] [density options]
#include "cli.h"

#include "vtkSRSegmentation.h"

#include "segment/segmentation.h"

#include <vtkPolyData.h>

#include <climits>
#include <iostream>

namespace
{
int segment_main(int argc, char** argv)
{
  srmesh::cli::Args args("segment", argc, argv, { "paper-density" });
  const srmesh::SegmentationOptions d; // the defaults are the core's
  if (args.help())
  {
    std::cout
      << "usage: srmesh segment IN -o OUT.vtp --sites M [--lloyd-iterations K] [--seed S]\n"
         "                      [--density-floor F] [--density-exponent G] [--density-clamp C]\n"
         "                      [--paper-density] [--crease-angle A] [--max-split-rounds R]\n\n"
         "Curvature-adapted CVT segmentation (paper 2.1-2.3): M sites drawn from seed S, K Lloyd\n"
         "iterations with density rho from D = |K| + |H|, every vertex labelled with its\n"
         "geodesically nearest site (fast marching); segments are made connected topological\n"
         "disks (sites are added where needed).\n\n"
         "  --sites M               number of sites (required, 1 .. number of vertices)\n"
         "  --lloyd-iterations K    Lloyd iterations (default "
      << d.lloyd_iterations << ")\n"
         "  --seed S                random seed of the initial sites (default "
      << d.seed << ")\n"
         "  --density-floor F       rho = (F + min(D/mean(D), C))^G: floor (default "
      << d.density_floor << ")\n"
         "  --density-exponent G    exponent (default " << d.density_exponent << ")\n"
         "  --density-clamp C       clamp of D/mean(D) (default " << d.density_clamp << ")\n"
         "  --paper-density         rho = D exactly (paper eq. 5)\n"
         "  --crease-angle A        sharp crease lines (dihedral > A degrees) get the mean density\n"
         "                          of the rest, so sites do not crowd along CAD edges (adapted\n"
         "                          density only; default "
      << d.crease_angle << "; 0 = off)\n"
         "  --max-split-rounds R    rounds of site insertion for the disk invariant (default "
      << d.max_split_rounds << ")\n\n"
         "Output arrays: point SegmentId, GeodesicDistance, VertexType (0 interior, 1 strip,\n"
         "2 corner), Curvature_Density; cell FaceType (1, 2, 3); field SiteVertexId,\n"
         "LloydEnergy. OUT should be .vtp to keep them.\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string out = args.require("output");
  srmesh::cli::claim_output(out);
  if (!args.has("sites"))
  {
    throw srmesh::cli::usage_error("segment: --sites M is required");
  }
  const long sites = args.get_int("sites", 100, 1, INT_MAX);
  const long iterations = args.get_int("lloyd-iterations", d.lloyd_iterations, 0, INT_MAX);
  const long seed = args.get_int("seed", static_cast<long>(d.seed), 0, INT_MAX);
  const double floor = args.get_double("density-floor", d.density_floor, 0.0, 1e6);
  const double exponent = args.get_double("density-exponent", d.density_exponent, 0.001, 100.0);
  const double clamp = args.get_double("density-clamp", d.density_clamp, 0.001, 1e6);
  const long rounds = args.get_int("max-split-rounds", d.max_split_rounds, 1, INT_MAX);
  const bool paper = args.flag("paper-density");
  const double crease = args.get_double("crease-angle", d.crease_angle, 0.0, 180.0);
  args.finish();
  auto mesh = srmesh::cli::read_mesh(args.positionals()[0]);
  auto filter = vtkSmartPointer<vtkSRSegmentation>::New();
  filter->SetInputData(mesh);
  filter->SetNumberOfSites(static_cast<int>(sites));
  filter->SetLloydIterations(static_cast<int>(iterations));
  filter->SetSeed(static_cast<int>(seed));
  filter->SetDensityFloor(floor);
  filter->SetDensityExponent(exponent);
  filter->SetDensityClamp(clamp);
  filter->SetMaxSplitRounds(static_cast<int>(rounds));
  filter->SetCreaseAngle(crease);
  if (paper)
  {
    filter->SetDensityModeToPaper();
  }
  srmesh::cli::run(filter);
  srmesh::cli::write_mesh(filter->GetOutput(), out);
  return 0;
}
} // namespace

SRMESH_COMMAND(
  30, "segment", "curvature-adapted CVT segmentation with geodesic labelling", segment_main);
