// OFF (Object File Format) reading and writing: VTK 9.1 has no OFF reader.
#pragma once

#include "mesh/tri_mesh.h"

#include <string>

namespace srmesh
{

/// Reads an ASCII OFF file (optionally "COFF"/"NOFF" headers; colours and normals are
/// skipped). Polygons are fan-triangulated. Throws InvalidInput with the line that failed.
TriMesh read_off(const std::string& path);

/// Writes an ASCII OFF file. Throws ProcessingError when the file cannot be written.
void write_off(const TriMesh& mesh, const std::string& path);

} // namespace srmesh
