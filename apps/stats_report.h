// The statistics of vtkSRMeshQuality as named rows, printed as a table or as JSON (shared by
// `srmesh stats`, `remesh --stats` and `compare`).
#pragma once

#include <string>
#include <utility>
#include <vector>

class vtkSRMeshQuality;

namespace srmesh
{
namespace cli
{

using StatRows = std::vector<std::pair<std::string, std::string>>;

/// The rows, keyed exactly as `srmesh stats --json` (distances and folded triangles only when a
/// reference was set).
StatRows stats_rows(vtkSRMeshQuality* quality);
/// One JSON object, one key per line.
std::string stats_json(const StatRows& rows, const std::string& indent = "");
/// "key   value" lines.
std::string stats_table(const StatRows& rows);
/// A number as JSON writes it (%.10g).
std::string json_number(double v);

} // namespace cli
} // namespace srmesh
