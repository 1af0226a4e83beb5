#include "vtkSRMeshQuality.h"

#include "vtkSRMeshConvertInternal.h"

#include "quality/quality.h"

#include <vtkErrorCode.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

vtkStandardNewMacro(vtkSRMeshQuality);

namespace
{
// True when every cell of `pd` is a triangle in its polys (nothing to triangulate or drop).
bool only_triangles(vtkPolyData* pd)
{
  if (pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfStrips() > 0)
  {
    return false;
  }
  vtkCellArray* polys = pd->GetPolys();
  if (!polys)
  {
    return true;
  }
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    if (it->GetCurrentCell()->GetNumberOfIds() != 3)
    {
      return false;
    }
  }
  return true;
}

void add_field(vtkFieldData* fd, const char* name, double value)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void add_field(vtkFieldData* fd, const char* name, int value)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

vtkSRMeshQuality::vtkSRMeshQuality()
{
  this->SetNumberOfInputPorts(2);
}

void vtkSRMeshQuality::SetReferenceData(vtkPolyData* reference)
{
  this->SetInputData(1, reference);
}

void vtkSRMeshQuality::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkSRMeshQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkSRMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DegenerateTolerance: " << this->DegenerateTolerance << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfUsedVertices: " << this->NumberOfUsedVertices << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "Qmin: " << this->Qmin << "\n";
  os << indent << "Qavg: " << this->Qavg << "\n";
  os << indent << "ThetaMin: " << this->ThetaMin << "\n";
  os << indent << "ThetaMinAvg: " << this->ThetaMinAvg << "\n";
  os << indent << "PctThetaLt30: " << this->PctThetaLt30 << "\n";
  os << indent << "RegularVertexPct: " << this->RegularVertexPct << "\n";
  os << indent << "IrregularVertices: " << this->IrregularVertices << "\n";
  os << indent << "BoundaryLoops: " << this->BoundaryLoops << "\n";
  os << indent << "NonmanifoldEdges: " << this->NonmanifoldEdges << "\n";
  os << indent << "Euler: " << this->Euler << "\n";
  os << indent << "DegenerateTriangles: " << this->DegenerateTriangles << "\n";
  os << indent << "HasDistance: " << this->HasDistance << "\n";
  os << indent << "Hausdorff: " << this->Hausdorff << "\n";
  os << indent << "Rms: " << this->Rms << "\n";
  os << indent << "HausdorffPctDiag: " << this->HausdorffPctDiag << "\n";
  os << indent << "RmsPctDiag: " << this->RmsPctDiag << "\n";
  os << indent << "ReferenceDiagonal: " << this->ReferenceDiagonal << "\n";
  os << indent << "FoldedTriangles: " << this->FoldedTriangles << "\n";
  os << indent << "FoldedTrianglesPct: " << this->FoldedTrianglesPct << "\n";
}

int vtkSRMeshQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->HasDistance = false;
  try
  {
    if (input && !only_triangles(input))
    {
      auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
      tri->SetInputData(input);
      tri->PassVertsOff();
      tri->PassLinesOff();
      tri->Update();
      output->ShallowCopy(tri->GetOutput());
    }
    else if (input)
    {
      output->ShallowCopy(input);
    }
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(input ? output : nullptr);
    srmesh::QualityOptions options;
    options.degenerate_tolerance = this->DegenerateTolerance;
    options.progress = srmesh::bridge::progress_for(this, 0.0, reference ? 0.2 : 1.0);
    const srmesh::QualityResult q = srmesh::compute_quality(mesh, options);
    this->NumberOfUsedVertices = q.vertices;
    this->NumberOfTriangles = q.triangles;
    this->Qmin = q.q_min;
    this->Qavg = q.q_avg;
    this->ThetaMin = q.theta_min;
    this->ThetaMinAvg = q.theta_min_avg;
    this->PctThetaLt30 = q.pct_theta_lt_30;
    this->RegularVertexPct = q.regular_vertex_pct;
    this->IrregularVertices = q.irregular_vertices;
    this->BoundaryLoops = q.boundary_loops;
    this->NonmanifoldEdges = q.nonmanifold_edges;
    this->Euler = q.euler;
    this->DegenerateTriangles = q.degenerate_triangles;

    vtkCellData* cd = output->GetCellData();
    cd->AddArray(srmesh::bridge::make_array("Quality", q.quality));
    cd->AddArray(srmesh::bridge::make_array("MinAngle", q.min_angle));
    cd->SetActiveScalars("Quality");
    vtkFieldData* fd = output->GetFieldData();
    add_field(fd, "vertices", q.vertices);
    add_field(fd, "triangles", q.triangles);
    add_field(fd, "Qmin", q.q_min);
    add_field(fd, "Qavg", q.q_avg);
    add_field(fd, "theta_min", q.theta_min);
    add_field(fd, "theta_min_avg", q.theta_min_avg);
    add_field(fd, "pct_theta_lt_30", q.pct_theta_lt_30);
    add_field(fd, "regular_vertex_pct", q.regular_vertex_pct);
    add_field(fd, "irregular_vertices", q.irregular_vertices);
    add_field(fd, "boundary_loops", q.boundary_loops);
    add_field(fd, "nonmanifold_edges", q.nonmanifold_edges);
    add_field(fd, "euler", q.euler);
    add_field(fd, "degenerate_triangles", q.degenerate_triangles);

    if (reference)
    {
      srmesh::TriMesh ref;
      try
      {
        ref = srmesh::bridge::to_trimesh(reference);
        srmesh::validate_mesh(ref);
      }
      catch (const srmesh::InvalidInput& e)
      {
        throw srmesh::InvalidInput(std::string("reference: ") + e.what());
      }
      srmesh::DistanceOptions d_options;
      d_options.samples = this->NumberOfSamples;
      d_options.threads = this->NumberOfThreads;
      d_options.progress = srmesh::bridge::progress_for(this, 0.2, 1.0);
      const srmesh::DistanceResult d = srmesh::compute_distance(mesh, ref, d_options);
      this->HasDistance = true;
      this->Hausdorff = d.hausdorff;
      this->Rms = d.rms;
      this->HausdorffPctDiag = d.hausdorff_pct_diag;
      this->RmsPctDiag = d.rms_pct_diag;
      this->ReferenceDiagonal = d.reference_diagonal;
      this->FoldedTriangles = d.folded_triangles;
      this->FoldedTrianglesPct = d.folded_triangles_pct;
      cd->AddArray(srmesh::bridge::make_int_array(
        "Folded", std::vector<int>(d.folded.begin(), d.folded.end())));
      add_field(fd, "hausdorff_pct_diag", d.hausdorff_pct_diag);
      add_field(fd, "rms_pct_diag", d.rms_pct_diag);
      add_field(fd, "hausdorff", d.hausdorff);
      add_field(fd, "rms", d.rms);
      add_field(fd, "folded_triangles", d.folded_triangles);
      add_field(fd, "folded_triangles_pct", d.folded_triangles_pct);
    }
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    output->Initialize(); // no partial result
    this->HasDistance = false;
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
