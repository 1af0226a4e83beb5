// PLY reading. srmesh reads the format itself: vtkPLYReader 9.1 crashes on truncated files and
// on hostile headers, trusts the face indices, and reads every coordinate as a float.
#pragma once

#include "io/polygon_soup.h"

#include <string>

namespace srmesh
{

/// Reads a PLY file: format ascii, binary_little_endian or binary_big_endian; property types
/// char uchar short ushort int uint float double and their int8 .. float64 names; list
/// properties with any count and entry type. Of the elements, the one named "vertex" gives
/// the points (its properties x, y and z, of any scalar type, kept exactly as doubles: a float
/// coordinate is that float) and the one named "face" the polygons (its list property
/// "vertex_indices", or "vertex_index"); any other element or property, in any order, is
/// skipped. ASCII values are whitespace-separated tokens, each one a number of its property's
/// type. Refused (InvalidInput, "cannot read 'PATH': why"): a broken header, a missing vertex
/// element or coordinate, a second vertex or face element, a count larger than the bytes left
/// in the file can hold (checked before anything is allocated), a file that ends early, a bad
/// number, a face index that is not an integer in 0..vertices-1. A non-finite coordinate is
/// refused as "'PATH': point N has a non-finite coordinate". Data after the last element is
/// ignored.
PolygonSoup read_ply(const std::string& path);

/// The same on bytes in memory (`name` is used in messages): the fuzz harness calls this.
PolygonSoup parse_ply(const char* data, std::size_t size, const std::string& name);

} // namespace srmesh
