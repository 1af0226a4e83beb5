// srmesh stats MESH [--ref REF] [--json]
#include "cli.h"

#include "vtkSRMeshQuality.h"

#include <vtkPolyData.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
std::string number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

int stats_main(int argc, char** argv)
{
  srmesh::cli::Args args("stats", argc, argv, { "json" });
  if (args.help())
  {
    std::cout
      << "usage: srmesh stats MESH [--ref REF] [--json] [--samples N] [-o OUT.vtp]\n\n"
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
         "  rms_pct_diag          max of the two one-sided RMS distances\n\n"
         "options:\n"
         "  --ref REF      reference surface for the distances\n"
         "  --json         print one JSON object with exactly the keys above\n"
         "  --samples N    sample points per surface besides the vertices (default 0 = automatic:\n"
         "                 4 x triangles of the larger mesh, clamped to [50000, 1000000])\n"
         "  -o OUT         also write MESH with the cell arrays Quality and MinAngle (.vtp)\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string ref_path = args.get("ref", "");
  if (args.has("ref") && ref_path.empty())
  {
    throw srmesh::cli::usage_error("--ref needs a file name (see srmesh stats --help)");
  }
  const bool json = args.flag("json");
  const long samples = args.get_int("samples", 0, 0, 100000000);
  const std::string out = args.get("output", "");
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

  std::vector<std::pair<std::string, std::string>> rows = {
    { "vertices", std::to_string(filter->GetNumberOfUsedVertices()) },
    { "triangles", std::to_string(filter->GetNumberOfTriangles()) },
    { "Qmin", number(filter->GetQmin()) },
    { "Qavg", number(filter->GetQavg()) },
    { "theta_min", number(filter->GetThetaMin()) },
    { "theta_min_avg", number(filter->GetThetaMinAvg()) },
    { "pct_theta_lt_30", number(filter->GetPctThetaLt30()) },
    { "regular_vertex_pct", number(filter->GetRegularVertexPct()) },
    { "irregular_vertices", std::to_string(filter->GetIrregularVertices()) },
    { "boundary_loops", std::to_string(filter->GetBoundaryLoops()) },
    { "nonmanifold_edges", std::to_string(filter->GetNonmanifoldEdges()) },
    { "euler", std::to_string(filter->GetEuler()) },
    { "degenerate_triangles", std::to_string(filter->GetDegenerateTriangles()) },
  };
  if (filter->GetHasDistance())
  {
    rows.emplace_back("hausdorff_pct_diag", number(filter->GetHausdorffPctDiag()));
    rows.emplace_back("rms_pct_diag", number(filter->GetRmsPctDiag()));
  }
  if (json)
  {
    std::cout << "{\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      std::cout << "  \"" << rows[i].first << "\": " << rows[i].second
                << (i + 1 < rows.size() ? ",\n" : "\n");
    }
    std::cout << "}\n";
  }
  else
  {
    for (const auto& r : rows)
    {
      std::cout << r.first << std::string(22 - r.first.size(), ' ') << r.second << "\n";
    }
  }
  return 0;
}
} // namespace

SRMESH_COMMAND(10, "stats", "triangle quality, topology and (with --ref) Hausdorff/RMS statistics",
  stats_main);
