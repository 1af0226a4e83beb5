// Contours of the segments: each segment's boundary traced through the faces that carry its
// label and another one, cut at the corner clusters into arcs shared by the two segments they
// separate, and the patch's sides along them.
#include "patch/patch_builder_internal.h"

#include <algorithm>
#include <string>

namespace srmesh
{
namespace patch_internal
{

// The point where the contour crosses edge (x, y), x inside: balanced between the two
// geodesic distance fields when they are known, the midpoint otherwise; the real vertex for
// edges to a virtual vertex (the contour then follows the mesh boundary).
Vec3 PatchBuilder::crossing_point(int x, int y) const
{
  if (is_virtual(y))
  {
    return mesh_.points[x];
  }
  if (is_virtual(x))
  {
    return mesh_.points[y];
  }
  const Vec3& px = mesh_.points[x];
  const Vec3& py = mesh_.points[y];
  const double len = (py - px).norm();
  double t = 0.5;
  if (seg_.distance.size() == mesh_.points.size() && len > 0.0)
  {
    t = (seg_.distance[y] - seg_.distance[x] + len) / (2.0 * len);
    t = std::min(0.9, std::max(0.1, t));
  }
  return px + t * (py - px);
}

// Index k of the half-edge t[k] -> t[k+1] in face f that leaves segment s (t[k] in s).
int PatchBuilder::out_edge(int f, int s) const
{
  const Face& t = ext_.faces[f];
  for (int k = 0; k < 3; ++k)
  {
    if (labels_[t[k]] == s && labels_[t[(k + 1) % 3]] != s)
    {
      return k;
    }
  }
  return -1;
}

// Traces every segment's contour into arcs and sides, then the arcs' lengths and the corner ->
// arcs index.
void PatchBuilder::trace_contours()
{
  patches_.assign(num_segments_, {});
  const std::vector<std::vector<int>> mixed = mixed_faces();
  std::map<std::pair<int, int>, int> arc_by_last_edge; // (min,max) vertex pair -> arc
  for (int s = 0; s < num_segments_; ++s)
  {
    report_progress(options_.progress, 0.1 + 0.3 * s / std::max(1, num_segments_));
    const std::vector<Step> steps = walk_contour(s, mixed[s]);
    add_contour_arcs(s, contour_runs(s, steps), arc_by_last_edge);
  }
  for (ArcB& a : arcs_)
  {
    a.length = arc_length(a);
  }
  index_corner_arcs();
}

// Faces with corners in s and elsewhere, per segment.
std::vector<std::vector<int>> PatchBuilder::mixed_faces() const
{
  std::vector<std::vector<int>> mixed(num_segments_);
  for (int f = 0; f < ext_.num_faces(); ++f)
  {
    const Face& t = ext_.faces[f];
    const int l0 = labels_[t[0]], l1 = labels_[t[1]], l2 = labels_[t[2]];
    if (l0 == l1 && l1 == l2)
    {
      continue;
    }
    // Every distinct label once.
    for (int l : { l0, l1 == l0 ? -1 : l1, (l2 == l0 || l2 == l1) ? -1 : l2 })
    {
      if (l >= 0 && l < num_segments_)
      {
        mixed[l].push_back(f);
      }
    }
  }
  return mixed;
}

// The contour of segment s as the faces it crosses, one step per face of `mixed` (the faces of
// s with a corner elsewhere), each with the edge it enters by. Throws when the contour does not
// close or does not visit every mixed face (the segment is not a disk).
std::vector<PatchBuilder::Step> PatchBuilder::walk_contour(
  int s, const std::vector<int>& mixed) const
{
  if (mixed.empty())
  {
    throw ProcessingError("build_patches: segment " + std::to_string(s) +
      " has no boundary (a single segment covers a closed component)");
  }
  // Walk the contour: enter a face through its out half-edge, leave through the other
  // crossed edge, continue in the face across it.
  std::vector<Step> steps;
  int f = mixed[0];
  while (true)
  {
    const int k = out_edge(f, s);
    const Face& t = ext_.faces[f];
    steps.push_back({ f, t[k], t[(k + 1) % 3] });
    // The in half-edge: t[j] -> t[j+1] with t[j] outside, t[j+1] in s.
    int j = -1;
    for (int q = 0; q < 3; ++q)
    {
      if (labels_[t[q]] != s && labels_[t[(q + 1) % 3]] == s)
      {
        j = q;
      }
    }
    const int g = ext_topo_->opposite_face(f, j);
    if (g < 0)
    {
      throw ProcessingError("build_patches: open contour around segment " + std::to_string(s));
    }
    f = g;
    if (f == steps[0].face)
    {
      break;
    }
    if (steps.size() > mixed.size())
    {
      throw ProcessingError("build_patches: contour of segment " + std::to_string(s) +
        " does not close");
    }
  }
  if (steps.size() != mixed.size())
  {
    throw ProcessingError("build_patches: segment " + std::to_string(s) +
      " is not a disk (its boundary has more than one loop)");
  }
  return steps;
}

// The contour rotated to start at a corner cluster and cut into runs of steps in the same
// cluster (the corners); the steps between runs are the arcs. Throws when there is no corner.
PatchBuilder::ContourRuns PatchBuilder::contour_runs(int s, const std::vector<Step>& steps) const
{
  const int n = static_cast<int>(steps.size());
  int start = -1;
  for (int i = 0; i < n; ++i)
  {
    const int ci = cluster_[steps[i].face];
    const int cp = cluster_[steps[(i + n - 1) % n].face];
    if (ci >= 0 && ci != cp)
    {
      start = i;
      break;
    }
  }
  if (start < 0)
  {
    throw ProcessingError("build_patches: segment " + std::to_string(s) +
      " has a single neighbour and no corner");
  }
  ContourRuns runs;
  std::vector<Step>& seq = runs.seq;
  seq.assign(steps.begin() + start, steps.end());
  seq.insert(seq.end(), steps.begin(), steps.begin() + start);
  // Run boundaries.
  for (int i = 0; i < n;)
  {
    const int cl = cluster_[seq[i].face];
    if (cl < 0)
    {
      ++i;
      continue;
    }
    int e = i;
    while (e < n && cluster_[seq[e].face] == cl)
    {
      ++e;
    }
    runs.begin.push_back(i);
    runs.end.push_back(e);
    runs.cluster.push_back(cl);
    i = e;
  }
  return runs;
}

// One arc per gap between consecutive runs, from corner to corner, and the side of s along it.
// An arc to a segment with a larger label (or to the mesh boundary) is created here; the
// neighbour finds it by its own first edge, which is this arc's last edge, and runs it reversed.
void PatchBuilder::add_contour_arcs(
  int s, const ContourRuns& runs, std::map<std::pair<int, int>, int>& arc_by_last_edge)
{
  const std::vector<Step>& seq = runs.seq;
  const std::vector<int>& run_begin = runs.begin;
  const std::vector<int>& run_end = runs.end;
  const std::vector<int>& run_cluster = runs.cluster;
  const int n = static_cast<int>(seq.size());
  const int nr = static_cast<int>(run_begin.size());
  std::vector<SideB>& sides = patches_[s];
  for (int r = 0; r < nr; ++r)
  {
    const int c0 = corner_of_cluster(run_cluster[r]);
    const int c1 = corner_of_cluster(run_cluster[(r + 1) % nr]);
    const int b = run_end[r];
    const int e = (r + 1 < nr) ? run_begin[r + 1] : n; // steps b .. e-1 are type II
    ArcB arc;
    arc.c0 = c0;
    arc.c1 = c1;
    arc.left = s;
    const int nb = labels_[seq[b % n].y];
    arc.right = nb < num_segments_ ? nb : -1;
    // Points: the entry edges of steps b .. e (e taken cyclically: the first face of the
    // next run).
    std::vector<std::pair<int, int>> edges;
    for (int i = b; i <= e; ++i)
    {
      const Step& st = seq[i % n];
      edges.push_back({ st.x, st.y });
      arc.pts.push_back(crossing_point(st.x, st.y));
    }
    // Boundary arcs along a cap: the contour crosses every cap edge (x, virtual) once;
    // the points are the boundary vertices themselves (duplicates removed).
    if (arc.right < 0)
    {
      std::vector<Vec3> unique;
      for (const Vec3& p : arc.pts)
      {
        if (unique.empty() || (unique.back() - p).squaredNorm() > 0.0)
        {
          unique.push_back(p);
        }
      }
      arc.pts = unique;
    }
    const auto first_key = std::minmax(edges.front().first, edges.front().second);
    const auto last_key = std::minmax(edges.back().first, edges.back().second);
    if (nb > s && arc.right >= 0)
    {
      // Create; the neighbour finds it by its own first edge == our last edge.
      arcs_.push_back(arc);
      const int id = static_cast<int>(arcs_.size()) - 1;
      arc_by_last_edge[{ last_key.first, last_key.second }] = id;
      sides.push_back({ c0, c1, id, false });
    }
    else if (arc.right < 0)
    {
      arcs_.push_back(arc);
      sides.push_back({ c0, c1, static_cast<int>(arcs_.size()) - 1, false });
    }
    else
    {
      auto it = arc_by_last_edge.find({ first_key.first, first_key.second });
      if (it == arc_by_last_edge.end() || arcs_[it->second].left != nb ||
        arcs_[it->second].right != s || arcs_[it->second].c0 != c1 ||
        arcs_[it->second].c1 != c0)
      {
        throw ProcessingError("build_patches: the boundary between segments " +
          std::to_string(nb) + " and " + std::to_string(s) + " is not consistent");
      }
      sides.push_back({ c0, c1, it->second, true });
    }
  }
}

// For every corner, the arcs with an end at it (an arc with both ends there twice).
void PatchBuilder::index_corner_arcs()
{
  corner_arcs_.assign(corners_.size(), {});
  for (size_t a = 0; a < arcs_.size(); ++a)
  {
    corner_arcs_[arcs_[a].c0].push_back(static_cast<int>(a));
    corner_arcs_[arcs_[a].c1].push_back(static_cast<int>(a));
  }
}

// Length of the polyline corner c0, interior points, corner c1.
double PatchBuilder::arc_length(const ArcB& a) const
{
  double len = 0.0;
  Vec3 prev = corners_[a.c0].position;
  for (const Vec3& p : a.pts)
  {
    len += (p - prev).norm();
    prev = p;
  }
  return len + (corners_[a.c1].position - prev).norm();
}

} // namespace patch_internal
} // namespace srmesh
