// Conversion between vtkPolyData and the core's TriMesh (private to the module: not wrapped).
#pragma once

#include "mesh/tri_mesh.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;
class vtkDataArray;
class vtkAlgorithm;

namespace srmesh
{
namespace bridge
{

/// Copies the points and triangles of `input` into a TriMesh. Polygons with more than three
/// corners are fan-triangulated, strips triangulated; lines and vertices are ignored. With
/// `validate`, throws InvalidInput (empty, non-finite coordinates, bad indices) with the core's
/// messages (validate_mesh); without, the mesh is copied as it is.
TriMesh to_trimesh(vtkPolyData* input, bool validate = true);

/// A polydata with the mesh's points (double precision) and triangles.
vtkSmartPointer<vtkPolyData> to_polydata(const TriMesh& mesh);

/// A double point array named `name` (1 component) filled from `values`.
vtkSmartPointer<vtkDataArray> make_array(const std::string& name, const std::vector<double>& values);
/// An int array named `name` (1 component) filled from `values`.
vtkSmartPointer<vtkDataArray> make_int_array(const std::string& name, const std::vector<int>& values);

/// Progress callback for the core that forwards to UpdateProgress on `algorithm` between
/// `begin` and `end` and stops when the algorithm's AbortExecute flag is set.
ProgressCallback progress_for(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);

} // namespace bridge
} // namespace srmesh
