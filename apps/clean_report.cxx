#include "clean_report.h"

#include "vtkSRClean.h"

#include "clean/clean.h"

#include <vtkPolyData.h>

#include <ostream>

namespace srmesh
{
namespace cli
{

void print_clean_report(const CleanResult& c, int min_component_faces, std::ostream& os)
{
  bool any = false;
  auto line = [&](int n, const std::string& text) {
    if (n > 0)
    {
      os << "clean: " << text << "\n";
      any = true;
    }
  };
  auto s = [](int n) { return std::to_string(n); };
  line(c.unused_vertices_removed,
    "removed " + s(c.unused_vertices_removed) + " unused vertices");
  line(c.welded_vertices,
    "welded " + s(c.welded_vertices) + " vertices");
  const int degenerate = c.repeated_index_faces_removed + c.zero_area_faces_removed;
  line(degenerate,
    "removed " + s(degenerate) + " degenerate triangles (" +
      s(c.repeated_index_faces_removed) + " with a repeated corner, " +
      s(c.zero_area_faces_removed) + " of zero area)");
  line(c.crack_edges_split,
    "split " + s(c.crack_edges_split) +
      " edges to close the cracks left by zero-area triangles");
  line(c.duplicate_faces_removed,
    "removed " + s(c.duplicate_faces_removed) + " duplicated triangles");
  line(c.nonmanifold_edges + c.nonmanifold_vertices,
    "split " + s(c.nonmanifold_edges) + " non-manifold edges and " +
      s(c.nonmanifold_vertices) + " non-manifold vertices (" +
      s(c.vertices_added_by_splitting) + " vertex copies added)");
  line(c.edges_cut_for_orientation,
    "cut " + s(c.edges_cut_for_orientation) +
      " edges that could not be oriented consistently");
  line(c.flipped_faces,
    "flipped " + s(c.flipped_faces) + " triangles to orient their components");
  if (c.small_components_removed > 0)
  {
    os << "clean: warning: dropped " << c.small_components_removed
       << " components with fewer than " << min_component_faces << " triangles ("
       << c.small_component_faces_removed << " triangles)\n";
    any = true;
  }
  if (!any)
  {
    os << "clean: nothing to fix\n";
  }
  const int n = c.num_components();
  if (n > 1)
  {
    os << "clean: " << n << " components (triangles:";
    for (int k = 0; k < n && k < 10; ++k)
    {
      os << " " << c.component_sizes[k];
    }
    os << (n > 10 ? " ...)" : ")") << "\n";
  }
  os << "clean: " << c.input_vertices << " points, " << c.input_faces << " triangles in; "
     << c.mesh.num_vertices() << " points, " << c.mesh.num_faces() << " triangles out\n";
}

void print_clean_report(vtkSRClean* filter, std::ostream& os)
{
  CleanResult c;
  c.unused_vertices_removed = filter->GetNumberOfUnusedVertices();
  c.welded_vertices = filter->GetNumberOfWeldedVertices();
  c.repeated_index_faces_removed = filter->GetNumberOfRepeatedIndexFaces();
  c.zero_area_faces_removed = filter->GetNumberOfZeroAreaFaces();
  c.crack_edges_split = filter->GetNumberOfCrackEdgesSplit();
  c.duplicate_faces_removed = filter->GetNumberOfDuplicateFaces();
  c.nonmanifold_edges = filter->GetNumberOfNonManifoldEdges();
  c.nonmanifold_vertices = filter->GetNumberOfNonManifoldVertices();
  c.vertices_added_by_splitting = filter->GetNumberOfSplitVertices();
  c.edges_cut_for_orientation = filter->GetNumberOfOrientationCuts();
  c.flipped_faces = filter->GetNumberOfFlippedFaces();
  c.small_components_removed = filter->GetNumberOfSmallComponentsRemoved();
  c.small_component_faces_removed = filter->GetNumberOfSmallComponentFacesRemoved();
  for (int k = 0; k < filter->GetNumberOfComponents(); ++k)
  {
    c.component_sizes.push_back(filter->GetComponentSize(k));
  }
  c.input_vertices = filter->GetNumberOfInputPoints();
  c.input_faces = filter->GetNumberOfInputTriangles();
  vtkPolyData* out = filter->GetOutput();
  c.mesh.points.resize(out->GetNumberOfPoints());
  c.mesh.faces.resize(out->GetNumberOfPolys());
  print_clean_report(c, filter->GetMinimumComponentFaces(), os);
}

} // namespace cli
} // namespace srmesh
