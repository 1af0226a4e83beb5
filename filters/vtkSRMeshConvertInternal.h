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

/// The error code a filter sets (vtkAlgorithm::GetErrorCode(), protected SetErrorCode) with
/// the ErrorEvent of a failure, so that a caller can tell a bad input from a bad parameter and
/// from a failed computation (the command line maps them to exit codes 3, 2 and 4). NoError
/// before and after a successful run.
enum ErrorKind : unsigned long
{
  kInvalidInputError = 40000 + 1,     ///< vtkErrorCode::UserError + 1: srmesh::InvalidInput
  kInvalidParameterError = 40000 + 2, ///< srmesh::InvalidParameter
  kProcessingError = 40000 + 3,       ///< srmesh::ProcessingError and any other Error
};
unsigned long error_code(const srmesh::Error& e);

/// Progress callback for the core that forwards to UpdateProgress on `algorithm` between
/// `begin` and `end` and stops when the algorithm's AbortExecute flag is set.
ProgressCallback progress_for(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);

} // namespace bridge
} // namespace srmesh
