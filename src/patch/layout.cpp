// The PatchLayout assembled from the builder's arrays (live corners, arcs and sides renumbered
// in patch order) and checked: the control mesh must be a manifold, oriented polygon mesh with
// the topology of the input.
#include "patch/patch_builder_internal.h"

#include <algorithm>
#include <string>

namespace srmesh
{
namespace patch_internal
{

// The layout of the live corners, arcs and sides; throws when a patch has fewer than three
// corners or visits one twice.
PatchLayout PatchBuilder::compact()
{
  PatchLayout layout;
  std::vector<int> corner_id(corners_.size(), -1);
  std::vector<int> arc_id(arcs_.size(), -1);
  for (int s = 0; s < num_segments_; ++s)
  {
    if (patches_[s].size() < 3)
    {
      throw ProcessingError("build_patches: patch " + std::to_string(s) + " has only " +
        std::to_string(patches_[s].size()) + " corners");
    }
    if (patch_has_corner_twice(s))
    {
      throw ProcessingError(
        "build_patches: patch " + std::to_string(s) + " visits a corner twice");
    }
  }
  for (int s = 0; s < num_segments_; ++s)
  {
    for (const SideB& side : patches_[s])
    {
      if (corner_id[side.c0] < 0)
      {
        corner_id[side.c0] = static_cast<int>(layout.corners.size());
        PatchCorner c;
        c.position = corners_[side.c0].position;
        c.kind = corners_[side.c0].kind;
        c.mesh_face = query().closest(c.position).face;
        layout.corners.push_back(c);
      }
      if (arc_id[side.arc] < 0)
      {
        arc_id[side.arc] = static_cast<int>(layout.arcs.size());
        layout.arcs.push_back({});
      }
    }
  }
  for (size_t a = 0; a < arcs_.size(); ++a)
  {
    if (arc_id[a] < 0)
    {
      continue;
    }
    const ArcB& src = arcs_[a];
    PatchArc& arc = layout.arcs[arc_id[a]];
    arc.corner0 = corner_id[src.c0];
    arc.corner1 = corner_id[src.c1];
    arc.left = src.left;
    arc.right = src.right;
    arc.polyline.push_back(corners_[src.c0].position);
    arc.polyline.insert(arc.polyline.end(), src.pts.begin(), src.pts.end());
    arc.polyline.push_back(corners_[src.c1].position);
  }
  layout.patches.resize(num_segments_);
  for (int s = 0; s < num_segments_; ++s)
  {
    Patch& p = layout.patches[s];
    p.segment = s;
    p.site_vertex = seg_.sites[s];
    p.center = mesh_.points[p.site_vertex];
    p.original_corners = original_corners_.empty() ? 0 : original_corners_[s];
    for (const SideB& side : patches_[s])
    {
      PatchSide ps;
      ps.corner0 = corner_id[side.c0];
      ps.corner1 = corner_id[side.c1];
      ps.arc = arc_id[side.arc];
      ps.reversed = side.reversed;
      const PatchArc& arc = layout.arcs[ps.arc];
      ps.neighbor = side.reversed ? arc.left : arc.right;
      p.sides.push_back(ps);
      layout.corners[ps.corner0].segments.push_back(s);
    }
  }
  for (PatchCorner& c : layout.corners)
  {
    std::sort(c.segments.begin(), c.segments.end());
  }
  return layout;
}

// The number of corners of every patch before the median rule (Patch::original_corners).
void PatchBuilder::record_original_corners()
{
  original_corners_.resize(num_segments_);
  for (int s = 0; s < num_segments_; ++s)
  {
    original_corners_[s] = static_cast<int>(patches_[s].size());
  }
}

void verify_layout(const Topology& it, const PatchLayout& layout)
{
  for (size_t s = 0; s < layout.patches.size(); ++s)
  {
    const Patch& p = layout.patches[s];
    const int n = static_cast<int>(p.sides.size());
    if (n < 3)
    {
      throw ProcessingError("layout: patch " + std::to_string(s) + " has fewer than 3 corners");
    }
    for (int i = 0; i < n; ++i)
    {
      if (p.sides[i].corner1 != p.sides[(i + 1) % n].corner0)
      {
        throw ProcessingError("layout: the sides of patch " + std::to_string(s) +
          " do not form a loop");
      }
      const PatchArc& arc = layout.arcs[p.sides[i].arc];
      const int a0 = p.sides[i].reversed ? arc.corner1 : arc.corner0;
      const int a1 = p.sides[i].reversed ? arc.corner0 : arc.corner1;
      if (a0 != p.sides[i].corner0 || a1 != p.sides[i].corner1)
      {
        throw ProcessingError("layout: side " + std::to_string(i) + " of patch " +
          std::to_string(s) + " does not match its arc");
      }
    }
  }
  const TriMesh cm = control_mesh(layout);
  const Topology ct(cm);
  if (!ct.is_manifold())
  {
    throw ProcessingError("layout: the control mesh is not manifold (" +
      std::to_string(ct.num_nonmanifold_edges()) + " non-manifold edges, " +
      std::to_string(ct.num_nonmanifold_vertices()) + " non-manifold vertices)");
  }
  if (!ct.is_consistently_oriented(cm))
  {
    throw ProcessingError("layout: the control mesh is not consistently oriented");
  }
  if (ct.euler_characteristic() != it.euler_characteristic())
  {
    throw ProcessingError("layout: the control mesh has Euler characteristic " +
      std::to_string(ct.euler_characteristic()) + ", the input " +
      std::to_string(it.euler_characteristic()));
  }
  if (ct.boundary_loops().size() != it.boundary_loops().size())
  {
    throw ProcessingError("layout: the control mesh has " +
      std::to_string(ct.boundary_loops().size()) + " boundary loops, the input " +
      std::to_string(it.boundary_loops().size()));
  }
  std::vector<int> comp;
  if (ct.face_components(comp) != it.face_components(comp))
  {
    throw ProcessingError("layout: the control mesh and the input have different numbers of "
                          "connected components");
  }
}

} // namespace patch_internal

TriMesh control_mesh(const PatchLayout& layout)
{
  TriMesh out;
  for (const Patch& p : layout.patches)
  {
    out.points.push_back(p.center);
  }
  for (const PatchCorner& c : layout.corners)
  {
    out.points.push_back(c.position);
  }
  for (size_t s = 0; s < layout.patches.size(); ++s)
  {
    const Patch& p = layout.patches[s];
    for (const PatchSide& side : p.sides)
    {
      out.faces.push_back({ layout.center_vertex(static_cast<int>(s)),
        layout.corner_vertex(side.corner0), layout.corner_vertex(side.corner1) });
    }
  }
  return out;
}

void verify_layout(const TriMesh& mesh, const PatchLayout& layout)
{
  patch_internal::verify_layout(Topology(mesh), layout);
}

} // namespace srmesh
