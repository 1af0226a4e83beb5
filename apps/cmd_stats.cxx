// srmesh stats MESH [--ref REF] [--json]
#include "cli.h"
#include "hierarchy_io.h"

#include "stats_report.h"
#include "vtkSRMeshQuality.h"

#include <vtkPolyData.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
int stats_main(int argc, char** argv)
{
  srmesh::cli::Args args("stats", argc, argv, { "json" });
  if (args.help())
  {
    std::cout
      << "usage: srmesh stats MESH [--ref REF] [--json] [--samples N] [-o OUT.vtp]\n"
         "                    [--hierarchy DIR]\n\n"
         "Triangle quality and topology statistics of MESH (vtkSRMeshQuality):\n"
         "  vertices              vertices used by faces\n"
         "  triangles             number of triangles (polygons are triangulated)\n"
         "  Qmin, Qavg            min / mean of Q_t = (6/sqrt(3)) * inradius / longest edge\n"
         "  theta_min             smallest angle of all triangles (degrees)\n"
         "  theta_min_avg         mean of the smallest angle of each triangle (degrees)\n"
         "  pct_theta_lt_30       percent of triangles whose smallest angle is < 30 degrees\n"
         "  regular_vertex_pct    percent of used vertices with valence 6 (interior) or 4\n"
         "                        (boundary)\n"
         "  irregular_vertices    used vertices that are not regular\n"
         "  boundary_loops        closed boundary polygons (split at pinched vertices)\n"
         "  nonmanifold_edges     edges with three or more triangles\n"
         "  euler                 V - E + F over used vertices\n"
         "  degenerate_triangles  triangles with 2*area <= 1e-12 * (bbox diagonal)^2\n"
         "With --ref REF also the two-sided distances between MESH and REF, sampled over both\n"
         "surfaces (vertices + N area-weighted points each), in percent of REF's bounding-box\n"
         "diagonal:\n"
         "  hausdorff_pct_diag    max of the two one-sided Hausdorff distances\n"
         "  rms_pct_diag          max of the two one-sided RMS distances\n"
         "and the triangles of MESH folded against REF (normal more than 90 degrees from that of\n"
         "the REF triangle nearest to the triangle's centroid):\n"
         "  folded_triangles      their number\n"
         "  folded_triangles_pct  percent of MESH's triangles\n"
         "With --hierarchy DIR (written by srmesh remesh --connectivity semi-regular):\n"
         "  hierarchy_levels          L: DIR holds level0.vtp .. levelL.vtp (-1: none)\n"
         "  subdivision_connectivity  true when every level is the 1-to-4 split of the one\n"
         "                            below (by ParentEdge) and MESH has the finest level's\n"
         "                            points and triangles; what fails is said on stderr\n\n"
         "options:\n"
         "  --ref REF      reference surface for the distances and folded triangles\n"
         "  --json         print one JSON object with exactly the keys above\n"
         "  --hierarchy DIR  check the semi-regular hierarchy folder DIR of MESH\n"
         "  --samples N    sample points per surface besides the vertices (default 0 = automatic:\n"
         "                 4 x triangles of the larger mesh, clamped to [50000, 1000000];\n"
         "                 at most 10000000)\n"
         "  -o OUT         also write MESH with the cell arrays Quality, MinAngle and (with --ref)\n"
         "                 Folded (.vtp)\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string ref_path = args.get("ref", "");
  if (args.has("ref") && ref_path.empty())
  {
    throw srmesh::cli::usage_error("--ref needs a file name (see srmesh stats --help)");
  }
  const bool json = args.flag("json");
  const std::string hierarchy = args.get("hierarchy", "");
  if (args.has("hierarchy") && hierarchy.empty())
  {
    throw srmesh::cli::usage_error("--hierarchy needs a directory (see srmesh stats --help)");
  }
  const long samples = args.get_int("samples", 0, 0, 10000000);
  const std::string out = args.get("output", "");
  if (!out.empty())
  {
    srmesh::cli::claim_output(out);
  }
  args.finish();

  auto mesh = srmesh::cli::read_mesh(args.positionals()[0]);
  vtkSmartPointer<vtkPolyData> ref;
  if (!ref_path.empty())
  {
    ref = srmesh::cli::read_mesh(ref_path);
  }
  auto filter = vtkSmartPointer<vtkSRMeshQuality>::New();
  filter->SetInputData(mesh);
  if (ref)
  {
    filter->SetReferenceData(ref);
  }
  filter->SetNumberOfSamples(static_cast<int>(samples));
  srmesh::cli::run(filter);
  if (!out.empty())
  {
    srmesh::cli::write_mesh(filter->GetOutput(), out);
  }

  srmesh::cli::StatRows rows = srmesh::cli::stats_rows(filter);
  if (!hierarchy.empty())
  {
    const srmesh::cli::HierarchyCheck c = srmesh::cli::check_hierarchy_directory(hierarchy, mesh);
    rows.emplace_back("hierarchy_levels", std::to_string(c.levels));
    rows.emplace_back("subdivision_connectivity", c.problem.empty() ? "true" : "false");
    if (!c.problem.empty())
    {
      std::cerr << "stats: no subdivision connectivity: " << c.problem << "\n";
    }
  }
  std::cout << (json ? srmesh::cli::stats_json(rows) + "\n" : srmesh::cli::stats_table(rows));
  return 0;
}
} // namespace

SRMESH_COMMAND(10, "stats", "triangle quality, topology and (with --ref) Hausdorff/RMS statistics",
  stats_main);
