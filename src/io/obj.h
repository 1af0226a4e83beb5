// Wavefront OBJ reading. srmesh reads the format itself: vtkOBJReader 9.1 reads "nan" and
// "inf" as 0, trusts every index and splits a mesh whose texture or normal indices differ from
// its vertex indices into one triangle per face.
#pragma once

#include "io/polygon_soup.h"

#include <string>

namespace srmesh
{

/// Reads an OBJ file: "v x y z" lines give the points (read as floats, what vtkOBJReader
/// gives, unless a coordinate exceeds 100 times the bounding-box diagonal: then as doubles, so
/// that a mesh far from the origin keeps its shape; a coordinate beyond the float range is
/// refused; further values on the line, w or a colour, are ignored), "f" lines the polygons (3 or more corners), "l" lines polylines (2 or
/// more) and "p" lines vertices (1 or more). A corner is v, v/vt, v//vn or v/vt/vn, forms mixed
/// freely; an index is 1-based, or negative: relative to the points (texture coordinates,
/// normals) defined so far, -1 the last one. Texture coordinate and normal indices are checked
/// against the "vt" and "vn" lines and not used otherwise. '#' starts a comment, a '\' at the
/// end of a line continues it on the next; other commands (g, o, s, usemtl, mtllib, vp, ...)
/// are ignored. Refused (InvalidInput, "cannot read 'PATH': line N: why"): a bad number, a
/// vertex without three coordinates, a bad index or one out of range, a face of fewer than 3
/// corners. A non-finite coordinate is refused as "'PATH': point N has a non-finite coordinate".
PolygonSoup read_obj(const std::string& path);

/// The same on bytes in memory (`name` is used in messages): the fuzz harness calls this.
PolygonSoup parse_obj(const char* data, std::size_t size, const std::string& name);

} // namespace srmesh
