#include "stats_report.h"

#include "vtkSRMeshQuality.h"

#include <cstdio>

namespace srmesh
{
namespace cli
{

std::string json_number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

StatRows stats_rows(vtkSRMeshQuality* filter)
{
  StatRows rows = {
    { "vertices", std::to_string(filter->GetNumberOfUsedVertices()) },
    { "triangles", std::to_string(filter->GetNumberOfTriangles()) },
    { "Qmin", json_number(filter->GetQmin()) },
    { "Qavg", json_number(filter->GetQavg()) },
    { "theta_min", json_number(filter->GetThetaMin()) },
    { "theta_min_avg", json_number(filter->GetThetaMinAvg()) },
    { "pct_theta_lt_30", json_number(filter->GetPctThetaLt30()) },
    { "regular_vertex_pct", json_number(filter->GetRegularVertexPct()) },
    { "irregular_vertices", std::to_string(filter->GetIrregularVertices()) },
    { "boundary_loops", std::to_string(filter->GetBoundaryLoops()) },
    { "nonmanifold_edges", std::to_string(filter->GetNonmanifoldEdges()) },
    { "euler", std::to_string(filter->GetEuler()) },
    { "degenerate_triangles", std::to_string(filter->GetDegenerateTriangles()) },
  };
  if (filter->GetHasDistance())
  {
    rows.emplace_back("hausdorff_pct_diag", json_number(filter->GetHausdorffPctDiag()));
    rows.emplace_back("rms_pct_diag", json_number(filter->GetRmsPctDiag()));
    rows.emplace_back("folded_triangles", std::to_string(filter->GetFoldedTriangles()));
    rows.emplace_back("folded_triangles_pct", json_number(filter->GetFoldedTrianglesPct()));
  }
  return rows;
}

std::string stats_json(const StatRows& rows, const std::string& indent)
{
  std::string s = "{\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    s += indent + "  \"" + rows[i].first + "\": " + rows[i].second +
      (i + 1 < rows.size() ? ",\n" : "\n");
  }
  return s + indent + "}";
}

std::string stats_table(const StatRows& rows)
{
  std::string s;
  for (const auto& r : rows)
  {
    s += r.first + std::string(r.first.size() < 22 ? 22 - r.first.size() : 1, ' ') + r.second + "\n";
  }
  return s;
}

} // namespace cli
} // namespace srmesh
