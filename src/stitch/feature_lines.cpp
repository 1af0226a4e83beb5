#include "stitch/feature_lines.h"

#include "mesh/topology.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_set>

namespace srmesh
{

namespace
{

// The feature edges (interior edges whose faces' normals differ by more than the angle whose
// cosine is `cos_limit`) as feature neighbours of every vertex, and the smooth regions (faces
// joined across the other edges).
std::vector<std::vector<int>> find_feature_edges(const TriMesh& mesh, const Topology& topo,
  double cos_limit, FeatureLines& lines)
{
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<Vec3> normals(nf);
  for (int f = 0; f < nf; ++f)
  {
    normals[f] = unit_normal(mesh, mesh.faces[f]);
  }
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
  return fadj;
}

// Feature corners: feature valence != 2, on the boundary, or a turn sharper than
// `corner_degrees`.
void mark_corners(const TriMesh& mesh, const Topology& topo,
  const std::vector<std::vector<int>>& fadj, double corner_degrees, FeatureLines& lines)
{
  const int nv = mesh.num_vertices();
  lines.corner.assign(nv, 0);
  const double cos_turn = std::cos(corner_degrees * kStitchPi / 180.0);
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
}

// Chains from corner to corner along the feature edges; closed loops without a corner are cut
// into three chains at arc-length thirds (whose ends become corners).
void trace_chains(const TriMesh& mesh, const std::vector<std::vector<int>>& fadj,
  FeatureLines& lines)
{
  const int nv = mesh.num_vertices();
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
  const double cos_limit = std::cos(angle_degrees * kStitchPi / 180.0);
  const std::vector<std::vector<int>> fadj = find_feature_edges(mesh, topo, cos_limit, lines);
  mark_corners(mesh, topo, fadj, corner_degrees, lines);
  trace_chains(mesh, fadj, lines);
  return lines;
}

} // namespace srmesh
