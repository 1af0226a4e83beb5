#include "patch/patch_builder.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"

#include <algorithm>
#include <exception>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

namespace srmesh
{
namespace
{

// A segment's boundary as seen during construction (indices into the builder's arrays).
struct ArcB
{
  int c0 = -1, c1 = -1;
  int left = -1, right = -1; // right: a real segment, or -1 on the mesh boundary
  std::vector<Vec3> pts;     // interior points, c0 side first
  double length = 0.0;
  bool alive = true;
};

struct CornerB
{
  Vec3 position = Vec3::Zero();
  CornerKind kind = CornerKind::Junction;
  bool alive = true;
};

struct SideB
{
  int c0, c1, arc;
  bool reversed;
};

// The closest-point tree of the input, built on a second thread while the builder checks the
// segmentation and traces the contours; get() waits for it. The tree is the same whatever the
// timing, so the layout is too.
class AsyncClosestPointQuery
{
public:
  explicit AsyncClosestPointQuery(const TriMesh& mesh)
    : thread_([this, &mesh] {
      try
      {
        query_ = std::make_unique<ClosestPointQuery>(mesh);
      }
      catch (...)
      {
        error_ = std::current_exception();
      }
    })
  {
  }
  ~AsyncClosestPointQuery()
  {
    if (thread_.joinable())
    {
      thread_.join();
    }
  }
  AsyncClosestPointQuery(const AsyncClosestPointQuery&) = delete;
  AsyncClosestPointQuery& operator=(const AsyncClosestPointQuery&) = delete;

  const ClosestPointQuery& get()
  {
    if (thread_.joinable())
    {
      thread_.join();
    }
    if (error_)
    {
      std::rethrow_exception(error_);
    }
    return *query_;
  }

private:
  std::unique_ptr<ClosestPointQuery> query_;
  std::exception_ptr error_;
  std::thread thread_; // last: starts after the members it writes exist
};

void verify_layout(const Topology& topo, const PatchLayout& layout);

class PatchBuilder
{
public:
  PatchBuilder(const TriMesh& mesh, const Topology& topo, const Segmentation& seg,
    const PatchOptions& options, AsyncClosestPointQuery& query)
    : mesh_(mesh)
    , topo_(topo)
    , seg_(seg)
    , options_(options)
    , async_query_(query)
  {
  }

  PatchLayout run()
  {
    num_segments_ = static_cast<int>(seg_.sites.size());
    extend_mesh();
    report_progress(options_.progress, 0.1);
    trace_contours();
    for (int s = 0; s < num_segments_; ++s)
    {
      if (patch_has_corner_twice(s))
      {
        throw ProcessingError("build_patches: the boundary of segment " + std::to_string(s) +
          " meets the same corner twice (the segment touches a junction at two places)");
      }
    }
    report_progress(options_.progress, 0.4);
    merge_short_arcs();
    fix_multi_arcs();
    record_original_corners();
    apply_median_rule();
    fix_multi_arcs(); // safety net: the contractions are checked, the splits cannot make any
    report_progress(options_.progress, 0.8);
    PatchLayout layout = compact();
    verify_layout(topo_, layout);
    report_progress(options_.progress, 1.0);
    return layout;
  }

private:
  // The input closed by one virtual vertex per boundary loop (label num_segments_ + loop).
  void extend_mesh()
  {
    const Topology& topo = topo_;
    if (!topo.is_manifold())
    {
      throw InvalidInput("build_patches: the mesh is not manifold");
    }
    if (!topo.is_consistently_oriented(mesh_))
    {
      throw InvalidInput("build_patches: the mesh is not consistently oriented");
    }
    ext_ = mesh_;
    labels_ = seg_.label;
    num_real_vertices_ = mesh_.num_vertices();
    const auto loops = topo.boundary_loops();
    // Whether the face of boundary edge {a, b} runs it a -> b, to orient the caps.
    const auto used = [&](int a, int b) {
      const int e = topo.find_edge(a, b);
      if (e < 0 || topo.edge_face_count(e) != 1)
      {
        return false;
      }
      const Face& f = mesh_.faces[topo.edge_faces(e)[0]];
      for (int k = 0; k < 3; ++k)
      {
        if (f[k] == a && f[(k + 1) % 3] == b)
        {
          return true;
        }
      }
      return false;
    };
    for (size_t l = 0; l < loops.size(); ++l)
    {
      const auto& loop = loops[l];
      Vec3 c = Vec3::Zero();
      for (int v : loop)
      {
        c += mesh_.points[v];
      }
      c /= static_cast<double>(loop.size());
      const int vv = ext_.num_vertices();
      ext_.points.push_back(c);
      labels_.push_back(num_segments_ + static_cast<int>(l));
      for (size_t i = 0; i < loop.size(); ++i)
      {
        const int a = loop[i], b = loop[(i + 1) % loop.size()];
        // The face uses a -> b or b -> a; the cap runs the edge the other way.
        if (used(a, b))
        {
          ext_.faces.push_back({ b, a, vv });
        }
        else
        {
          ext_.faces.push_back({ a, b, vv });
        }
      }
    }
    if (loops.empty())
    {
      ext_topo_ = &topo_; // closed: the extended mesh is the input
    }
    else
    {
      ext_topo_owned_ = std::make_unique<Topology>(ext_);
      ext_topo_ = ext_topo_owned_.get();
    }
    if (!loops.empty() && (!ext_topo_->is_manifold() || !ext_topo_->is_consistently_oriented(ext_)))
    {
      throw ProcessingError("build_patches: the mesh boundary loops cannot be closed "
                            "(a boundary vertex is used by two loops)");
    }
    for (int v = 0; v < num_real_vertices_; ++v)
    {
      if (topo.is_used(v) && (labels_[v] < 0 || labels_[v] >= num_segments_))
      {
        throw InvalidInput("build_patches: vertex " + std::to_string(v) + " has no valid label");
      }
    }
    // Face types in the closed mesh and clusters of touching type III faces.
    const int nf = ext_.num_faces();
    type3_.assign(nf, 0);
    for (int f = 0; f < nf; ++f)
    {
      const Face& t = ext_.faces[f];
      const int a = labels_[t[0]], b = labels_[t[1]], c = labels_[t[2]];
      type3_[f] = (a != b && b != c && a != c) ? 1 : 0;
    }
    std::vector<int> parent(nf);
    std::iota(parent.begin(), parent.end(), 0);
    for (int f = 0; f < nf; ++f)
    {
      if (!type3_[f])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int g = ext_topo_->opposite_face(f, k);
        if (g >= 0 && type3_[g] && options_.cluster_corners)
        {
          parent[find_root(parent, f)] = find_root(parent, g);
        }
      }
    }
    cluster_.assign(nf, -1);
    std::map<int, int> cluster_id;
    for (int f = 0; f < nf; ++f)
    {
      if (type3_[f])
      {
        const int r = find_root(parent, f);
        auto it = cluster_id.find(r);
        if (it == cluster_id.end())
        {
          it = cluster_id.emplace(r, static_cast<int>(cluster_id.size())).first;
        }
        cluster_[f] = it->second;
      }
    }
    cluster_corner_.assign(cluster_id.size(), -1);
  }

  bool is_virtual(int v) const { return v >= num_real_vertices_; }

  // The point where the contour crosses edge (x, y), x inside: balanced between the two
  // geodesic distance fields when they are known, the midpoint otherwise; the real vertex for
  // edges to a virtual vertex (the contour then follows the mesh boundary).
  Vec3 crossing_point(int x, int y) const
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

  int corner_of_cluster(int cl)
  {
    if (cluster_corner_[cl] >= 0)
    {
      return cluster_corner_[cl];
    }
    // Position: for a cluster touching a cap, the middle of the real mesh-boundary edge whose
    // ends change label; otherwise the centroid of the cluster projected onto the surface.
    CornerB c;
    Vec3 sum = Vec3::Zero();
    int count = 0;
    bool boundary = false;
    for (int f : cluster_faces(cl))
    {
      const Face& t = ext_.faces[f];
      int vk = -1;
      for (int k = 0; k < 3; ++k)
      {
        if (is_virtual(t[k]))
        {
          vk = k;
        }
      }
      if (vk >= 0)
      {
        const int a = t[(vk + 1) % 3], b = t[(vk + 2) % 3];
        if (!boundary)
        {
          c.position = 0.5 * (mesh_.points[a] + mesh_.points[b]);
          boundary = true;
        }
      }
      else
      {
        sum += (mesh_.points[t[0]] + mesh_.points[t[1]] + mesh_.points[t[2]]) / 3.0;
        ++count;
      }
    }
    if (boundary)
    {
      c.kind = CornerKind::Boundary;
    }
    else
    {
      c.kind = CornerKind::Junction;
      c.position = query().closest(sum / static_cast<double>(count)).point;
    }
    corners_.push_back(c);
    cluster_corner_[cl] = static_cast<int>(corners_.size()) - 1;
    return cluster_corner_[cl];
  }

  const std::vector<int>& cluster_faces(int cl)
  {
    if (cluster_faces_.empty())
    {
      cluster_faces_.resize(cluster_corner_.size());
      for (int f = 0; f < ext_.num_faces(); ++f)
      {
        if (cluster_[f] >= 0)
        {
          cluster_faces_[cluster_[f]].push_back(f);
        }
      }
    }
    return cluster_faces_[cl];
  }

  struct Step
  {
    int face;
    int x, y; // entry edge, x inside
  };

  // Index k of the half-edge t[k] -> t[k+1] in face f that leaves segment s (t[k] in s).
  int out_edge(int f, int s) const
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

  void trace_contours()
  {
    patches_.assign(num_segments_, {});
    // Faces with corners in s and elsewhere, per segment.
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
    std::map<std::pair<int, int>, int> arc_by_last_edge; // (min,max) vertex pair -> arc
    std::vector<char> visited(ext_.num_faces(), 0);
    for (int s = 0; s < num_segments_; ++s)
    {
      report_progress(options_.progress, 0.1 + 0.3 * s / std::max(1, num_segments_));
      if (mixed[s].empty())
      {
        throw ProcessingError("build_patches: segment " + std::to_string(s) +
          " has no boundary (a single segment covers a closed component)");
      }
      // Walk the contour: enter a face through its out half-edge, leave through the other
      // crossed edge, continue in the face across it.
      std::vector<Step> steps;
      int f = mixed[s][0];
      while (true)
      {
        const int k = out_edge(f, s);
        const Face& t = ext_.faces[f];
        steps.push_back({ f, t[k], t[(k + 1) % 3] });
        visited[f] = 1;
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
        if (steps.size() > mixed[s].size())
        {
          throw ProcessingError("build_patches: contour of segment " + std::to_string(s) +
            " does not close");
        }
      }
      if (steps.size() != mixed[s].size())
      {
        throw ProcessingError("build_patches: segment " + std::to_string(s) +
          " is not a disk (its boundary has more than one loop)");
      }
      for (int g : mixed[s])
      {
        visited[g] = 0;
      }
      // Runs of steps in the same corner cluster.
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
      std::vector<Step> seq(steps.begin() + start, steps.end());
      seq.insert(seq.end(), steps.begin(), steps.begin() + start);
      // Run boundaries.
      std::vector<int> run_begin, run_end, run_cluster; // [begin, end)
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
        run_begin.push_back(i);
        run_end.push_back(e);
        run_cluster.push_back(cl);
        i = e;
      }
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
    for (ArcB& a : arcs_)
    {
      a.length = arc_length(a);
    }
    corner_arcs_.assign(corners_.size(), {});
    for (size_t a = 0; a < arcs_.size(); ++a)
    {
      corner_arcs_[arcs_[a].c0].push_back(static_cast<int>(a));
      corner_arcs_[arcs_[a].c1].push_back(static_cast<int>(a));
    }
  }

  double arc_length(const ArcB& a) const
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

  // Segments with a side starting at corner c. Every side runs along an arc between its two
  // corners, so only the patches of the arcs at c are looked at.
  std::set<int> corner_segments(int c) const
  {
    std::set<int> out;
    for (int a : corner_arcs_[c])
    {
      for (int s : { arcs_[a].left, arcs_[a].right })
      {
        if (s < 0 || out.count(s))
        {
          continue;
        }
        for (const SideB& side : patches_[s])
        {
          if (side.c0 == c)
          {
            out.insert(s);
            break;
          }
        }
      }
    }
    return out;
  }

  bool patch_has_corner_twice(int s) const
  {
    std::set<int> seen;
    for (const SideB& side : patches_[s])
    {
      if (!seen.insert(side.c0).second)
      {
        return true;
      }
    }
    return false;
  }

  // Whether contracting arc a keeps the layout valid.
  bool can_contract(int a) const
  {
    const ArcB& arc = arcs_[a];
    if (arc.c0 == arc.c1)
    {
      return false;
    }
    const CornerB& k0 = corners_[arc.c0];
    const CornerB& k1 = corners_[arc.c1];
    if (k0.kind == CornerKind::Boundary && k1.kind == CornerKind::Boundary)
    {
      return false;
    }
    std::set<int> s0 = corner_segments(arc.c0), s1 = corner_segments(arc.c1);
    std::set<int> common;
    std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(),
      std::inserter(common, common.begin()));
    std::set<int> expected = { arc.left };
    if (arc.right >= 0)
    {
      expected.insert(arc.right);
    }
    if (common != expected)
    {
      return false;
    }
    for (int s : expected)
    {
      if (patches_[s].size() < 4)
      {
        return false;
      }
    }
    // Another arc between the same two corners would become a loop, and a corner joined to both
    // would be joined twice to the merged corner (a multi-edge in the control mesh).
    std::set<int> n0, n1;
    for (int b : corner_arcs_[arc.c0])
    {
      if (b == a || !arcs_[b].alive)
      {
        continue;
      }
      const ArcB& o = arcs_[b];
      if ((o.c0 == arc.c0 && o.c1 == arc.c1) || (o.c0 == arc.c1 && o.c1 == arc.c0))
      {
        return false;
      }
      n0.insert(o.c0 == arc.c0 ? o.c1 : o.c0);
    }
    for (int b : corner_arcs_[arc.c1])
    {
      if (b == a || !arcs_[b].alive)
      {
        continue;
      }
      const ArcB& o = arcs_[b];
      if ((o.c0 == arc.c0 && o.c1 == arc.c1) || (o.c0 == arc.c1 && o.c1 == arc.c0))
      {
        return false;
      }
      n1.insert(o.c0 == arc.c1 ? o.c1 : o.c0);
    }
    for (int x : n0)
    {
      if (n1.count(x))
      {
        return false;
      }
    }
    return true;
  }

  // Contracts arc a: corner c1 merges into c0.
  bool try_contract(int a)
  {
    if (!arcs_[a].alive || !can_contract(a))
    {
      return false;
    }
    const ArcB& arc = arcs_[a];
    const CornerB k0 = corners_[arc.c0];
    const CornerB k1 = corners_[arc.c1];
    std::set<int> expected = { arc.left };
    if (arc.right >= 0)
    {
      expected.insert(arc.right);
    }
    const int keep = arc.c0, drop = arc.c1;
    // The patches with a side at the dropped corner (before the arc's sides go: a side ending
    // at it is followed by one starting at it).
    std::set<int> touched = corner_segments(drop);
    touched.insert(expected.begin(), expected.end());
    if (k1.kind == CornerKind::Boundary)
    {
      corners_[keep].position = k1.position;
      corners_[keep].kind = CornerKind::Boundary;
    }
    else if (k0.kind != CornerKind::Boundary)
    {
      corners_[keep].position = query().closest(0.5 * (k0.position + k1.position)).point;
    }
    corners_[drop].alive = false;
    arcs_[a].alive = false;
    for (int s : expected)
    {
      auto& sides = patches_[s];
      sides.erase(std::remove_if(sides.begin(), sides.end(),
                    [a](const SideB& side) { return side.arc == a; }),
        sides.end());
    }
    for (int s : touched)
    {
      for (SideB& side : patches_[s])
      {
        if (side.c0 == drop)
        {
          side.c0 = keep;
        }
        if (side.c1 == drop)
        {
          side.c1 = keep;
        }
      }
    }
    std::vector<int>& at_keep = corner_arcs_[keep];
    for (int b : corner_arcs_[drop])
    {
      ArcB& o = arcs_[b];
      if (o.c0 == drop)
      {
        o.c0 = keep;
      }
      if (o.c1 == drop)
      {
        o.c1 = keep;
      }
      at_keep.push_back(b);
    }
    corner_arcs_[drop].clear();
    return true;
  }

  void merge_short_arcs()
  {
    if (options_.merge_ratio <= 0.0 || arcs_.empty())
    {
      return;
    }
    std::vector<double> lengths;
    for (const ArcB& a : arcs_)
    {
      lengths.push_back(a.length);
    }
    std::vector<double> sorted = lengths;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double threshold = options_.merge_ratio * sorted[sorted.size() / 2];
    std::vector<int> order(arcs_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(
      order.begin(), order.end(), [&](int a, int b) { return lengths[a] < lengths[b]; });
    for (int a : order)
    {
      if (lengths[a] >= threshold)
      {
        break;
      }
      if (arcs_[a].alive)
      {
        try_contract(a);
      }
    }
  }

  // Splits arc a at interior point index m (0-based, in the arc's own direction) with a new
  // Median corner shared by both patches of the arc. Without interior points the corner goes to
  // the middle of the chord, projected onto the surface.
  int split_arc(int a, int m)
  {
    ArcB& arc = arcs_[a];
    CornerB c;
    c.kind = CornerKind::Median;
    ArcB second;
    second.left = arc.left;
    second.right = arc.right;
    if (arc.pts.empty())
    {
      c.position =
        query().closest(0.5 * (corners_[arc.c0].position + corners_[arc.c1].position)).point;
    }
    else
    {
      m = std::max(0, std::min(m, static_cast<int>(arc.pts.size()) - 1));
      c.position = arc.pts[m];
      second.pts.assign(arc.pts.begin() + m + 1, arc.pts.end());
      arc.pts.resize(m);
    }
    corners_.push_back(c);
    const int nc = static_cast<int>(corners_.size()) - 1;
    second.c0 = nc;
    second.c1 = arc.c1;
    const int old_c1 = arc.c1;
    arc.c1 = nc;
    arcs_.push_back(second);
    const int b = static_cast<int>(arcs_.size()) - 1;
    {
      // Arc a now ends at the new corner, the new arc b runs from it to a's old end.
      std::vector<int>& at_end = corner_arcs_[old_c1];
      const auto it = std::find(at_end.begin(), at_end.end(), a);
      if (it != at_end.end())
      {
        at_end.erase(it);
      }
      at_end.push_back(b);
      corner_arcs_.push_back({ a, b });
    }
    ArcB& first = arcs_[a];
    first.length = arc_length(first);
    arcs_[b].length = arc_length(arcs_[b]);
    for (int s : { first.left, first.right })
    {
      if (s < 0)
      {
        continue;
      }
      auto& sides = patches_[s];
      for (size_t i = 0; i < sides.size(); ++i)
      {
        if (sides[i].arc != a)
        {
          continue;
        }
        if (!sides[i].reversed)
        {
          const SideB s1 = { sides[i].c0, nc, a, false };
          const SideB s2 = { nc, sides[i].c1, b, false };
          sides[i] = s1;
          sides.insert(sides.begin() + i + 1, s2);
        }
        else
        {
          const SideB s1 = { sides[i].c0, nc, b, true };
          const SideB s2 = { nc, sides[i].c1, a, true };
          sides[i] = s1;
          sides.insert(sides.begin() + i + 1, s2);
        }
        break;
      }
    }
    return nc;
  }

  static int median_index(int k)
  {
    // Paper 3.1, 1-based: (k+1)/2 for odd k, k/2+1 for even k.
    return (k % 2 == 1) ? (k + 1) / 2 : k / 2 + 1;
  }

  // Splits side i of patch s by the median rule in the patch's running direction.
  void split_side(int s, int i)
  {
    const SideB side = patches_[s][i];
    const int k = static_cast<int>(arcs_[side.arc].pts.size());
    const int m1 = median_index(k) - 1; // 0-based in running order
    const int m = side.reversed ? k - 1 - m1 : m1;
    split_arc(side.arc, m);
  }

  void fix_multi_arcs()
  {
    for (int guard = 0; guard < 1000; ++guard)
    {
      bool changed = false;
      std::map<std::pair<int, int>, std::vector<int>> by_pair;
      for (size_t a = 0; a < arcs_.size(); ++a)
      {
        if (!arcs_[a].alive)
        {
          continue;
        }
        if (arcs_[a].c0 == arcs_[a].c1)
        {
          split_arc(static_cast<int>(a), static_cast<int>(arcs_[a].pts.size()) / 2);
          changed = true;
          break;
        }
        by_pair[std::minmax(arcs_[a].c0, arcs_[a].c1)].push_back(static_cast<int>(a));
      }
      if (!changed)
      {
        for (auto& kv : by_pair)
        {
          if (kv.second.size() > 1)
          {
            // Split the one with the most points.
            int best = kv.second[0];
            for (int a : kv.second)
            {
              if (arcs_[a].pts.size() > arcs_[best].pts.size())
              {
                best = a;
              }
            }
            split_arc(best, median_index(static_cast<int>(arcs_[best].pts.size())) - 1);
            changed = true;
            break;
          }
        }
      }
      if (!changed)
      {
        return;
      }
    }
  }

  int corners_of(int s) const { return static_cast<int>(patches_[s].size()); }

  // Splits, while one exists, the arc with the most points among those accepted by `want`.
  template <class Pred>
  void split_while(Pred want)
  {
    for (int guard = 0; guard < 100000; ++guard)
    {
      int best = -1;
      for (size_t a = 0; a < arcs_.size(); ++a)
      {
        if (arcs_[a].alive && want(arcs_[a]) &&
          (best < 0 || arcs_[a].pts.size() > arcs_[best].pts.size()))
        {
          best = static_cast<int>(a);
        }
      }
      if (best < 0)
      {
        return;
      }
      // Median index counted in the left patch's running direction (the arc's own).
      split_arc(best, median_index(static_cast<int>(arcs_[best].pts.size())) - 1);
    }
  }

  // Pairs the remaining defects (patches with too few or too many corners) through alternating
  // paths in the patch adjacency: a split gives both patches of an arc one corner more, a
  // contraction one less, so split, contract, split, ... from a deficient patch fixes it and the
  // patch where the path ends (deficient after a split, surplus after a contraction, or a mesh-
  // boundary arc), leaving the patches in between unchanged. Breadth-first, short paths only;
  // contractions only on arcs shorter than `contract_limit`.
  void augment_defects()
  {
    const int target = options_.target_corners;
    const double contract_limit = 0.75 * median_arc_length();
    for (int round = 0; round < 2; ++round)
    {
      for (int start = 0; start < num_segments_; ++start)
      {
        const int e0 = corners_of(start) - target;
        if (e0 == 0)
        {
          continue;
        }
        // BFS state: patch, and whether the next operation from it is a split.
        struct Node
        {
          int patch, parent, arc;
          bool split_next;
        };
        std::vector<Node> nodes = { { start, -1, -1, e0 < 0 } };
        std::vector<char> seen(num_segments_, 0);
        seen[start] = 1;
        int found = -1, found_boundary_arc = -1;
        for (size_t q = 0; q < nodes.size() && found < 0 && nodes.size() < 4000; ++q)
        {
          const Node cur = nodes[q];
          int depth = 0;
          for (int p = static_cast<int>(q); nodes[p].parent >= 0; p = nodes[p].parent)
          {
            ++depth;
          }
          if (depth >= 5)
          {
            continue;
          }
          for (const SideB& side : patches_[cur.patch])
          {
            const ArcB& arc = arcs_[side.arc];
            const int other = arc.left == cur.patch ? arc.right : arc.left;
            if (cur.split_next)
            {
              if (arc.pts.size() < 3)
              {
                continue;
              }
              if (other < 0)
              {
                found = static_cast<int>(q);
                found_boundary_arc = side.arc;
                break;
              }
              if (seen[other])
              {
                continue;
              }
              nodes.push_back({ other, static_cast<int>(q), side.arc, false });
              seen[other] = 1;
              if (corners_of(other) < target)
              {
                found = static_cast<int>(nodes.size()) - 1;
                break;
              }
            }
            else
            {
              if (other < 0 || seen[other] || arc.length >= contract_limit ||
                corners_of(cur.patch) <= 3 || corners_of(other) <= 3 ||
                !can_contract(side.arc))
              {
                continue;
              }
              nodes.push_back({ other, static_cast<int>(q), side.arc, true });
              seen[other] = 1;
              if (corners_of(other) > target)
              {
                found = static_cast<int>(nodes.size()) - 1;
                break;
              }
            }
          }
        }
        if (found < 0)
        {
          continue;
        }
        // Apply the path from the start.
        std::vector<std::pair<int, bool>> ops; // arc, split?
        if (found_boundary_arc >= 0)
        {
          ops.push_back({ found_boundary_arc, true });
        }
        for (int p = found; nodes[p].parent >= 0; p = nodes[p].parent)
        {
          ops.push_back({ nodes[p].arc, !nodes[p].split_next });
        }
        std::reverse(ops.begin(), ops.end());
        if (found_boundary_arc >= 0)
        {
          // the boundary split is the last operation
          std::rotate(ops.begin(), ops.begin() + 1, ops.end());
        }
        for (const auto& op : ops)
        {
          if (op.second)
          {
            split_arc(op.first, median_index(static_cast<int>(arcs_[op.first].pts.size())) - 1);
          }
          else if (!try_contract(op.first))
          {
            break;
          }
        }
      }
    }
  }

  double median_arc_length() const
  {
    std::vector<double> lengths;
    for (const ArcB& a : arcs_)
    {
      if (a.alive)
      {
        lengths.push_back(a.length);
      }
    }
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    return lengths[lengths.size() / 2];
  }

  // The paper's median rule (3.1), with the added corner shared by both patches of the arc.
  // Deficits are paired first (an arc whose two patches both lack corners, or a mesh-boundary
  // arc), largest gap first; patches with too many corners lose their shortest arc when the
  // neighbour has too many as well; what is left gets the paper's plain rule.
  void apply_median_rule()
  {
    const int target = options_.target_corners;
    if (options_.prefer_deficient_neighbors)
    {
      split_while([&](const ArcB& a) {
        return corners_of(a.left) < target && (a.right < 0 || corners_of(a.right) < target);
      });
      // Contract short arcs between two patches with surplus corners.
      std::vector<double> lengths;
      for (const ArcB& a : arcs_)
      {
        if (a.alive)
        {
          lengths.push_back(a.length);
        }
      }
      std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
      const double limit = 0.75 * lengths[lengths.size() / 2];
      std::vector<int> order;
      for (size_t a = 0; a < arcs_.size(); ++a)
      {
        order.push_back(static_cast<int>(a));
      }
      std::stable_sort(order.begin(), order.end(),
        [&](int a, int b) { return arcs_[a].length < arcs_[b].length; });
      for (int a : order)
      {
        const ArcB& arc = arcs_[a];
        if (arc.alive && arc.right >= 0 && arc.length < limit && corners_of(arc.left) > target &&
          corners_of(arc.right) > target)
        {
          try_contract(a);
        }
      }
    }
    if (options_.prefer_deficient_neighbors)
    {
      augment_defects();
    }
    for (int s = 0; s < num_segments_; ++s)
    {
      while (corners_of(s) < target)
      {
        const auto& sides = patches_[s];
        int best = -1;
        size_t best_k = 0;
        for (size_t i = 0; i < sides.size(); ++i)
        {
          const size_t k = arcs_[sides[i].arc].pts.size();
          if (best < 0 || k > best_k)
          {
            best_k = k;
            best = static_cast<int>(i);
          }
        }
        split_side(s, best);
      }
    }
  }

  PatchLayout compact()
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

public:
  void record_original_corners()
  {
    original_corners_.resize(num_segments_);
    for (int s = 0; s < num_segments_; ++s)
    {
      original_corners_[s] = static_cast<int>(patches_[s].size());
    }
  }

private:
  const ClosestPointQuery& query() { return async_query_.get(); }

  const TriMesh& mesh_;
  const Topology& topo_;
  const Segmentation& seg_;
  PatchOptions options_;
  AsyncClosestPointQuery& async_query_;
  int num_segments_ = 0;
  int num_real_vertices_ = 0;
  TriMesh ext_;
  std::vector<int> labels_;
  const Topology* ext_topo_ = nullptr;
  std::unique_ptr<Topology> ext_topo_owned_;
  std::vector<char> type3_;
  std::vector<int> cluster_;
  std::vector<int> cluster_corner_;
  std::vector<std::vector<int>> cluster_faces_;
  std::vector<CornerB> corners_;
  std::vector<ArcB> arcs_;
  std::vector<std::vector<int>> corner_arcs_; // arcs with an end at each corner (with repeats)
  std::vector<std::vector<SideB>> patches_;
  std::vector<int> original_corners_;
};

} // namespace

PatchLayout build_patches(const TriMesh& mesh, const Segmentation& seg, const PatchOptions& options)
{
  validate_mesh(mesh);
  if (options.target_corners < 3 || options.target_corners > 12)
  {
    throw InvalidParameter("build_patches: target_corners must be in [3, 12]");
  }
  if (!(options.merge_ratio >= 0.0 && options.merge_ratio < 1.0))
  {
    throw InvalidParameter("build_patches: merge_ratio must be in [0, 1)");
  }
  if (seg.label.size() != mesh.points.size())
  {
    throw InvalidInput("build_patches: the segmentation has " +
      std::to_string(seg.label.size()) + " labels for " + std::to_string(mesh.points.size()) +
      " vertices");
  }
  if (seg.sites.size() < 2)
  {
    throw InvalidInput("build_patches: at least two segments are needed");
  }
  for (size_t s = 0; s < seg.sites.size(); ++s)
  {
    const int v = seg.sites[s];
    if (v < 0 || v >= mesh.num_vertices() || seg.label[v] != static_cast<int>(s))
    {
      throw InvalidInput("build_patches: site " + std::to_string(s) + " is not in its segment");
    }
  }
  AsyncClosestPointQuery query(mesh);
  const Topology topo(mesh);
  // The Segmentation invariant: every segment's vertex-induced subcomplex is a disk.
  {
    const int ns = static_cast<int>(seg.sites.size());
    std::vector<int> chi(ns, 0);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (topo.is_used(v))
      {
        const int l = seg.label[v];
        if (l < 0 || l >= ns)
        {
          throw InvalidInput("build_patches: vertex " + std::to_string(v) + " has no valid label");
        }
        ++chi[l];
      }
    }
    for (int e = 0; e < topo.num_edges(); ++e)
    {
      const auto& ev = topo.edge_vertices(e);
      if (seg.label[ev[0]] == seg.label[ev[1]])
      {
        --chi[seg.label[ev[0]]];
      }
    }
    for (const Face& f : mesh.faces)
    {
      if (seg.label[f[0]] == seg.label[f[1]] && seg.label[f[1]] == seg.label[f[2]])
      {
        ++chi[seg.label[f[0]]];
      }
    }
    for (int s = 0; s < ns; ++s)
    {
      if (chi[s] != 1)
      {
        throw InvalidInput("build_patches: segment " + std::to_string(s) +
          " is not a disk (V - E + F = " + std::to_string(chi[s]) + ")");
      }
    }
  }
  PatchBuilder builder(mesh, topo, seg, options, query);
  return builder.run();
}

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
  verify_layout(Topology(mesh), layout);
}

namespace
{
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

} // namespace

} // namespace srmesh
