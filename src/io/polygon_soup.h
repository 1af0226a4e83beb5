// What srmesh's own mesh readers (legacy VTK, PLY, OBJ, STL) give: points as doubles and the
// four VTK cell kinds, plus the pieces they share (reading a whole file, strict number parsing).
#pragma once

#include "mesh/tri_mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace srmesh
{

/// Cells as offsets (size cells + 1, starting at 0) into a connectivity list, as vtkCellArray
/// stores them.
struct PolyCells
{
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  std::size_t size() const { return offsets.size() - 1; }
  /// Closes the cell made of the points appended to `connectivity` since the last one.
  void close_cell() { offsets.push_back(static_cast<std::int64_t>(connectivity.size())); }
};

/// Points (x y z per point) and cells in the file's order. Every index of every cell is a
/// valid point index when a reader returns it.
struct PolygonSoup
{
  std::vector<double> points;
  PolyCells verts, lines, polys, strips;
  std::size_t num_points() const { return points.size() / 3; }
};

/// The bytes of the file at `path`. Throws InvalidInput ("cannot read 'PATH': cannot open it").
std::string read_whole_file(const std::string& path);

/// `text` for a message: bytes other than printable ASCII as \xNN, at most 60 of them.
std::string printable(const std::string& text);

/// Whole-token number parsing (no leading white space, nothing left over; locale-independent;
/// one leading '+' allowed). False when the token is not a number of that type or out of its
/// range ("nan" and "inf" are numbers: callers check finiteness where it matters).
bool parse_number(const char* begin, const char* end, double& value);
bool parse_number(const char* begin, const char* end, float& value);
bool parse_number(const char* begin, const char* end, std::int64_t& value);

} // namespace srmesh
