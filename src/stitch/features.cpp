#include "stitch/features.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/relax.h"
#include "stitch/stitch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace srmesh
{

namespace
{

constexpr double kPi = 3.14159265358979323846;

Vec3 face_normal(const TriMesh& m, const Face& f)
{
  return (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
}

Vec3 unit_normal(const TriMesh& m, const Face& f)
{
  const Vec3 n = face_normal(m, f);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double polyline_length(const TriMesh& m, const std::vector<int>& chain)
{
  double len = 0;
  for (std::size_t i = 1; i < chain.size(); ++i)
  {
    len += (m.points[chain[i]] - m.points[chain[i - 1]]).norm();
  }
  return len;
}

// Closest point on segment [a, b].
Vec3 onto_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  if (!(l2 > 0))
  {
    return a;
  }
  const double t = std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
  return a + t * d;
}

} // namespace

FeatureLines detect_features(const TriMesh& mesh, double angle_degrees, double corner_degrees)
{
  if (!(angle_degrees > 0 && angle_degrees < 180))
  {
    throw InvalidParameter("feature angle must be in (0, 180) degrees");
  }
  FeatureLines lines;
  const Topology topo(mesh);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<Vec3> normals(nf);
  for (int f = 0; f < nf; ++f)
  {
    normals[f] = unit_normal(mesh, mesh.faces[f]);
  }
  const double cos_limit = std::cos(angle_degrees * kPi / 180.0);
  std::vector<char> feature(topo.num_edges(), 0);
  std::vector<std::vector<int>> fadj(nv); // feature neighbours
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const int* ef = topo.edge_faces_begin(e);
    if (topo.edge_faces_end(e) - ef != 2)
    {
      continue;
    }
    if (normals[ef[0]].dot(normals[ef[1]]) < cos_limit)
    {
      feature[e] = 1;
      ++lines.num_feature_edges;
      const auto& ev = topo.edge_vertices(e);
      fadj[ev[0]].push_back(ev[1]);
      fadj[ev[1]].push_back(ev[0]);
    }
    else
    {
      parent[find_root(parent, ef[0])] = find_root(parent, ef[1]);
    }
  }
  // Smooth regions.
  lines.face_region.assign(nf, -1);
  std::vector<int> region_of_root(nf, -1);
  for (int f = 0; f < nf; ++f)
  {
    int& r = region_of_root[find_root(parent, f)];
    if (r < 0)
    {
      r = lines.num_regions++;
    }
    lines.face_region[f] = r;
  }
  // Corners.
  lines.corner.assign(nv, 0);
  const double cos_turn = std::cos(corner_degrees * kPi / 180.0);
  for (int v = 0; v < nv; ++v)
  {
    if (fadj[v].empty())
    {
      continue;
    }
    if (fadj[v].size() != 2 || topo.is_boundary_vertex(v))
    {
      lines.corner[v] = 1;
      continue;
    }
    const Vec3 a = (mesh.points[v] - mesh.points[fadj[v][0]]).normalized();
    const Vec3 b = (mesh.points[fadj[v][1]] - mesh.points[v]).normalized();
    if (a.dot(b) < cos_turn)
    {
      lines.corner[v] = 1;
    }
  }
  // Chains: walk from every corner along every unvisited feature edge to the next corner.
  std::unordered_set<std::uint64_t> visited;
  auto walk = [&](int start, int next) {
    std::vector<int> chain{ start };
    int prev = start, cur = next;
    visited.insert(edge_key(start, next));
    while (true)
    {
      chain.push_back(cur);
      if (lines.corner[cur] || cur == start)
      {
        break;
      }
      int nxt = -1;
      for (int w : fadj[cur])
      {
        if (w != prev && !visited.count(edge_key(cur, w)))
        {
          nxt = w;
          break;
        }
      }
      if (nxt < 0)
      {
        break;
      }
      visited.insert(edge_key(cur, nxt));
      prev = cur;
      cur = nxt;
    }
    return chain;
  };
  for (int v = 0; v < nv; ++v)
  {
    if (!lines.corner[v])
    {
      continue;
    }
    for (int w : fadj[v])
    {
      if (!visited.count(edge_key(v, w)))
      {
        lines.chains.push_back(walk(v, w));
      }
    }
  }
  // Closed loops without a corner: split at arc-length thirds (those vertices become corners).
  for (int v = 0; v < nv; ++v)
  {
    for (int w : fadj[v])
    {
      if (visited.count(edge_key(v, w)))
      {
        continue;
      }
      std::vector<int> loop = walk(v, w);
      if (loop.size() < 4 || loop.back() != loop.front())
      {
        lines.chains.push_back(loop);
        continue;
      }
      const double len = polyline_length(mesh, loop);
      std::vector<std::size_t> cuts{ 0 };
      double acc = 0;
      for (std::size_t i = 1; i + 1 < loop.size() && cuts.size() < 3; ++i)
      {
        acc += (mesh.points[loop[i]] - mesh.points[loop[i - 1]]).norm();
        if (acc >= len * double(cuts.size()) / 3.0)
        {
          cuts.push_back(i);
        }
      }
      cuts.push_back(loop.size() - 1);
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      {
        lines.corner[loop[cuts[k]]] = 1;
        lines.chains.emplace_back(loop.begin() + cuts[k], loop.begin() + cuts[k + 1] + 1);
      }
    }
  }
  return lines;
}

bool FeatureConstraints::any() const
{
  return std::any_of(kind.begin(), kind.end(), [](char k) { return k != Smooth; });
}

FeatureProjector::FeatureProjector(const TriMesh& input, const FeatureLines& lines)
  : input_(&input)
  , lines_(&lines)
{
  face_normals_.resize(input.faces.size());
  for (std::size_t f = 0; f < input.faces.size(); ++f)
  {
    face_normals_[f] = unit_normal(input, input.faces[f]);
  }
  std::vector<std::vector<int>> faces(lines.num_regions);
  for (std::size_t f = 0; f < lines.face_region.size(); ++f)
  {
    faces[lines.face_region[f]].push_back(static_cast<int>(f));
  }
  region_query_.resize(lines.num_regions);
  for (int r = 0; r < lines.num_regions; ++r)
  {
    region_query_[r] = std::make_unique<ClosestPointQuery>(input, std::move(faces[r]));
  }
  all_query_ = std::make_unique<ClosestPointQuery>(input);
}

FeatureProjector::~FeatureProjector() = default;

Vec3 FeatureProjector::onto_chain(int c, const Vec3& p) const
{
  const std::vector<int>& chain = lines_->chains[c];
  Vec3 best = input_->points[chain.front()];
  double best_d = (p - best).squaredNorm();
  for (std::size_t i = 1; i < chain.size(); ++i)
  {
    const Vec3 q = onto_segment(p, input_->points[chain[i - 1]], input_->points[chain[i]]);
    const double d = (p - q).squaredNorm();
    if (d < best_d)
    {
      best_d = d;
      best = q;
    }
  }
  return best;
}

double FeatureProjector::distance_to_chain(int c, const Vec3& p) const
{
  return (onto_chain(c, p) - p).norm();
}

Vec3 FeatureProjector::onto_region(int r, const Vec3& p, Vec3* normal, int* face) const
{
  const ClosestPointQuery& q = (r >= 0 && r < static_cast<int>(region_query_.size()) &&
                                 !region_query_[r]->empty())
    ? *region_query_[r]
    : *all_query_;
  const ClosestPointQuery::Hit hit = q.closest(p);
  if (normal)
  {
    *normal = face_normals_[hit.face];
  }
  if (face)
  {
    *face = hit.face;
  }
  return hit.point;
}

FeatureConstraints constrain_to_features(TriMesh& mesh, const FeatureProjector& features,
  const FeatureOptions& options)
{
  const FeatureLines& lines = features.lines();
  const TriMesh& input = features.input();
  const int nv = mesh.num_vertices();
  FeatureConstraints fc;
  fc.kind.assign(nv, FeatureConstraints::Smooth);
  fc.chain.assign(nv, -1);
  fc.region.assign(nv, -1);
  fc.line_neighbors.assign(nv, { -1, -1 });
  fc.corner_position.assign(nv, Vec3::Zero());
  if (lines.chains.empty() || mesh.faces.empty())
  {
    return fc;
  }
  const Topology topo(mesh);
  double h = 0;
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    h += (mesh.points[ev[0]] - mesh.points[ev[1]]).norm();
  }
  h /= std::max(1, topo.num_edges());

  // Chains to reproduce, longest first.
  std::vector<int> order;
  std::vector<double> chain_len(lines.chains.size());
  for (std::size_t c = 0; c < lines.chains.size(); ++c)
  {
    chain_len[c] = polyline_length(input, lines.chains[c]);
    if (chain_len[c] >= options.min_chain_edges * h &&
      static_cast<int>(lines.chains[c].size()) - 1 >= options.min_chain_input_edges)
    {
      order.push_back(static_cast<int>(c));
    }
    else
    {
      ++fc.chains_skipped;
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return chain_len[a] > chain_len[b]; });

  // Corners of those chains -> nearest output vertex (a vertex takes one corner only).
  std::unordered_map<int, int> corner_out; // input corner -> output vertex (-1: none)
  auto map_corner = [&](int ic) {
    auto it = corner_out.find(ic);
    if (it != corner_out.end())
    {
      return it->second;
    }
    const Vec3& p = input.points[ic];
    int best = -1;
    double best_d = std::numeric_limits<double>::max();
    for (int v = 0; v < nv; ++v)
    {
      if (!topo.is_used(v) || fc.kind[v] != FeatureConstraints::Smooth)
      {
        continue; // a vertex takes one corner only
      }
      const double d = (mesh.points[v] - p).squaredNorm();
      if (d < best_d)
      {
        best_d = d;
        best = v;
      }
    }
    if (best_d > 2.25 * h * h)
    {
      best = -1; // no vertex near enough
    }
    if (best >= 0)
    {
      fc.kind[best] = FeatureConstraints::Corner;
      fc.corner_position[best] = p;
      mesh.points[best] = p;
    }
    corner_out[ic] = best;
    return best;
  };

  std::unordered_set<std::uint64_t> locked; // output edges along feature lines
  // Narrow corridors first, so every path hugs its own line and leaves the vertices near a
  // close parallel line to that line's path; chains without a path are tried again wider.
  std::vector<char> done(lines.chains.size(), 0);
  const double widths[3] = { std::min(0.6, options.corridor), std::min(1.0, options.corridor),
    options.corridor };
  std::vector<std::pair<int, int>> tries; // (pass, chain), pass by pass
  for (int pass = 0; pass < 3; ++pass)
  {
    for (int c : order)
    {
      tries.emplace_back(pass, c);
    }
  }
  for (const auto& [pass, c] : tries)
  {
    const bool last_pass = pass == 2;
    const double corridor = widths[pass] * h;
    if (done[c])
    {
      continue;
    }
    const std::vector<int>& chain = lines.chains[c];
    const int s = map_corner(chain.front());
    const int t = map_corner(chain.back());
    if (s < 0 || t < 0 || s == t)
    {
      fc.chains_skipped += last_pass;
      continue;
    }
    // Dijkstra in the corridor; edge cost = length x (1 + 2 (d(u) + d(v)) / h).
    std::unordered_map<int, double> dist_line, cost;
    std::unordered_map<int, int> from;
    auto line_d = [&](int v) {
      auto it = dist_line.find(v);
      if (it != dist_line.end())
      {
        return it->second;
      }
      const double d = features.distance_to_chain(c, mesh.points[v]);
      dist_line[v] = d;
      return d;
    };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    cost[s] = 0;
    queue.push({ 0.0, s });
    bool reached = false;
    while (!queue.empty())
    {
      const auto [cu, u] = queue.top();
      queue.pop();
      if (cu > cost[u])
      {
        continue;
      }
      if (u == t)
      {
        reached = true;
        break;
      }
      for (const int* w = topo.neighbors_begin(u); w != topo.neighbors_end(u); ++w)
      {
        const int v = *w;
        if (v != t && fc.kind[v] != FeatureConstraints::Smooth)
        {
          continue;
        }
        if (locked.count(edge_key(u, v)))
        {
          continue;
        }
        const double dv = line_d(v);
        if (dv > corridor)
        {
          continue;
        }
        const double len = (mesh.points[u] - mesh.points[v]).norm();
        const double cv = cu + len * (1.0 + 2.0 * (line_d(u) + dv) / h);
        auto it = cost.find(v);
        if (it == cost.end() || cv < it->second)
        {
          cost[v] = cv;
          from[v] = u;
          queue.push({ cv, v });
        }
      }
    }
    if (!reached)
    {
      fc.chains_skipped += last_pass;
      continue;
    }
    std::vector<int> path{ t };
    while (path.back() != s)
    {
      path.push_back(from[path.back()]);
    }
    std::reverse(path.begin(), path.end());
    // No chords: jump to the farthest path vertex joined to the current one.
    std::unordered_map<int, int> index;
    for (std::size_t i = 0; i < path.size(); ++i)
    {
      index[path[i]] = static_cast<int>(i);
    }
    std::vector<int> clean{ path[0] };
    for (int i = 0; i + 1 < static_cast<int>(path.size());)
    {
      int j = i + 1;
      for (const int* w = topo.neighbors_begin(path[i]); w != topo.neighbors_end(path[i]); ++w)
      {
        auto it = index.find(*w);
        if (it != index.end() && it->second > j)
        {
          j = it->second;
        }
      }
      clean.push_back(path[j]);
      i = j;
    }
    // Place the path's vertices along the chain by arc length.
    std::vector<double> acc(clean.size(), 0.0);
    for (std::size_t i = 1; i < clean.size(); ++i)
    {
      acc[i] = acc[i - 1] + (mesh.points[clean[i]] - mesh.points[clean[i - 1]]).norm();
    }
    std::vector<double> cacc(chain.size(), 0.0);
    for (std::size_t i = 1; i < chain.size(); ++i)
    {
      cacc[i] = cacc[i - 1] + (input.points[chain[i]] - input.points[chain[i - 1]]).norm();
    }
    for (std::size_t i = 1; i + 1 < clean.size(); ++i)
    {
      const double target = acc.back() > 0 ? acc[i] / acc.back() * cacc.back() : 0.0;
      const std::size_t k = std::min<std::size_t>(
        std::max<std::ptrdiff_t>(1, std::lower_bound(cacc.begin(), cacc.end(), target) - cacc.begin()),
        chain.size() - 1);
      const double seg = cacc[k] - cacc[k - 1];
      const double a = seg > 0 ? std::clamp((target - cacc[k - 1]) / seg, 0.0, 1.0) : 0.0;
      const int v = clean[i];
      mesh.points[v] = (1 - a) * input.points[chain[k - 1]] + a * input.points[chain[k]];
      fc.kind[v] = FeatureConstraints::OnLine;
      fc.chain[v] = c;
      fc.line_neighbors[v] = { clean[i - 1], clean[i + 1] };
    }
    for (std::size_t i = 1; i < clean.size(); ++i)
    {
      locked.insert(edge_key(clean[i - 1], clean[i]));
      fc.line_edges.push_back({ clean[i - 1], clean[i] });
    }
    ++fc.chains_found;
    done[c] = 1;
  }

  // Smooth regions: output faces joined across unlocked edges; each component takes the
  // input region most of its faces project onto.
  const int nf = mesh.num_faces();
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    if (locked.count(edge_key(ev[0], ev[1])))
    {
      continue;
    }
    const std::vector<int> ef = topo.edge_faces(e);
    if (ef.size() == 2)
    {
      parent[find_root(parent, ef[0])] = find_root(parent, ef[1]);
    }
  }
  std::vector<int> face_region(nf, -1);
  std::unordered_map<int, std::unordered_map<int, int>> votes;
  for (int f = 0; f < nf; ++f)
  {
    const Face& t = mesh.faces[f];
    const Vec3 centroid = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0;
    int hit = -1;
    features.onto_region(-1, centroid, nullptr, &hit);
    face_region[f] = lines.face_region[hit];
    ++votes[find_root(parent, f)][face_region[f]];
  }
  std::unordered_map<int, int> component_region;
  for (const auto& kv : votes)
  {
    int best = -1, best_n = 0, total = 0;
    for (const auto& rv : kv.second)
    {
      total += rv.second;
      if (rv.second > best_n)
      {
        best_n = rv.second;
        best = rv.first;
      }
    }
    component_region[kv.first] = best_n >= 0.9 * total ? best : -1;
  }
  for (int v = 0; v < nv; ++v)
  {
    if (fc.kind[v] != FeatureConstraints::Smooth || !topo.is_used(v))
    {
      continue;
    }
    const int f0 = *topo.vertex_faces_begin(v);
    int r = component_region[find_root(parent, f0)];
    if (r < 0)
    {
      // A component that spans several input regions (a feature line without an output
      // path): the region most of the vertex's own faces project onto.
      std::unordered_map<int, int> local;
      int best_n = 0;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        const int n = ++local[face_region[*f]];
        if (n > best_n || (n == best_n && face_region[*f] < r))
        {
          best_n = n;
          r = face_region[*f];
        }
      }
    }
    if (r < 0 || (features.onto_region(r, mesh.points[v]) - mesh.points[v]).norm() > 0.5 * h)
    {
      // Far from that region: the region of the vertex's own closest input point.
      int hit = -1;
      features.onto_region(-1, mesh.points[v], nullptr, &hit);
      r = lines.face_region[hit];
    }
    fc.region[v] = r;
  }
  return fc;
}

namespace
{

// Where vertex v goes: `t` of the way towards its target, on its constraint. `normal`
// receives the input's normal there (zero for line, corner and boundary vertices).
bool constrained_move(const TriMesh& mesh, const Topology& topo,
  const std::vector<std::array<int, 2>>& bnb, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, int v, double t, Vec3& moved,
  Vec3& normal)
{
  const Vec3& old = mesh.points[v];
  normal = Vec3::Zero();
  auto near_line = [&](int x) {
    for (const int* w = topo.neighbors_begin(x); w != topo.neighbors_end(x); ++w)
    {
      if (fc.kind[*w] != FeatureConstraints::Smooth)
      {
        return true;
      }
    }
    return false;
  };
  if (fc.kind[v] == FeatureConstraints::Corner)
  {
    return false;
  }
  if (fc.kind[v] == FeatureConstraints::OnLine)
  {
    // Along the line towards the centroid of all neighbours (both sides' vertices count, so
    // the triangles on either side are not skewed), mixed with the midpoint of the two line
    // neighbours (even spacing along the line).
    const auto& ln = fc.line_neighbors[v];
    const Vec3 mid = 0.5 * (mesh.points[ln[0]] + mesh.points[ln[1]]);
    Vec3 centroid = Vec3::Zero();
    int n = 0;
    for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w, ++n)
    {
      centroid += mesh.points[*w];
    }
    centroid /= std::max(1, n);
    const Vec3 target = 0.5 * (centroid + mid);
    moved = features.onto_chain(fc.chain[v], old + t * (target - old));
    // Never slide onto (or past) a line neighbour.
    const double span = (mesh.points[ln[0]] - old).norm() + (mesh.points[ln[1]] - old).norm();
    if ((moved - mesh.points[ln[0]]).norm() < 0.15 * span ||
      (moved - mesh.points[ln[1]]).norm() < 0.15 * span)
    {
      return false;
    }
    return true;
  }
  if (topo.is_boundary_vertex(v))
  {
    if (bnb[v][0] < 0 || bnb[v][1] < 0 || !surface.has_boundary())
    {
      return false;
    }
    const Vec3 target = 0.5 * (mesh.points[bnb[v][0]] + mesh.points[bnb[v][1]]);
    moved = surface.onto_boundary(old + t * (target - old));
    return true;
  }
  Vec3 target = Vec3::Zero();
  int n = 0;
  for (const int* w = topo.neighbors_begin(v); w != topo.neighbors_end(v); ++w, ++n)
  {
    target += mesh.points[*w];
  }
  target /= std::max(1, n);
  Vec3 here_n;
  features.onto_region(fc.region[v], old, &here_n);
  if (near_line(v))
  {
    // Next to a feature line: the mean of the apexes of equilateral triangles over the
    // opposite edges of v's triangles (each on v's side of its edge, in the tangent plane).
    Vec3 apex_mean = Vec3::Zero();
    int m = 0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++m)
    {
      const Face& tri = mesh.faces[*f];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      const Vec3& a = mesh.points[tri[(k + 1) % 3]];
      const Vec3& b = mesh.points[tri[(k + 2) % 3]];
      Vec3 up = here_n.cross(b - a);
      const double len = up.norm();
      if (len > 0)
      {
        up /= len;
      }
      apex_mean += 0.5 * (a + b) + (std::sqrt(3.0) / 2.0) * (b - a).norm() * up;
    }
    target = 0.5 * (target + apex_mean / std::max(1, m)); // half way: measured best on fandisk
  }
  Vec3 d = target - old;
  d -= d.dot(here_n) * here_n;
  moved = features.onto_region(fc.region[v], old + t * d, &normal);
  return true;
}

} // namespace

int relax_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, int iterations, double step,
  const std::vector<char>& fixed)
{
  if (iterations <= 0 || mesh.faces.empty())
  {
    return 0;
  }
  const Topology topo(mesh);
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  const int nv = mesh.num_vertices();
  int rejected = 0;
  std::vector<Vec3> before_n;
  std::vector<double> before_q;
  // Smallest angle, computed only when it may be under 11 degrees (altitude over the longest
  // edge below 0.2 of it; else atan(0.2) bounds it from below): the guard below needs no more.
  auto tri_min = [&](int f) {
    const Face& t = mesh.faces[f];
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    const double l2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    if ((b - a).cross(c - a).norm() >= 0.2 * l2)
    {
      return 90.0;
    }
    return triangle_min_angle(a, b, c);
  };
  for (int it = 0; it < iterations; ++it)
  {
    for (int v = 0; v < nv; ++v)
    {
      if (!topo.is_used(v) || (!fixed.empty() && fixed[v]))
      {
        continue;
      }
      Vec3 moved, n_surface;
      if (!constrained_move(mesh, topo, bnb, surface, features, fc, v, step, moved, n_surface))
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      before_n.clear();
      before_q.clear();
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        before_n.push_back(unit_normal(mesh, mesh.faces[*f]));
        before_q.push_back(tri_min(*f));
      }
      mesh.points[v] = moved;
      bool ok = true;
      int k = 0;
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
      {
        const Vec3 after = unit_normal(mesh, mesh.faces[*f]);
        const double q = tri_min(*f);
        if (q < 5.0 && q < before_q[k])
        {
          ok = false; // never make a sliver worse
          break;
        }
        if (n_surface.squaredNorm() > 0)
        {
          // Smooth vertex: face the surface's way, or no worse than before.
          const double a = after.dot(n_surface), b = before_n[k].dot(n_surface);
          if (a < 0.2 && a < b)
          {
            ok = false;
            break;
          }
        }
        else if (after.dot(before_n[k]) <= 0.25)
        {
          ok = false;
          break;
        }
      }
      if (!ok)
      {
        mesh.points[v] = old;
        ++rejected;
      }
    }
  }
  return rejected;
}

int flip_with_features(TriMesh& mesh, const FeatureConstraints& fc, double max_min_angle,
  double min_gain, int passes)
{
  const int nf = mesh.num_faces();
  FlipAdjacency adjacency = flip_adjacency(mesh);
  auto& edge_faces = adjacency.edge_faces;
  std::vector<int>& valence = adjacency.valence;
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (const auto& kv : edge_faces)
  {
    if (kv.second[1] == -1)
    {
      on_boundary[kv.first & 0xffffffffu] = 1;
      on_boundary[kv.first >> 32] = 1;
    }
  }
  auto constrained = [&](int v) {
    return v < static_cast<int>(fc.kind.size()) && fc.kind[v] != FeatureConstraints::Smooth;
  };
  std::unordered_set<std::uint64_t> locked;
  for (const auto& e : fc.line_edges)
  {
    locked.insert(edge_key(e[0], e[1]));
  }
  auto can_lose = [&](int v) { return valence[v] > (on_boundary[v] || constrained(v) ? 3 : 4); };
  auto third = [&](int f, int a, int b) {
    for (int v : mesh.faces[f])
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  };
  auto replace_face = [&](int a, int b, int from, int to) {
    for (int& x : edge_faces[edge_key(a, b)])
    {
      if (x == from)
      {
        x = to;
      }
    }
  };
  int flips = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    int pass_flips = 0;
    for (int f = 0; f < nf; ++f)
    {
      const Face t = mesh.faces[f];
      const Vec3 &p0 = mesh.points[t[0]], &p1 = mesh.points[t[1]], &p2 = mesh.points[t[2]];
      if (triangle_min_angle(p0, p1, p2) >= max_min_angle)
      {
        continue;
      }
      const double l[3] = { (p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm() };
      const int k = static_cast<int>(std::max_element(l, l + 3) - l);
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (locked.count(edge_key(a, b)))
      {
        continue; // a feature edge: never flipped
      }
      auto it = edge_faces.find(edge_key(a, b));
      if (it == edge_faces.end() || it->second[1] < 0)
      {
        continue;
      }
      const int g = it->second[0] == f ? it->second[1] : it->second[0];
      const int d = third(g, a, b);
      if (d < 0 || d == c || edge_faces.count(edge_key(c, d)) || !can_lose(a) || !can_lose(b))
      {
        continue;
      }
      const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c], &pd = mesh.points[d];
      const double before = std::min(triangle_min_angle(pa, pb, pc), triangle_min_angle(pb, pa, pd));
      const double after = std::min(triangle_min_angle(pa, pd, pc), triangle_min_angle(pd, pb, pc));
      if (after < before + min_gain)
      {
        continue;
      }
      const Vec3 n_old = (pb - pa).cross(pc - pa) + (pa - pb).cross(pd - pb);
      const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
      // Near a line stricter than a plain fold test: the new pair must be nearly flat, so an
      // edge is never flipped across a crease.
      const bool near_line = constrained(a) || constrained(b) || constrained(c) || constrained(d);
      if (n1.dot(n_old) <= 0 || n2.dot(n_old) <= 0 || n1.dot(n2) <= 0 ||
        (near_line && n1.dot(n2) <= 0.7 * n1.norm() * n2.norm()))
      {
        continue;
      }
      edge_faces.erase(edge_key(a, b));
      edge_faces.emplace(edge_key(c, d), std::array<int, 2>{ f, g });
      replace_face(b, c, f, g);
      replace_face(a, d, g, f);
      mesh.faces[f] = { a, d, c };
      mesh.faces[g] = { d, b, c };
      --valence[a];
      --valence[b];
      ++valence[c];
      ++valence[d];
      ++pass_flips;
    }
    flips += pass_flips;
    if (pass_flips == 0)
    {
      break;
    }
  }
  return flips;
}

int optimize_with_features(TriMesh& mesh, const SurfaceProjector& surface,
  const FeatureProjector& features, const FeatureConstraints& fc, double max_min_angle, int passes)
{
  const Topology topo(mesh);
  const std::vector<std::array<int, 2>> bnb = boundary_neighbors(topo);
  const int nv = mesh.num_vertices();
  auto tri_min = [&](int f) {
    const Face& t = mesh.faces[f];
    return triangle_min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
  };
  std::vector<Vec3> ref_n;
  // Smallest angle of v's triangles, or -1 when one turns away from its reference normal.
  auto ring_quality = [&](int v) {
    double q = 180.0;
    int k = 0;
    for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f, ++k)
    {
      const Vec3 n = unit_normal(mesh, mesh.faces[*f]);
      if (n.dot(ref_n[k]) < 0.2)
      {
        return -1.0;
      }
      q = std::min(q, tri_min(*f));
    }
    return q;
  };
  int moved_total = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    std::vector<char> bad(nv, 0);
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      if (tri_min(f) < max_min_angle)
      {
        for (int v : mesh.faces[f])
        {
          bad[v] = 1;
        }
      }
    }
    int moved = 0;
    for (int v = 0; v < nv; ++v)
    {
      if (!bad[v] || !topo.is_used(v) || fc.kind[v] == FeatureConstraints::Corner)
      {
        continue;
      }
      const Vec3 old = mesh.points[v];
      // Reference normals: the surface's for a smooth interior vertex, else each face's own.
      ref_n.clear();
      Vec3 n_here = Vec3::Zero();
      const bool smooth = fc.kind[v] == FeatureConstraints::Smooth && !topo.is_boundary_vertex(v);
      if (smooth)
      {
        features.onto_region(fc.region[v], old, &n_here);
      }
      for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
      {
        ref_n.push_back(smooth ? n_here : unit_normal(mesh, mesh.faces[*f]));
      }
      double best_q = ring_quality(v);
      // When a triangle of the ring faces away from its reference (best_q = -1), any position
      // that turns it back would win: it still may not make a sliver the ring does not have.
      double floor_q = -1.0;
      if (best_q < 0)
      {
        double plain = 180.0;
        for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
        {
          plain = std::min(plain, tri_min(*f));
        }
        floor_q = std::min(plain, 10.0);
      }
      auto better = [&](double q) { return q > best_q + 1e-6 && q >= floor_q; };
      Vec3 best = old;
      for (double t : { 0.25, 0.5, 0.75, 1.0, 1.25 })
      {
        Vec3 x, n;
        if (!constrained_move(mesh, topo, bnb, surface, features, fc, v, t, x, n))
        {
          break;
        }
        mesh.points[v] = x;
        const double q = ring_quality(v);
        mesh.points[v] = old;
        if (better(q))
        {
          best_q = q;
          best = x;
        }
      }
      // A line vertex also tries a few places between its two line neighbours.
      if (fc.kind[v] == FeatureConstraints::OnLine)
      {
        const auto& ln = fc.line_neighbors[v];
        for (double s : { 0.3, 0.4, 0.5, 0.6, 0.7 })
        {
          const Vec3 x = features.onto_chain(fc.chain[v],
            (1 - s) * mesh.points[ln[0]] + s * mesh.points[ln[1]]);
          mesh.points[v] = x;
          const double q = ring_quality(v);
          mesh.points[v] = old;
          if (better(q))
          {
            best_q = q;
            best = x;
          }
        }
      }
      // Also towards the apex of the equilateral triangle over the opposite edge of v's worst
      // triangle (a sliver whose apex lies on, or near, a feature line is lifted off it).
      if (fc.kind[v] == FeatureConstraints::Smooth && !topo.is_boundary_vertex(v))
      {
        int worst = -1;
        double worst_q = 180.0;
        for (const int* f = topo.vertex_faces_begin(v); f != topo.vertex_faces_end(v); ++f)
        {
          const double q = tri_min(*f);
          if (q < worst_q)
          {
            worst_q = q;
            worst = *f;
          }
        }
        const Face& t = mesh.faces[worst];
        const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const Vec3& a = mesh.points[t[(k + 1) % 3]];
        const Vec3& b = mesh.points[t[(k + 2) % 3]];
        const Vec3 mid = 0.5 * (a + b);
        Vec3 n_here;
        features.onto_region(fc.region[v], old, &n_here);
        Vec3 up = n_here.cross(b - a); // in the tangent plane, perpendicular to ab
        if (up.dot(old - mid) < 0)
        {
          up = -up;
        }
        if (up.norm() > 0)
        {
          const Vec3 apex = mid + (std::sqrt(3.0) / 2.0) * (b - a).norm() * up.normalized();
          for (double s : { 0.25, 0.5, 0.75, 1.0 })
          {
            const Vec3 x = features.onto_region(fc.region[v], old + s * (apex - old));
            mesh.points[v] = x;
            const double q = ring_quality(v);
            mesh.points[v] = old;
            if (better(q))
            {
              best_q = q;
              best = x;
            }
          }
        }
      }
      mesh.points[v] = best;
      if (best != old)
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

} // namespace srmesh

namespace srmesh
{

bool finish_with_features(TriMesh& out, const TriMesh& input, const SurfaceProjector& projector,
  const StitchOptions& options, StitchResult& result)
{
  const FeatureOptions& fo = options.features;
  if (!fo.enabled || options.relax.iterations <= 0)
  {
    return false;
  }
  const FeatureLines lines = detect_features(input, fo.angle);
  if (lines.chains.empty())
  {
    return false;
  }
  const FeatureProjector fp(input, lines);
  TriMesh work = out;
  FeatureConstraints fc = constrain_to_features(work, fp, fo);
  result.feature_chains = fc.chains_found;
  result.feature_chains_skipped = fc.chains_skipped;
  if (!fc.any())
  {
    return false;
  }
  out = std::move(work);
  result.feature_vertices = static_cast<int>(std::count_if(fc.kind.begin(), fc.kind.end(),
    [](char k) { return k != FeatureConstraints::Smooth; }));
  const int iters = options.relax.iterations;
  const double step = options.relax.step;
  result.relax_rejected_moves += relax_with_features(out, projector, fp, fc, iters, step);
  if (absorb_flat_apexes(out, fp, fc) > 0)
  {
    result.relax_rejected_moves += relax_with_features(out, projector, fp, fc, std::max(1, iters / 2), step);
  }
  if (fo.band.iterations > 0)
  {
    const FeatureBandResult band = remesh_feature_band(out, projector, fp, fc, fo.band,
      result.face_segment.size() == out.faces.size() ? &result.face_segment : nullptr);
    result.band_splits = band.splits;
    result.band_collapses = band.collapses;
    result.band_flips = band.flips;
    result.feature_vertices = static_cast<int>(std::count_if(fc.kind.begin(), fc.kind.end(),
      [](char k) { return k != FeatureConstraints::Smooth; }));
  }
  if (options.flip)
  {
    const double flip_angle = std::max(options.flips.max_min_angle, fo.flip_angle);
    result.flips = flip_with_features(out, fc, flip_angle, options.flips.min_gain,
      options.flips.passes);
    if (result.flips > 0)
    {
      result.relax_rejected_moves +=
        relax_with_features(out, projector, fp, fc, std::max(1, iters / 2), step);
    }
  }
  // Snapping may move any vertex: constrained ones go back, and a smooth one snapped onto
  // an input point so close to a feature line that a triangle becomes a sliver goes back too.
  const std::vector<Vec3> before_snap = out.points;
  result.snap = snap_to_missed_points(out, input, options.snap);
  std::vector<char> fixed = result.snap.moved;
  if (result.snap.snapped > 0)
  {
    const Topology topo(out);
    for (int v = 0; v < out.num_vertices(); ++v)
    {
      if (!fixed.empty() && fixed[v] && fc.kind[v] != FeatureConstraints::Smooth)
      {
        out.points[v] = before_snap[v];
        fixed[v] = 0;
        --result.snap.snapped;
      }
    }
    for (int v = 0; v < out.num_vertices(); ++v)
    {
      if (fixed.empty() || !fixed[v])
      {
        continue;
      }
      bool undo = false;
      for (const int* f = topo.vertex_faces_begin(v); !undo && f != topo.vertex_faces_end(v); ++f)
      {
        const Face& t = out.faces[*f];
        undo = triangle_min_angle(out.points[t[0]], out.points[t[1]], out.points[t[2]]) < 10.0;
      }
      if (undo)
      {
        out.points[v] = before_snap[v];
        fixed[v] = 0;
        --result.snap.snapped;
      }
    }
  }
  if (result.snap.snapped > 0)
  {
    result.relax_rejected_moves +=
      relax_with_features(out, projector, fp, fc, std::max(1, iters / 2), step, fixed);
  }
  if (options.flip)
  {
    result.flips += flip_with_features(out, fc, std::min(options.flips.max_min_angle, 10.0),
      options.flips.min_gain, options.flips.passes);
    absorb_flat_apexes(out, fp, fc);
    optimize_with_features(out, projector, fp, fc, fo.repair_angle, 8);
    // The stitcher's local repair of the triangles still under 30 degrees, with the feature
    // and snapped vertices held and no flips (a flip could cut a feature chain).
    RepairOptions repair;
    repair.fixed.assign(out.points.size(), 0);
    for (int v = 0; v < out.num_vertices(); ++v)
    {
      repair.fixed[v] = fc.kind[v] != FeatureConstraints::Smooth || (!fixed.empty() && fixed[v]);
    }
    repair.flips = false;
    repair.floor_angle = 0.0;
    result.repair = repair_bad_triangles(out, projector, repair);
  }
  result.boundary_apexes = absorb_boundary_apexes(out, projector, 150.0,
    result.face_segment.size() == out.faces.size() ? &result.face_segment : nullptr);
  result.boundary_splits = split_far_boundary_edges(out, projector, 0.004, 12.0, 2,
    result.face_segment.size() == out.faces.size() ? &result.face_segment : nullptr);
  return true;
}

} // namespace srmesh

namespace srmesh
{

int absorb_flat_apexes(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
  double min_apex_angle)
{
  // Face of every directed edge, to find the triangles on both sides of a line edge.
  std::unordered_map<std::uint64_t, int> directed;
  auto dkey = [](int a, int b) {
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
  };
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed[dkey(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3])] = f;
    }
  }
  std::unordered_set<std::uint64_t> edges;
  for (const Face& t : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.insert(edge_key(t[k], t[(k + 1) % 3]));
    }
  }
  std::vector<int> valence(mesh.points.size(), 0);
  for (std::uint64_t e : edges)
  {
    ++valence[e & 0xffffffffu];
    ++valence[e >> 32];
  }
  auto third = [&](int f, int a, int b) {
    for (int v : mesh.faces[f])
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  };
  const double cos_limit = std::cos(min_apex_angle * kPi / 180.0);
  int absorbed = 0;
  for (std::size_t i = 0; i < fc.line_edges.size(); ++i)
  {
    const int l1 = fc.line_edges[i][0], l2 = fc.line_edges[i][1];
    for (int side = 0; side < 2; ++side)
    {
      const int a = side ? l2 : l1, b = side ? l1 : l2;
      auto it = directed.find(dkey(a, b));
      auto jt = directed.find(dkey(b, a));
      if (it == directed.end() || jt == directed.end())
      {
        continue;
      }
      const int f = it->second, g = jt->second;
      const int c = third(f, a, b), d = third(g, a, b);
      if (c < 0 || d < 0 || fc.kind[c] != FeatureConstraints::Smooth || edges.count(edge_key(c, d)) ||
        valence[a] <= 3 || valence[b] <= 3)
      {
        continue;
      }
      const Vec3 u = (mesh.points[a] - mesh.points[c]).normalized();
      const Vec3 w = (mesh.points[b] - mesh.points[c]).normalized();
      if (u.dot(w) > cos_limit)
      {
        continue; // apex angle below the limit
      }
      // Flip ab -> cd and put c on the line between a and b.
      const int chain = fc.chain[a] >= 0 ? fc.chain[a] : fc.chain[b];
      const int ch = chain >= 0 ? chain : -1;
      if (ch < 0)
      {
        continue; // an edge between two corners: no chain to put c on
      }
      mesh.faces[f] = { a, d, c };
      mesh.faces[g] = { d, b, c };
      for (int k = 0; k < 3; ++k)
      {
        directed[dkey(mesh.faces[f][k], mesh.faces[f][(k + 1) % 3])] = f;
        directed[dkey(mesh.faces[g][k], mesh.faces[g][(k + 1) % 3])] = g;
      }
      directed.erase(dkey(a, b));
      directed.erase(dkey(b, a));
      edges.erase(edge_key(a, b));
      edges.insert(edge_key(c, d));
      --valence[a];
      --valence[b];
      ++valence[c];
      ++valence[d];
      mesh.points[c] = features.onto_chain(ch, mesh.points[c]);
      fc.kind[c] = FeatureConstraints::OnLine;
      fc.chain[c] = ch;
      fc.region[c] = -1;
      fc.line_neighbors[c] = { a, b };
      for (int x : { a, b })
      {
        if (fc.kind[x] == FeatureConstraints::OnLine)
        {
          for (int& y : fc.line_neighbors[x])
          {
            if (y == (x == a ? b : a))
            {
              y = c;
            }
          }
        }
      }
      fc.line_edges[i] = { a, c };
      fc.line_edges.push_back({ c, b });
      ++absorbed;
      break;
    }
  }
  return absorbed;
}

} // namespace srmesh

namespace srmesh
{

FinishScore score_finish(const TriMesh& input, const TriMesh& mesh)
{
  FinishScore s;
  double q_sum = 0;
  int under_30 = 0;
  s.min_angle = 180.0;
  for (const Face& f : mesh.faces)
  {
    const Vec3 &a = mesh.points[f[0]], &b = mesh.points[f[1]], &c = mesh.points[f[2]];
    q_sum += triangle_quality(a, b, c);
    const double m = triangle_min_angle(a, b, c);
    s.min_angle = std::min(s.min_angle, m);
    under_30 += m < 30.0;
  }
  const double nf = std::max<std::size_t>(1, mesh.faces.size());
  s.mean_quality = q_sum / nf;
  s.pct_under_30 = 100.0 * under_30 / nf;
  const ClosestPointQuery q(mesh);
  double d2 = 0;
  for (const Vec3& p : input.points)
  {
    d2 = std::max(d2, q.closest(p).distance2);
  }
  const double diag = bounding_box_diagonal(input.points);
  s.max_distance_pct = diag > 0 ? 100.0 * std::sqrt(d2) / diag : 0.0;
  const Topology topo(mesh);
  int used = 0, regular = 0;
  for (int v = 0; v < topo.num_vertices(); ++v)
  {
    if (topo.is_used(v))
    {
      ++used;
      regular += topo.valence(v) == (topo.is_boundary_vertex(v) ? 4 : 6);
    }
  }
  s.regular_pct = used > 0 ? 100.0 * regular / used : 0.0;
  s.failures = (s.mean_quality < 0.85) + (s.min_angle < 10.0) + (s.pct_under_30 > 2.0) +
    (s.max_distance_pct > 1.5) + (s.regular_pct < 70.0);
  return s;
}

bool prefer_features(const FinishScore& feat, const FinishScore& plain)
{
  if (feat.failures != plain.failures)
  {
    return feat.failures < plain.failures;
  }
  if (feat.max_distance_pct < 0.8 * plain.max_distance_pct)
  {
    return true;
  }
  if (feat.max_distance_pct > 1.1 * plain.max_distance_pct)
  {
    return false;
  }
  return feat.mean_quality >= plain.mean_quality;
}

} // namespace srmesh
