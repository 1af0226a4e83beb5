// Test-only segmentations (the real one is src/segment): farthest-point sites and a multi-source
// Dijkstra (graph-geodesic) nearest-site labelling, with disconnected pieces of a segment given to
// a neighbour so every segment is connected. Header-only, for tests and benchmarks.
#pragma once

#include "mesh/topology.h"
#include "segment/segmentation.h"

#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace srmesh
{
namespace test
{

/// Multi-source Dijkstra over the edges from `sources`; fills dist and (optionally) label.
inline void dijkstra(const TriMesh& mesh, const Topology& topo, const std::vector<int>& sources,
  std::vector<double>& dist, std::vector<int>& label, bool reset = true)
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  if (reset)
  {
    dist.assign(mesh.points.size(), std::numeric_limits<double>::infinity());
    label.assign(mesh.points.size(), -1);
  }
  for (size_t i = 0; i < sources.size(); ++i)
  {
    dist[sources[i]] = 0.0;
    label[sources[i]] = static_cast<int>(i);
    heap.push({ 0.0, sources[i] });
  }
  while (!heap.empty())
  {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v])
    {
      continue;
    }
    for (const int* n = topo.neighbors_begin(v); n != topo.neighbors_end(v); ++n)
    {
      const double nd = d + (mesh.points[*n] - mesh.points[v]).norm();
      if (nd < dist[*n])
      {
        dist[*n] = nd;
        label[*n] = label[v];
        heap.push({ nd, *n });
      }
    }
  }
}

/// Segment count whose vertex-induced subcomplex is not a disk (V - E + F != 1 or disconnected).
inline int count_non_disks(const TriMesh& mesh, const std::vector<int>& label, int segments)
{
  Topology topo(mesh);
  std::vector<int> v(segments, 0), e(segments, 0), f(segments, 0);
  for (int i = 0; i < mesh.num_vertices(); ++i)
  {
    if (label[i] >= 0)
    {
      ++v[label[i]];
    }
  }
  for (int i = 0; i < topo.num_edges(); ++i)
  {
    const auto& ev = topo.edge_vertices(i);
    if (label[ev[0]] == label[ev[1]] && label[ev[0]] >= 0)
    {
      ++e[label[ev[0]]];
    }
  }
  for (const Face& t : mesh.faces)
  {
    if (label[t[0]] == label[t[1]] && label[t[1]] == label[t[2]])
    {
      ++f[label[t[0]]];
    }
  }
  int bad = 0;
  for (int s = 0; s < segments; ++s)
  {
    bad += (v[s] - e[s] + f[s] != 1) ? 1 : 0;
  }
  return bad;
}

/// Farthest-point sites (first = vertex `first`) and a graph-geodesic nearest-site labelling.
inline Segmentation dijkstra_segmentation(const TriMesh& mesh, int sites, int first = 0)
{
  Topology topo(mesh);
  Segmentation seg;
  std::vector<double> dist;
  std::vector<int> label;
  std::vector<int> src = { first };
  dijkstra(mesh, topo, src, dist, label);
  while (static_cast<int>(src.size()) < sites)
  {
    int far = -1;
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (topo.is_used(v) && (far < 0 || dist[v] > dist[far]))
      {
        far = v;
      }
    }
    src.push_back(far);
    // Incremental update of the distance from the new site only (labels recomputed below).
    std::vector<int> one = { far };
    std::vector<int> scratch = label;
    dijkstra(mesh, topo, one, dist, scratch, false);
  }
  dijkstra(mesh, topo, src, dist, label);
  // Connectivity repair: vertices not connected to their site through their own segment go to
  // a neighbouring segment; repeat until stable.
  for (int round = 0; round < 20; ++round)
  {
    std::vector<char> reach(mesh.points.size(), 0);
    std::vector<int> stack(src.begin(), src.end());
    for (int s : src)
    {
      reach[s] = 1;
    }
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (const int* n = topo.neighbors_begin(v); n != topo.neighbors_end(v); ++n)
      {
        if (!reach[*n] && label[*n] == label[v])
        {
          reach[*n] = 1;
          stack.push_back(*n);
        }
      }
    }
    bool changed = false;
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (topo.is_used(v) && !reach[v])
      {
        for (const int* n = topo.neighbors_begin(v); n != topo.neighbors_end(v); ++n)
        {
          if (reach[*n])
          {
            label[v] = label[*n];
            changed = true;
            break;
          }
        }
      }
    }
    if (!changed)
    {
      break;
    }
  }
  seg.sites = src;
  seg.label = label;
  seg.distance.assign(mesh.points.size(), 0.0);
  std::vector<double> d2;
  std::vector<int> l2;
  dijkstra(mesh, topo, src, d2, l2);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    seg.distance[v] = (l2[v] == label[v]) ? d2[v] : d2[v] * 1.0001;
  }
  return seg;
}

} // namespace test
} // namespace srmesh
