// vtkPolyData <-> core TriMesh for the program, the tests and the benchmarks (the filter
// module has its own private copy in filters/vtkSRMeshConvertInternal.h, which is not exported).
#pragma once

#include "mesh/tri_mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace srmesh
{
namespace cli
{

/// Points and polygons of `pd` (polygons fan-triangulated; lines, vertices, strips ignored).
TriMesh to_trimesh(vtkPolyData* pd);
/// A polydata with the mesh's points (double precision) and triangles.
vtkSmartPointer<vtkPolyData> to_polydata(const TriMesh& mesh);

} // namespace cli
} // namespace srmesh
