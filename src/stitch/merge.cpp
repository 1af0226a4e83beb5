#include "stitch/merge.h"

#include <algorithm>
#include <map>

namespace srmesh
{

std::vector<Face> qr_strip(const std::vector<int>& a, const std::vector<int>& b)
{
  if (a.size() < 2 && b.size() < 2)
  {
    return {};
  }
  if (a.empty() || b.empty())
  {
    throw InvalidParameter("a strip needs two non-empty polylines");
  }
  const bool a_long = a.size() >= b.size();
  const std::vector<int>& lng = a_long ? a : b;
  const std::vector<int>& sht = a_long ? b : a;
  const int L1 = static_cast<int>(lng.size()), L2 = static_cast<int>(sht.size());
  const int Q = L1 / L2; // eq. 9
  const int R = L1 % L2; // eq. 10
  const int n_long_edges = L1 - 1;
  const int n_short_edges = L2 - 1;
  // Edges of the long side headed by each vertex of the short side: Q each ("direct" faces),
  // the last one takes the R - 1 left over ("remained" faces); with R == 0 it takes Q - 1.
  std::vector<int> count(L2, Q);
  count[L2 - 1] += R - 1;
  std::vector<Face> faces;
  faces.reserve(n_long_edges + n_short_edges);
  int i = 0;
  for (int j = 0; j < L2; ++j)
  {
    for (int t = 0; t < count[j] && i < n_long_edges; ++t, ++i)
    {
      faces.push_back({ lng[i + 1], lng[i], sht[j] }); // direct / remained face
    }
    if (j < n_short_edges)
    {
      faces.push_back({ sht[j], sht[j + 1], lng[i] }); // between face
    }
  }
  for (; i < n_long_edges; ++i)
  {
    faces.push_back({ lng[i + 1], lng[i], sht[L2 - 1] });
  }
  if (!a_long)
  {
    // The faces above use the long side's edges backwards; here that is b, but the contract
    // is that a's edges are used backwards: flip every face.
    for (Face& f : faces)
    {
      std::swap(f[1], f[2]);
    }
  }
  return faces;
}

namespace
{

// The merged mesh under construction: every vertex the sum and count of the submesh vertices
// merged into it.
struct Assembly
{
  std::vector<Vec3> sum;
  std::vector<int> count;
  std::vector<Face> faces;
  std::vector<int> face_segment;
  std::vector<BaseCoordinate> base;
  bool base_agrees = true;
  int add_vertex()
  {
    sum.emplace_back(Vec3::Zero());
    count.push_back(0);
    base.emplace_back();
    return static_cast<int>(sum.size()) - 1;
  }
};

// Vertices of submesh `sub` along arc `arc` ordered from the arc's corner0 to corner1.
std::vector<int> arc_vertices(const Submesh& sub, const PatchArc& arc, int arc_id, int levels_n)
{
  std::vector<int> seq(levels_n + 1, -1);
  for (int v = 0; v < sub.mesh.num_vertices(); ++v)
  {
    if (sub.corner[v] == arc.corner0)
    {
      seq[0] = v;
    }
    else if (sub.corner[v] == arc.corner1)
    {
      seq[levels_n] = v;
    }
    else if (sub.arc[v] == arc_id && sub.arc_param[v] > 0 && sub.arc_param[v] < levels_n)
    {
      seq[sub.arc_param[v]] = v;
    }
  }
  return seq;
}

// The edge {u, v} as the faces use it (u -> v or v -> u).
std::pair<int, int> directed_edge(const std::vector<Face>& faces, int u, int v)
{
  for (const Face& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (f[k] == u && f[(k + 1) % 3] == v)
      {
        return { u, v };
      }
      if (f[k] == v && f[(k + 1) % 3] == u)
      {
        return { v, u };
      }
    }
  }
  throw ProcessingError("strip does not reach its corner");
}

void check_submesh(const Submesh& s)
{
  const std::size_t n = s.mesh.points.size();
  if (s.corner.size() != n || s.arc.size() != n || s.arc_param.size() != n ||
    (!s.base.empty() && s.base.size() != n))
  {
    throw ProcessingError("submesh of segment " + std::to_string(s.segment) +
      " has per-vertex tags of the wrong size");
  }
}

// Shared arcs: the vertices of both sides (same arc, same parameter) and the corners become one
// vertex each.
void merge_mid_curve(Assembly& as, const PatchLayout& layout, const std::vector<Submesh>& submeshes,
  MergeResult& r)
{
  const int n_arcs = static_cast<int>(layout.arcs.size());
  std::vector<int> corner_gid(layout.corners.size(), -1);
  std::map<std::pair<int, int>, int> arc_gid;
  for (const Submesh& s : submeshes)
  {
    std::vector<int> gid(s.mesh.points.size());
    for (std::size_t v = 0; v < gid.size(); ++v)
    {
      int g;
      if (s.corner[v] >= 0)
      {
        if (s.corner[v] >= static_cast<int>(corner_gid.size()))
        {
          throw ProcessingError("submesh refers to corner " + std::to_string(s.corner[v]) +
            " the layout does not have");
        }
        int& slot = corner_gid[s.corner[v]];
        if (slot < 0)
        {
          slot = as.add_vertex();
        }
        g = slot;
      }
      else if (s.arc[v] >= 0)
      {
        auto it = arc_gid.emplace(std::make_pair(s.arc[v], s.arc_param[v]), -1).first;
        if (it->second < 0)
        {
          it->second = as.add_vertex();
        }
        g = it->second;
      }
      else
      {
        g = as.add_vertex();
      }
      gid[v] = g;
      if (!s.base.empty())
      {
        as.base_agrees = as.base_agrees && (as.count[g] == 0 || as.base[g] == s.base[v]);
        as.base[g] = s.base[v];
      }
      as.sum[g] += s.mesh.points[v];
      as.count[g] += 1;
    }
    for (const Face& f : s.mesh.faces)
    {
      as.faces.push_back({ gid[f[0]], gid[f[1]], gid[f[2]] });
      as.face_segment.push_back(s.segment);
    }
  }
  // Every interior arc vertex must come from exactly the two patches of the arc.
  for (const auto& kv : arc_gid)
  {
    if (kv.first.first < 0 || kv.first.first >= n_arcs)
    {
      throw ProcessingError("submesh refers to an arc the layout does not have");
    }
    const PatchArc& arc = layout.arcs[kv.first.first];
    const int expected = arc.right >= 0 ? 2 : 1;
    if (as.count[kv.second] != expected)
    {
      throw ProcessingError("the submeshes of segments " + std::to_string(arc.left) + " and " +
        std::to_string(arc.right) + " do not match along their shared side");
    }
    ++r.merged_vertices;
  }
  for (std::size_t c = 0; c < corner_gid.size(); ++c)
  {
    if (corner_gid[c] >= 0 && as.count[corner_gid[c]] > 1)
    {
      r.merged_vertices += as.count[corner_gid[c]] - 1;
    }
  }
}

// Closes the hole left at every corner of three or more strips by a fan over the loop of the
// strips' end edges (corners of two patches and open fans at boundary corners have none).
void close_corner_holes(Assembly& as,
  const std::map<int, std::vector<std::pair<int, int>>>& corner_edges, MergeResult& r)
{
  for (const auto& kv : corner_edges)
  {
    // The hole uses every end edge backwards: chain v -> u.
    std::map<int, int> next;
    for (const auto& e : kv.second)
    {
      next[e.second] = e.first;
    }
    if (next.size() < 3)
    {
      continue; // two patches (median or boundary corner): no hole
    }
    std::vector<int> loop;
    int v = next.begin()->first;
    for (std::size_t guard = 0; guard <= next.size(); ++guard)
    {
      loop.push_back(v);
      auto it = next.find(v);
      if (it == next.end())
      {
        loop.clear();
        break;
      }
      v = it->second;
      if (v == loop.front())
      {
        break;
      }
    }
    if (loop.size() != next.size())
    {
      continue; // an open fan at a boundary corner
    }
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
    {
      as.faces.push_back({ loop[0], loop[k], loop[k + 1] });
      as.face_segment.push_back(-1);
      ++r.corner_faces;
    }
  }
}

// The paper's strips: every submesh keeps its own vertices; Q/R strips and corner faces join them.
void join_by_strips(Assembly& as, const PatchLayout& layout, const std::vector<Submesh>& submeshes,
  MergeResult& r)
{
  const int n_arcs = static_cast<int>(layout.arcs.size());
  // Subdivision count of an arc: the largest arc parameter seen + 1 (2^L).
  int max_param = 0;
  for (const Submesh& s : submeshes)
  {
    for (int p : s.arc_param)
    {
      max_param = std::max(max_param, p);
    }
  }
  const int arc_n = max_param + 1;
  std::vector<std::vector<int>> gid(submeshes.size());
  std::vector<int> sub_of_segment;
  for (std::size_t k = 0; k < submeshes.size(); ++k)
  {
    const Submesh& s = submeshes[k];
    if (s.segment >= static_cast<int>(sub_of_segment.size()))
    {
      sub_of_segment.resize(s.segment + 1, -1);
    }
    sub_of_segment[s.segment] = static_cast<int>(k);
    gid[k].resize(s.mesh.points.size());
    for (std::size_t v = 0; v < gid[k].size(); ++v)
    {
      gid[k][v] = as.add_vertex();
      as.sum[gid[k][v]] = s.mesh.points[v];
      as.count[gid[k][v]] = 1;
    }
    for (const Face& f : s.mesh.faces)
    {
      as.faces.push_back({ gid[k][f[0]], gid[k][f[1]], gid[k][f[2]] });
      as.face_segment.push_back(s.segment);
    }
  }
  auto sub_index = [&](int segment) {
    if (segment < 0 || segment >= static_cast<int>(sub_of_segment.size()) ||
      sub_of_segment[segment] < 0)
    {
      throw ProcessingError("no submesh for segment " + std::to_string(segment));
    }
    return sub_of_segment[segment];
  };
  // Strip end edges at every corner, to close the corner holes afterwards.
  std::map<int, std::vector<std::pair<int, int>>> corner_edges;
  for (int a_id = 0; a_id < n_arcs; ++a_id)
  {
    const PatchArc& arc = layout.arcs[a_id];
    if (arc.right < 0)
    {
      continue;
    }
    const int kl = sub_index(arc.left), kr = sub_index(arc.right);
    std::vector<int> a = arc_vertices(submeshes[kl], arc, a_id, arc_n);
    std::vector<int> b = arc_vertices(submeshes[kr], arc, a_id, arc_n);
    if (std::count(a.begin(), a.end(), -1) || std::count(b.begin(), b.end(), -1))
    {
      throw ProcessingError("the submeshes of segments " + std::to_string(arc.left) + " and " +
        std::to_string(arc.right) + " lack vertices along their shared side");
    }
    for (int& v : a)
    {
      v = gid[kl][v];
    }
    for (int& v : b)
    {
      v = gid[kr][v];
    }
    // The left patch runs the arc corner0 -> corner1 counter-clockwise, so its faces use the
    // arc's edges forwards and the strip must use them backwards: exactly qr_strip's contract.
    std::vector<Face> strip = qr_strip(a, b);
    for (const Face& f : strip)
    {
      as.faces.push_back(f);
      as.face_segment.push_back(-1);
    }
    r.strip_faces += static_cast<int>(strip.size());
    // End edges of the strip, oriented as the strip's faces use them.
    corner_edges[arc.corner0].push_back(directed_edge(strip, a.front(), b.front()));
    corner_edges[arc.corner1].push_back(directed_edge(strip, a.back(), b.back()));
  }
  close_corner_holes(as, corner_edges, r);
}

} // namespace

MergeResult merge_submeshes(const PatchLayout& layout, const std::vector<Submesh>& submeshes,
  StitchMode mode)
{
  if (submeshes.empty())
  {
    throw InvalidInput("no submeshes to stitch");
  }
  for (const Submesh& s : submeshes)
  {
    check_submesh(s);
  }
  MergeResult r;
  Assembly as;
  if (mode == StitchMode::MergeMidCurve)
  {
    merge_mid_curve(as, layout, submeshes, r);
  }
  else
  {
    join_by_strips(as, layout, submeshes, r);
  }
  // Positions: the mean of the merged submesh vertices (the mid-curve on shared arcs).
  r.mesh.points.resize(as.sum.size());
  for (std::size_t g = 0; g < as.sum.size(); ++g)
  {
    r.mesh.points[g] = as.sum[g] / std::max(1, as.count[g]);
  }
  r.mesh.faces = std::move(as.faces);
  r.face_segment = std::move(as.face_segment);
  const bool all_based = std::all_of(submeshes.begin(), submeshes.end(),
    [](const Submesh& s) { return s.base.size() == s.mesh.points.size(); });
  if (mode == StitchMode::MergeMidCurve && all_based && as.base_agrees)
  {
    r.base = std::move(as.base);
  }
  return r;
}

} // namespace srmesh
