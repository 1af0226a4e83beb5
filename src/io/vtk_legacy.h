// Legacy VTK (.vtk) POLYDATA reading: vtkPolyDataReader 9.1 crashes on truncated files and on
// random bodies, so srmesh reads the format itself and checks every count, token and index.
#pragma once

#include "io/polygon_soup.h"

#include <string>

namespace srmesh
{

/// Reads a legacy VTK file (versions 1.0 to 5.1, ASCII or BINARY) of DATASET POLYDATA: the
/// points and the cells, in the file's order. Dataset FIELD data and METADATA blocks are
/// skipped; POINT_DATA and CELL_DATA (arrays, not used by srmesh) end the reading. Every count
/// is checked against the bytes left in the file before anything is allocated, every number is
/// checked, and every point index must be in range. Throws InvalidInput ("cannot read 'PATH':
/// why").
PolygonSoup read_vtk_legacy(const std::string& path);

/// The same on bytes in memory (`name` is used in messages): the fuzz harness calls this.
PolygonSoup parse_vtk_legacy(const char* data, std::size_t size, const std::string& name);

} // namespace srmesh
