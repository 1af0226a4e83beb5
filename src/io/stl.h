// STL reading. srmesh reads the format itself: vtkSTLReader 9.1 allocates the triangle count
// of a binary header before reading, and guesses binary or ASCII from the first 256 bytes.
#pragma once

#include "io/polygon_soup.h"

#include <string>

namespace srmesh
{

/// Reads an STL file. It is binary when its size is 84 + 50 x the triangle count of its
/// header (bytes 80..83, little-endian), else ASCII when its first word is "solid" (and
/// binary after all when that is no valid ASCII and the count fits in the file), else binary
/// again: then the count must fit in the file, and bytes after its triangles are ignored. ASCII is "solid [name]", facets "facet normal ni nj nk / outer loop / vertex x y z
/// (3 times) / endloop / endfacet", "endsolid [name]", any number of solids one after the
/// other, keywords in any case. Coordinates are floats (ASCII ones read as the nearest float);
/// facet normals are not used. The points are merged as vtkSTLReader merges them: each
/// triangle corner becomes the first earlier point of exactly the same coordinates (0 and -0
/// are the same) or a new point, in the file's order, and a triangle left with two equal corners
/// is dropped (its points stay). Refused (InvalidInput, "cannot read 'PATH': why"): a binary
/// file shorter than its header or its count, a non-finite coordinate, broken ASCII syntax
/// (with its line number), an ASCII file that ends inside a facet.
PolygonSoup read_stl(const std::string& path);

/// The same on bytes in memory (`name` is used in messages): the fuzz harness calls this.
PolygonSoup parse_stl(const char* data, std::size_t size, const std::string& name);

} // namespace srmesh
