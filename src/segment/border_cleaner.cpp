// Segment borders cleaned by single-vertex relabellings that provably keep every segment's
// connectivity and Euler characteristic (SegmentationOptions::clean_borders).
#include "segment/segmentation_internal.h"

#include <algorithm>
#include <limits>

namespace srmesh
{
namespace segmentation_internal
{
namespace
{

/// Local border clean-up by safe single-vertex relabellings. A vertex is *defective* when the
/// faces of its own segment around it do not form exactly one fan (none: it dangles off the
/// segment; two or more: the segment is pinched there) or when an edge of it inside its segment
/// lies on no face of the segment (a bridge between two parts of the segment). Moving a vertex
/// v from segment s to t keeps both subcomplexes connected with unchanged V - E + F when, in
/// v's (manifold) one-ring, the s-neighbours form exactly one arc and the t-neighbours form
/// exactly one arc: removing v
/// from s changes V - E + F by -1 + n_s - f_s = -1 + arcs_s and adding it to t by
/// 1 - n_t + f_t = 1 - arcs_t (n = neighbours, f = faces whose two other corners carry the
/// label), and the arc keeps s's neighbours of v connected. Moves of a defective vertex, or of a
/// neighbour into the defective vertex's segment, are made when they lower the number of
/// defective vertices around them; so the invariant is kept exactly and the loop terminates.
class BorderCleaner
{
public:
  BorderCleaner(const TriMesh& mesh, const Topology& topo, const std::vector<int>& sites,
    std::vector<int>& label, std::vector<double>& distance)
    : mesh_(mesh)
    , topo_(topo)
    , label_(label)
    , distance_(distance)
    , is_site_(mesh.num_vertices(), 0)
    , simple_(mesh.num_vertices(), 0)
  {
    for (int v : sites)
    {
      is_site_[v] = 1;
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      const int nf = topo.vertex_face_count(v);
      const int nv = topo.valence(v);
      bool ok = nf > 0 && (nv == nf || nv == nf + 1);
      for (const int* u = topo.neighbors_begin(v); ok && u != topo.neighbors_end(v); ++u)
      {
        const int e = topo.find_edge(v, *u);
        ok = e >= 0 && topo.edge_face_count(e) <= 2;
      }
      simple_[v] = ok ? 1 : 0;
    }
  }

  int run(int passes)
  {
    int moved_total = 0;
    for (int pass = 0; pass < passes; ++pass)
    {
      int moved = 0;
      for (int v = 0; v < mesh_.num_vertices(); ++v)
      {
        if (label_[v] < 0 || !defective(v))
        {
          continue;
        }
        if (try_move_away(v) || try_pull_neighbour(v))
        {
          ++moved;
        }
      }
      moved_total += moved;
      if (moved == 0)
      {
        break;
      }
    }
    return moved_total;
  }

private:
  /// Number of fans of faces of v's own segment around v (a full ring counts as one).
  int fans(int v) const
  {
    const int s = label_[v];
    int faces = 0, shared = 0;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      faces += own_face(*f, s) ? 1 : 0;
    }
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      const int e = topo_.find_edge(v, *u);
      if (topo_.edge_face_count(e) != 2)
      {
        continue;
      }
      const int* ef = topo_.edge_faces_begin(e);
      shared += (own_face(ef[0], s) && own_face(ef[1], s)) ? 1 : 0;
    }
    const int runs = faces - shared;
    return (runs == 0 && faces > 0) ? 1 : runs;
  }
  bool own_face(int f, int s) const
  {
    const Face& t = mesh_.faces[f];
    return label_[t[0]] == s && label_[t[1]] == s && label_[t[2]] == s;
  }
  /// An edge of v inside its segment that lies on no face of the segment (a bridge).
  bool bare_edge(int v) const
  {
    const int s = label_[v];
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != s)
      {
        continue;
      }
      bool on_face = false;
      const int e = topo_.find_edge(v, *u);
      for (const int* f = topo_.edge_faces_begin(e); f != topo_.edge_faces_end(e); ++f)
      {
        on_face = on_face || own_face(*f, s);
      }
      if (!on_face)
      {
        return true;
      }
    }
    return false;
  }
  /// A simple vertex whose neighbours all share its label has one fan and no bare edge.
  bool inside(int v) const
  {
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != label_[v])
      {
        return false;
      }
    }
    return true;
  }
  bool defective(int v) const
  {
    return simple_[v] && !inside(v) && (fans(v) != 1 || bare_edge(v));
  }
  /// Arcs of label x among v's neighbours (0 for none and for a full ring).
  int arcs(int v, int x) const
  {
    int n = 0, f = 0;
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      n += label_[*u] == x ? 1 : 0;
    }
    for (const int* fi = topo_.vertex_faces_begin(v); fi != topo_.vertex_faces_end(v); ++fi)
    {
      const Face& t = mesh_.faces[*fi];
      int c = 0;
      for (int w : t)
      {
        c += (w != v && label_[w] == x) ? 1 : 0;
      }
      f += c == 2 ? 1 : 0;
    }
    return n - f;
  }
  bool safe(int v, int t) const
  {
    return simple_[v] && !is_site_[v] && t >= 0 && t != label_[v] && arcs(v, label_[v]) == 1 &&
      arcs(v, t) == 1;
  }
  int defects_around(int v) const
  {
    int d = defective(v) ? 1 : 0;
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      d += (label_[*u] >= 0 && defective(*u)) ? 1 : 0;
    }
    return d;
  }
  /// Applies v -> t if it lowers the defects around v; returns whether it did.
  bool attempt(int v, int t)
  {
    if (!safe(v, t))
    {
      return false;
    }
    const int before = defects_around(v);
    const int old = label_[v];
    label_[v] = t;
    if (defects_around(v) < before)
    {
      double d = std::numeric_limits<double>::infinity();
      for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
      {
        if (label_[*u] == t)
        {
          d = std::min(d, distance_[*u] + (mesh_.points[*u] - mesh_.points[v]).norm());
        }
      }
      distance_[v] = d;
      return true;
    }
    label_[v] = old;
    return false;
  }
  bool try_move_away(int v)
  {
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != label_[v] && attempt(v, label_[*u]))
      {
        return true;
      }
    }
    return false;
  }
  bool try_pull_neighbour(int v)
  {
    for (const int* u = topo_.neighbors_begin(v); u != topo_.neighbors_end(v); ++u)
    {
      if (label_[*u] != label_[v] && attempt(*u, label_[v]))
      {
        return true;
      }
    }
    return false;
  }

  const TriMesh& mesh_;
  const Topology& topo_;
  std::vector<int>& label_;
  std::vector<double>& distance_;
  std::vector<char> is_site_;
  std::vector<char> simple_;
};

} // namespace

int clean_segment_borders(const TriMesh& mesh, const Topology& topo,
  const std::vector<int>& sites, std::vector<int>& label, std::vector<double>& distance,
  int passes)
{
  return BorderCleaner(mesh, topo, sites, label, distance).run(passes);
}

} // namespace segmentation_internal
} // namespace srmesh
