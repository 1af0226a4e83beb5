#include "vtkSRMeshConvertInternal.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace srmesh
{
namespace bridge
{

TriMesh to_trimesh(vtkPolyData* input, bool validate)
{
  TriMesh mesh;
  if (!input)
  {
    throw InvalidInput("no input mesh");
  }
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    mesh.points[i] = Vec3(p[0], p[1], p[2]);
  }
  auto add_polys = [&](vtkCellArray* cells) {
    if (!cells)
    {
      return;
    }
    auto it = ::vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        mesh.faces.push_back(
          { static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) });
      }
    }
  };
  add_polys(input->GetPolys());
  if (vtkCellArray* strips = input->GetStrips())
  {
    auto it = ::vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        if (k % 2 == 0)
        {
          mesh.faces.push_back({ static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]),
            static_cast<int>(ids[k + 2]) });
        }
        else
        {
          mesh.faces.push_back({ static_cast<int>(ids[k + 1]), static_cast<int>(ids[k]),
            static_cast<int>(ids[k + 2]) });
        }
      }
    }
  }
  if (validate)
  {
    validate_mesh(mesh);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> to_polydata(const TriMesh& mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(mesh.faces.size()),
    3 * static_cast<vtkIdType>(mesh.faces.size()));
  for (const Face& f : mesh.faces)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

vtkSmartPointer<vtkDataArray> make_array(const std::string& name, const std::vector<double>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return a;
}

vtkSmartPointer<vtkDataArray> make_int_array(const std::string& name, const std::vector<int>& values)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return a;
}

unsigned long error_code(const srmesh::Error& e)
{
  static_assert(kInvalidInputError == vtkErrorCode::UserError + 1, "ErrorKind follows UserError");
  if (dynamic_cast<const InvalidInput*>(&e))
  {
    return kInvalidInputError;
  }
  if (dynamic_cast<const InvalidParameter*>(&e))
  {
    return kInvalidParameterError;
  }
  return kProcessingError;
}

ProgressCallback progress_for(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * fraction);
    return !algorithm->GetAbortExecute();
  };
}

} // namespace bridge
} // namespace srmesh
