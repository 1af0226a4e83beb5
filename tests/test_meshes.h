// Procedural meshes with known geometry, and paths for the tests.
#pragma once

#include "mesh/tri_mesh.h"

#include <string>

namespace srmesh
{
namespace test
{

/// Icosahedron inscribed in a sphere of radius `radius`, outward faces.
TriMesh icosahedron(double radius = 1.0);
/// Icosahedron with `levels` midpoint subdivisions projected onto the sphere (levels 5: 10242
/// vertices).
TriMesh icosphere(int levels, double radius = 1.0);
/// Closed torus grid: `nu` steps around the main circle (radius R), `nv` around the tube (r).
TriMesh torus(int nu, int nv, double R, double r);
/// Flat grid on [0,sx] x [0,sy] in the z = 0 plane, nx x ny quads split into triangles (faces
/// point to +z). `alternate` flips the diagonal in a checkerboard.
TriMesh grid(int nx, int ny, double sx = 1.0, double sy = 1.0, bool alternate = false);

/// Smallest angle (degrees) of the triangles of `m` (180 for a mesh without faces).
double min_angle(const TriMesh& m);

/// Absolute path of a file in testing_data/.
std::string data_path(const std::string& name);

} // namespace test
} // namespace srmesh
