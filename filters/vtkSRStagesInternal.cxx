#include "vtkSRStagesInternal.h"

#include "vtkSRLayoutInternal.h"
#include "vtkSRMeshConvertInternal.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

namespace srmesh
{
namespace bridge
{

namespace
{
void add_count(vtkFieldData* fd, const char* name, int value)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}
} // namespace

vtkSmartPointer<vtkPolyData> clean_to_polydata(const CleanResult& r, vtkPolyData* input)
{
  vtkSmartPointer<vtkPolyData> out = to_polydata(r.mesh);
  vtkPointData* pd = out->GetPointData();
  const vtkIdType n = static_cast<vtkIdType>(r.vertex_map.size());
  if (input)
  {
    vtkPointData* in = input->GetPointData();
    pd->CopyAllocate(in, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      pd->CopyData(in, r.vertex_map[i], i);
    }
  }
  pd->AddArray(make_int_array("Original_Point_Id", r.vertex_map));
  out->GetCellData()->AddArray(make_int_array("Original_Triangle_Id", r.face_map));
  vtkFieldData* fd = out->GetFieldData();
  add_count(fd, "Clean_Welded_Vertices", r.welded_vertices);
  add_count(fd, "Clean_Unused_Vertices", r.unused_vertices_removed);
  add_count(fd, "Clean_Repeated_Index_Faces", r.repeated_index_faces_removed);
  add_count(fd, "Clean_Zero_Area_Faces", r.zero_area_faces_removed);
  add_count(fd, "Clean_Crack_Edges_Split", r.crack_edges_split);
  add_count(fd, "Clean_Duplicate_Faces", r.duplicate_faces_removed);
  add_count(fd, "Clean_NonManifold_Edges", r.nonmanifold_edges);
  add_count(fd, "Clean_NonManifold_Vertices", r.nonmanifold_vertices);
  add_count(fd, "Clean_Split_Vertices", r.vertices_added_by_splitting);
  add_count(fd, "Clean_Orientation_Cuts", r.edges_cut_for_orientation);
  add_count(fd, "Clean_Flipped_Faces", r.flipped_faces);
  add_count(fd, "Clean_Components", r.num_components());
  add_count(fd, "Clean_Small_Components_Removed", r.small_components_removed);
  add_count(fd, "Clean_Small_Component_Faces_Removed", r.small_component_faces_removed);
  return out;
}

void add_curvature_arrays(vtkPolyData* mesh, const CurvatureResult& r)
{
  vtkPointData* pd = mesh->GetPointData();
  pd->AddArray(make_array("Gauss_Curvature", r.gauss));
  pd->AddArray(make_array("Mean_Curvature", r.mean));
  pd->AddArray(make_array("Vertex_Area", r.area));
  pd->AddArray(make_array("Curvature_Density", r.density));
  pd->SetActiveScalars("Curvature_Density");
}

void add_segmentation_arrays(vtkPolyData* mesh, const Segmentation& seg, bool add_density)
{
  vtkPointData* pd = mesh->GetPointData();
  pd->AddArray(make_int_array("SegmentId", seg.label));
  pd->AddArray(make_array("GeodesicDistance", seg.distance));
  pd->AddArray(make_int_array("VertexType", seg.vertex_type));
  if (add_density)
  {
    pd->AddArray(make_array("Curvature_Density", seg.density));
  }
  pd->SetActiveScalars("SegmentId");
  mesh->GetCellData()->AddArray(make_int_array("FaceType", seg.face_type));
  auto sites = vtkSmartPointer<vtkIdTypeArray>::New();
  sites->SetName("SiteVertexId");
  sites->SetNumberOfTuples(static_cast<vtkIdType>(seg.sites.size()));
  for (std::size_t i = 0; i < seg.sites.size(); ++i)
  {
    sites->SetValue(static_cast<vtkIdType>(i), seg.sites[i]);
  }
  mesh->GetFieldData()->AddArray(sites);
  mesh->GetFieldData()->AddArray(make_array("LloydEnergy", seg.lloyd_energy));
}

void add_stitch_counts(vtkFieldData* fd, const StitchResult& r)
{
  add_count(fd, "MergedVertices", r.merged_vertices);
  add_count(fd, "StripFaces", r.strip_faces);
  add_count(fd, "CornerFaces", r.corner_faces);
  add_count(fd, "Flips", r.flips);
  add_count(fd, "SnappedVertices", r.snap.snapped);
  add_count(fd, "FarEdgeFlips", r.far_edge_flips);
  add_count(fd, "FarEdgeSplits", r.far_edge_splits);
  add_count(fd, "RepairMoves", r.repair.moves);
  add_count(fd, "RepairFlips", r.repair.flips);
  add_count(fd, "FeatureChains", r.feature_chains);
  add_count(fd, "FeatureVertices", r.features_used ? r.feature_vertices : 0);
}

vtkSmartPointer<vtkPolyData> hierarchy_level_to_polydata(const SemiRegularHierarchy& h, int k)
{
  vtkSmartPointer<vtkPolyData> pd = to_polydata(h.levels[k]);
  auto parent = vtkSmartPointer<vtkIntArray>::New();
  parent->SetName("ParentEdge");
  parent->SetNumberOfComponents(2);
  parent->SetNumberOfTuples(static_cast<vtkIdType>(h.parent_edge[k].size()));
  for (std::size_t i = 0; i < h.parent_edge[k].size(); ++i)
  {
    parent->SetTypedComponent(static_cast<vtkIdType>(i), 0, h.parent_edge[k][i][0]);
    parent->SetTypedComponent(static_cast<vtkIdType>(i), 1, h.parent_edge[k][i][1]);
  }
  pd->GetPointData()->AddArray(parent);
  return pd;
}

vtkSmartPointer<vtkPolyData> remesh_to_polydata(const RemeshResult& r)
{
  vtkSmartPointer<vtkPolyData> out = r.hierarchy.levels.empty()
    ? to_polydata(r.mesh)
    : hierarchy_level_to_polydata(r.hierarchy, r.hierarchy.num_levels());
  out->GetCellData()->AddArray(make_int_array("SegmentId", r.face_segment));
  vtkFieldData* fd = out->GetFieldData();
  add_stitch_counts(fd, r.stitch);
  add_count(fd, "RemeshSites", r.sites);
  add_count(fd, "RemeshSegments", r.segments);
  add_count(fd, "RemeshPinned", r.pinned);
  add_count(fd, "RemeshFullRuns", r.full_runs);
  add_count(fd, "RemeshSeed", r.seed);
  add_count(fd, "ZeroAreaFlips", r.zero_area.flipped);
  add_count(fd, "ZeroAreaRemoved", r.zero_area.removed);
  add_count(fd, "ZeroAreaNudged", r.zero_area.nudged);
  return out;
}

std::vector<StageOutput> stages_to_polydata(const RemeshResult& r, vtkPolyData* input)
{
  std::vector<StageOutput> out;
  vtkSmartPointer<vtkPolyData> clean = clean_to_polydata(r.clean, input);
  auto curvature = vtkSmartPointer<vtkPolyData>::New();
  curvature->ShallowCopy(clean);
  add_curvature_arrays(curvature, r.stages.curvature);
  // The segmentation ran on the resampled input when the resampling split edges: its arrays
  // go on that surface, with the curvature density interpolated to it.
  vtkSmartPointer<vtkPolyData> segments;
  if (r.stages.sampled.num_vertices() > r.clean.mesh.num_vertices())
  {
    segments = to_polydata(r.stages.sampled);
    add_segmentation_arrays(segments, r.stages.segmentation, true);
  }
  else
  {
    segments = vtkSmartPointer<vtkPolyData>::New();
    segments->ShallowCopy(curvature);
    add_segmentation_arrays(segments, r.stages.segmentation, false);
  }
  out.push_back({ "clean", clean });
  out.push_back({ "curvature", curvature });
  out.push_back({ "segments", segments });
  out.push_back({ "patches", layout_to_polydata(r.stages.layout) });
  out.push_back({ "submeshes", submeshes_to_polydata(r.stages.submeshes) });
  return out;
}

} // namespace bridge
} // namespace srmesh
