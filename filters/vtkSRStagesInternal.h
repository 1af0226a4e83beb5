// The stage results of the core as VTK data: the arrays every filter and `srmesh remesh
// --keep-stages` write (private to the module: not wrapped). One place for the array names.
#pragma once

#include "clean/clean.h"
#include "curvature/curvature.h"
#include "remesh/remesh.h"
#include "segment/segmentation.h"
#include "stitch/stitch.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

namespace srmesh
{
namespace bridge
{

/// The cleaned mesh with the point data of `input` (may be null) carried over through the
/// vertex map, point array Original_Point_Id, cell array Original_Triangle_Id and the
/// Clean_* counts as one-value field arrays.
vtkSmartPointer<vtkPolyData> clean_to_polydata(const CleanResult& r, vtkPolyData* input);

/// Adds point arrays Gauss_Curvature, Mean_Curvature, Vertex_Area and Curvature_Density
/// (active scalars) to `mesh`.
void add_curvature_arrays(vtkPolyData* mesh, const CurvatureResult& r);

/// Adds point arrays SegmentId (active scalars), GeodesicDistance, VertexType, Curvature_Density
/// (with `add_density`); cell array FaceType; field arrays SiteVertexId and LloydEnergy.
void add_segmentation_arrays(vtkPolyData* mesh, const Segmentation& seg, bool add_density);

/// Adds the stitcher's counts as one-value int field arrays (MergedVertices, StripFaces,
/// CornerFaces, Flips, SnappedVertices, FarEdgeFlips, FarEdgeSplits, RepairMoves,
/// RepairFlips, FeatureChains, FeatureVertices).
void add_stitch_counts(vtkFieldData* fd, const StitchResult& r);

/// The remeshed surface: its points and triangles, cell array SegmentId, the stitcher's counts
/// and the run's (RemeshSites, RemeshSegments, RemeshPinned, RemeshFullRuns, RemeshSeed,
/// ZeroAreaFlips, ZeroAreaRemoved, ZeroAreaNudged).
/// Level k of a semi-regular hierarchy with its point array ParentEdge (2 integer components:
/// the point ids of level k - 1 of the edge a point was inserted on, -1 -1 for inherited points).
vtkSmartPointer<vtkPolyData> hierarchy_level_to_polydata(const SemiRegularHierarchy& h, int k);
vtkSmartPointer<vtkPolyData> remesh_to_polydata(const RemeshResult& r);

/// One stage output of a remesh run kept with RemeshOptions::keep_stages.
struct StageOutput
{
  std::string name; ///< clean, curvature, segments, patches, submeshes
  vtkSmartPointer<vtkPolyData> data;
};

/// The stage outputs of `r` (keep_stages) as the stage filters give them, in stage order;
/// `input` (may be null) is the mesh before cleaning, whose point data the cleaned mesh keeps.
std::vector<StageOutput> stages_to_polydata(const RemeshResult& r, vtkPolyData* input);

} // namespace bridge
} // namespace srmesh
