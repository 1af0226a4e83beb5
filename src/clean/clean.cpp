// clean_mesh: the driver of the cleaning, one step per file (see clean_internal.h).
#include "clean/clean.h"

#include <cmath>

#include "clean/clean_internal.h"

#include <string>

namespace srmesh
{
namespace
{

using namespace clean_internal;

void check_options(const CleanOptions& o)
{
  if (!(o.weld_tolerance >= 0.0 && o.weld_tolerance <= 0.1))
  {
    throw InvalidParameter(
      "weld tolerance must be in [0, 0.1] (relative to the bounding-box diagonal), got " +
      std::to_string(o.weld_tolerance));
  }
  if (!(o.area_tolerance >= 0.0 && o.area_tolerance <= 1e-2))
  {
    throw InvalidParameter(
      "area tolerance must be in [0, 0.01] (relative to the squared longest edge), got " +
      std::to_string(o.area_tolerance));
  }
  if (o.min_component_faces < 1)
  {
    throw InvalidParameter(
      "minimum component size must be at least 1 triangle, got " +
      std::to_string(o.min_component_faces));
  }
}

// Which points some face uses; counts the others in r.unused_vertices_removed and returns the
// bounding-box diagonal of the used ones (the scale of the tolerances).
double mark_used_points(const TriMesh& in, std::vector<char>& used, CleanResult& r)
{
  const int nv = in.num_vertices();
  used.assign(nv, 0);
  for (const Face& f : in.faces)
  {
    for (int v : f)
    {
      used[v] = 1;
    }
  }
  std::vector<Vec3> used_points;
  for (int v = 0; v < nv; ++v)
  {
    if (used[v])
    {
      used_points.push_back(in.points[v]);
    }
  }
  r.unused_vertices_removed = nv - static_cast<int>(used_points.size());
  return bounding_box_diagonal(used_points);
}

// Throws when no face is left after removing the degenerate and duplicated ones.
void check_faces_left(const TriMesh& m, const CleanResult& r)
{
  if (m.faces.empty())
  {
    throw InvalidInput("nothing left after cleaning: all " + std::to_string(r.input_faces) +
      " triangles are degenerate or duplicated (" +
      std::to_string(r.repeated_index_faces_removed) + " with a repeated corner, " +
      std::to_string(r.zero_area_faces_removed) + " of zero area, " +
      std::to_string(r.duplicate_faces_removed) + " duplicated)");
  }
}

} // namespace

CleanResult clean_mesh(const TriMesh& in, const CleanOptions& options)
{
  check_options(options);
  validate_mesh(in);
  CleanResult r;
  r.input_vertices = in.num_vertices();
  r.input_faces = in.num_faces();
  const int nv = in.num_vertices();

  // 1. Unused points.
  std::vector<char> used;
  const double diag = mark_used_points(in, used, r);
  report_progress(options.progress, 0.05);

  // 2. Weld.
  const std::vector<int> rep = weld(in.points, used, options.weld_tolerance * diag);
  for (int v = 0; v < nv; ++v)
  {
    r.welded_vertices += used[v] && rep[v] != v;
  }
  report_progress(options.progress, 0.2);

  // 3. Degenerate triangles, 4. duplicated triangles, and the cracks removed slivers leave.
  std::vector<int> fmap;
  std::vector<int> sliver_vertex; // corners of the zero-area triangles removed
  // Zero area is relative to each triangle's own longest edge (degenerate.cpp); the crack
  // search window stays the old global one, sqrt(tolerance) * diag.
  TriMesh m = remove_degenerate_faces(in, rep, options.area_tolerance, fmap, sliver_vertex, r);
  remove_duplicate_faces(m, fmap, r);
  close_sliver_cracks(m, fmap, sliver_vertex, options.area_tolerance,
    std::sqrt(options.area_tolerance) * diag, r);
  check_faces_left(m, r);
  report_progress(options.progress, 0.35);

  // 5. Gluing: which face edges stay attached to each other.
  std::vector<int> mate = glue_face_edges(m, r);
  report_progress(options.progress, 0.5);

  // 6. Orientation by BFS over glued edges; inconsistent non-tree edges are cut.
  const std::vector<char> flip = orient_faces(m, options.orient, mate, r);
  report_progress(options.progress, 0.6);

  // 7. Vertex copies: one per fan of glued corners.
  FanMesh fans = split_into_fans(m, mate, flip, options.orient, r);
  report_progress(options.progress, 0.8);

  // 8. Components; small ones are dropped, the largest is always kept.
  if (fans.num_components < 0)
  {
    fans.num_components = glued_components(mate, m.num_faces(), fans.comp);
  }
  const std::vector<char> keep_comp =
    kept_components(fans.comp, fans.num_components, options.min_component_faces, r);

  // 9. Compact: vertices in index order (copies after the input's points).
  compact_output(fans, keep_comp, fans.comp, fmap, nv, r);
  report_progress(options.progress, 1.0);
  return r;
}

} // namespace srmesh
