#include "clean_report.h"

#include "vtkSRClean.h"

#include <vtkPolyData.h>

#include <ostream>

namespace srmesh
{
namespace cli
{

void print_clean_report(vtkSRClean* c, std::ostream& os)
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
  line(c->GetNumberOfUnusedVertices(),
    "removed " + s(c->GetNumberOfUnusedVertices()) + " unused vertices");
  line(c->GetNumberOfWeldedVertices(),
    "welded " + s(c->GetNumberOfWeldedVertices()) + " vertices");
  const int degenerate = c->GetNumberOfRepeatedIndexFaces() + c->GetNumberOfZeroAreaFaces();
  line(degenerate,
    "removed " + s(degenerate) + " degenerate triangles (" +
      s(c->GetNumberOfRepeatedIndexFaces()) + " with a repeated corner, " +
      s(c->GetNumberOfZeroAreaFaces()) + " of zero area)");
  line(c->GetNumberOfCrackEdgesSplit(),
    "split " + s(c->GetNumberOfCrackEdgesSplit()) +
      " edges to close the cracks left by zero-area triangles");
  line(c->GetNumberOfDuplicateFaces(),
    "removed " + s(c->GetNumberOfDuplicateFaces()) + " duplicated triangles");
  line(c->GetNumberOfNonManifoldEdges() + c->GetNumberOfNonManifoldVertices(),
    "split " + s(c->GetNumberOfNonManifoldEdges()) + " non-manifold edges and " +
      s(c->GetNumberOfNonManifoldVertices()) + " non-manifold vertices (" +
      s(c->GetNumberOfSplitVertices()) + " vertex copies added)");
  line(c->GetNumberOfOrientationCuts(),
    "cut " + s(c->GetNumberOfOrientationCuts()) +
      " edges that could not be oriented consistently");
  line(c->GetNumberOfFlippedFaces(),
    "flipped " + s(c->GetNumberOfFlippedFaces()) + " triangles to orient their components");
  if (c->GetNumberOfSmallComponentsRemoved() > 0)
  {
    os << "clean: warning: dropped " << c->GetNumberOfSmallComponentsRemoved()
       << " components with fewer than " << c->GetMinimumComponentFaces() << " triangles ("
       << c->GetNumberOfSmallComponentFacesRemoved() << " triangles)\n";
    any = true;
  }
  if (!any)
  {
    os << "clean: nothing to fix\n";
  }
  const int n = c->GetNumberOfComponents();
  if (n > 1)
  {
    os << "clean: " << n << " components (triangles:";
    for (int k = 0; k < n && k < 10; ++k)
    {
      os << " " << c->GetComponentSize(k);
    }
    os << (n > 10 ? " ...)" : ")") << "\n";
  }
  vtkPolyData* out = c->GetOutput();
  os << "clean: " << c->GetNumberOfInputPoints() << " points, " << c->GetNumberOfInputTriangles()
     << " triangles in; " << out->GetNumberOfPoints() << " points, " << out->GetNumberOfPolys()
     << " triangles out\n";
}

} // namespace cli
} // namespace srmesh
