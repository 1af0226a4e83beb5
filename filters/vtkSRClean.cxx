#include "vtkSRClean.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRStagesInternal.h"

#include "clean/clean.h"

#include <vtkErrorCode.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <vector>

vtkStandardNewMacro(vtkSRClean);

class vtkSRClean::vtkInternals
{
public:
  std::vector<int> ComponentSizes;
};

// The defaults are the core's (CleanOptions).
vtkSRClean::vtkSRClean()
  : Internals(new vtkInternals)
{
  const srmesh::CleanOptions d;
  this->WeldTolerance = d.weld_tolerance;
  this->AreaTolerance = d.area_tolerance;
  this->MinimumComponentFaces = d.min_component_faces;
  this->Orient = d.orient;
}

vtkSRClean::~vtkSRClean()
{
  delete this->Internals;
}

int vtkSRClean::GetComponentSize(int k) const
{
  const auto& s = this->Internals->ComponentSizes;
  return k >= 0 && k < static_cast<int>(s.size()) ? s[k] : -1;
}

void vtkSRClean::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "AreaTolerance: " << this->AreaTolerance << "\n";
  os << indent << "MinimumComponentFaces: " << this->MinimumComponentFaces << "\n";
  os << indent << "Orient: " << (this->Orient ? "On" : "Off") << "\n";
  os << indent << "NumberOfInputPoints: " << this->NumberOfInputPoints << "\n";
  os << indent << "NumberOfInputTriangles: " << this->NumberOfInputTriangles << "\n";
  os << indent << "NumberOfWeldedVertices: " << this->NumberOfWeldedVertices << "\n";
  os << indent << "NumberOfUnusedVertices: " << this->NumberOfUnusedVertices << "\n";
  os << indent << "NumberOfRepeatedIndexFaces: " << this->NumberOfRepeatedIndexFaces << "\n";
  os << indent << "NumberOfZeroAreaFaces: " << this->NumberOfZeroAreaFaces << "\n";
  os << indent << "NumberOfCrackEdgesSplit: " << this->NumberOfCrackEdgesSplit << "\n";
  os << indent << "NumberOfDuplicateFaces: " << this->NumberOfDuplicateFaces << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfNonManifoldVertices: " << this->NumberOfNonManifoldVertices << "\n";
  os << indent << "NumberOfSplitVertices: " << this->NumberOfSplitVertices << "\n";
  os << indent << "NumberOfOrientationCuts: " << this->NumberOfOrientationCuts << "\n";
  os << indent << "NumberOfFlippedFaces: " << this->NumberOfFlippedFaces << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfSmallComponentsRemoved: " << this->NumberOfSmallComponentsRemoved
     << "\n";
  os << indent
     << "NumberOfSmallComponentFacesRemoved: " << this->NumberOfSmallComponentFacesRemoved
     << "\n";
}


int vtkSRClean::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError); // set again by a failure (error_code)
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Internals->ComponentSizes.clear();
  try
  {
    const srmesh::TriMesh mesh = srmesh::bridge::to_trimesh(input);
    srmesh::CleanOptions options;
    options.weld_tolerance = this->WeldTolerance;
    options.area_tolerance = this->AreaTolerance;
    options.min_component_faces = this->MinimumComponentFaces;
    options.orient = this->Orient;
    options.progress = srmesh::bridge::progress_for(this);
    const srmesh::CleanResult r = srmesh::clean_mesh(mesh, options);

    this->NumberOfInputPoints = r.input_vertices;
    this->NumberOfInputTriangles = r.input_faces;
    this->NumberOfWeldedVertices = r.welded_vertices;
    this->NumberOfUnusedVertices = r.unused_vertices_removed;
    this->NumberOfRepeatedIndexFaces = r.repeated_index_faces_removed;
    this->NumberOfZeroAreaFaces = r.zero_area_faces_removed;
    this->NumberOfCrackEdgesSplit = r.crack_edges_split;
    this->NumberOfDuplicateFaces = r.duplicate_faces_removed;
    this->NumberOfNonManifoldEdges = r.nonmanifold_edges;
    this->NumberOfNonManifoldVertices = r.nonmanifold_vertices;
    this->NumberOfSplitVertices = r.vertices_added_by_splitting;
    this->NumberOfOrientationCuts = r.edges_cut_for_orientation;
    this->NumberOfFlippedFaces = r.flipped_faces;
    this->NumberOfComponents = r.num_components();
    this->NumberOfSmallComponentsRemoved = r.small_components_removed;
    this->NumberOfSmallComponentFacesRemoved = r.small_component_faces_removed;
    this->Internals->ComponentSizes = r.component_sizes;

    output->ShallowCopy(srmesh::bridge::clean_to_polydata(r, input));
  }
  catch (const srmesh::Error& e)
  {
    this->SetErrorCode(srmesh::bridge::error_code(e));
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
