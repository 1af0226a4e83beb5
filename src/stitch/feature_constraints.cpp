#include "stitch/feature_constraints.h"

#include "mesh/topology.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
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

bool FeatureConstraints::any() const
{
  return std::any_of(kind.begin(), kind.end(), [](char k) { return k != Smooth; });
}

FeatureProjector::FeatureProjector(const TriMesh& input, const FeatureLines& lines)
  : input_(&input)
  , lines_(&lines)
  , own_query_(std::make_unique<ClosestPointQuery>(input))
  , all_query_(own_query_.get())
{
  build_regions();
}

FeatureProjector::FeatureProjector(const ClosestPointQuery& input_query, const FeatureLines& lines)
  : input_(&input_query.mesh())
  , lines_(&lines)
  , all_query_(&input_query)
{
  build_regions();
}

// The input's face normals and one closest-point query per smooth region.
void FeatureProjector::build_regions()
{
  const TriMesh& input = *input_;
  const FeatureLines& lines = *lines_;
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

namespace
{

// Mean length of the edges of `mesh`.
double mean_edge_length(const TriMesh& mesh, const Topology& topo)
{
  double h = 0;
  for (int e = 0; e < topo.num_edges(); ++e)
  {
    const auto& ev = topo.edge_vertices(e);
    h += (mesh.points[ev[0]] - mesh.points[ev[1]]).norm();
  }
  return h / std::max(1, topo.num_edges());
}

// The chains to reproduce, longest first; the others are counted as skipped.
std::vector<int> chains_to_reproduce(const FeatureLines& lines, const TriMesh& input,
  const ChainOptions& options, double h, FeatureConstraints& fc)
{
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
  return order;
}

// The steps that give a chain its output edge path, sharing the mesh, the constraints made so
// far and the output edges already along a line (locked: no later path uses them).
class ChainTracer
{
public:
  ChainTracer(TriMesh& mesh, const Topology& topo, const FeatureProjector& features,
    FeatureConstraints& fc, double h)
    : mesh(mesh)
    , topo(topo)
    , features(features)
    , input(features.input())
    , fc(fc)
    , h(h)
    , nv(mesh.num_vertices())
  {
  }

  // The output vertex of input corner `ic`: the nearest unconstrained one within 1.5 mean
  // edge lengths, moved onto the corner (-1 when there is none; a vertex takes one corner).
  int map_corner(int ic)
  {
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
  }

  // The cheapest path of output edges from s to t whose vertices stay within `corridor` of
  // chain c, through unconstrained vertices and unlocked edges (empty when there is none).
  std::vector<int> shortest_path(int c, int s, int t, double corridor) const
  {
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
      return {};
    }
    std::vector<int> path{ t };
    while (path.back() != s)
    {
      path.push_back(from[path.back()]);
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The path without chords: from every vertex it jumps to the farthest path vertex joined to
  // it.
  std::vector<int> without_chords(const std::vector<int>& path) const
  {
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
    return clean;
  }

  // Puts the inner vertices of `clean` onto chain c by arc length, makes them line vertices
  // and locks the path's edges.
  void place_on_chain(int c, const std::vector<int>& clean)
  {
    const std::vector<int>& chain = features.lines().chains[c];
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
      const std::ptrdiff_t above =
        std::lower_bound(cacc.begin(), cacc.end(), target) - cacc.begin();
      const std::size_t k =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(1, above), chain.size() - 1);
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
  }

  const std::unordered_set<std::uint64_t>& locked_edges() const { return locked; }

private:
  TriMesh& mesh;
  const Topology& topo;
  const FeatureProjector& features;
  const TriMesh& input;
  FeatureConstraints& fc;
  const double h;
  const int nv;
  std::unordered_map<int, int> corner_out; // input corner -> output vertex (-1: none)
  std::unordered_set<std::uint64_t> locked; // output edges along feature lines
};

// Smooth regions: output faces joined across unlocked edges; each component takes the input
// region most of its faces project onto, and a vertex of a component that spans several
// regions the region of most of its own faces (or of its closest input point when far from it).
void assign_regions(const TriMesh& mesh, const Topology& topo, const FeatureProjector& features,
  const std::unordered_set<std::uint64_t>& locked, double h, FeatureConstraints& fc)
{
  const FeatureLines& lines = features.lines();
  const int nv = mesh.num_vertices();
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
}

} // namespace

FeatureConstraints constrain_to_features(TriMesh& mesh, const FeatureProjector& features,
  const ChainOptions& options)
{
  const FeatureLines& lines = features.lines();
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
  const double h = mean_edge_length(mesh, topo);
  const std::vector<int> order = chains_to_reproduce(lines, features.input(), options, h, fc);
  ChainTracer tracer(mesh, topo, features, fc, h);
  // Narrow corridors first, so every path hugs its own line and leaves the vertices near a
  // close parallel line to that line's path; chains without a path are tried again wider.
  std::vector<char> done(lines.chains.size(), 0);
  const double widths[3] = { std::min(0.6, options.corridor), std::min(1.0, options.corridor),
    options.corridor };
  for (int pass = 0; pass < 3; ++pass)
  {
    const bool last_pass = pass == 2;
    for (int c : order)
    {
      if (done[c])
      {
        continue;
      }
      const std::vector<int>& chain = lines.chains[c];
      const int s = tracer.map_corner(chain.front());
      const int t = tracer.map_corner(chain.back());
      const std::vector<int> path = s < 0 || t < 0 || s == t
        ? std::vector<int>()
        : tracer.shortest_path(c, s, t, widths[pass] * h);
      if (path.empty())
      {
        fc.chains_skipped += last_pass;
        continue;
      }
      tracer.place_on_chain(c, tracer.without_chords(path));
      ++fc.chains_found;
      done[c] = 1;
    }
  }
  assign_regions(mesh, topo, features, tracer.locked_edges(), h, fc);
  return fc;
}

} // namespace srmesh
