#include "compare/cvt_clustering.h"

#include <algorithm>
#include <set>

namespace srmesh
{

TriMesh cvt_clustering_mesh(const TriMesh& mesh, const Segmentation& seg)
{
  const int m = static_cast<int>(seg.sites.size());
  if (seg.label.size() != mesh.points.size() || m == 0)
  {
    throw InvalidInput("segmentation does not match the mesh");
  }
  // Cluster centroids (area-free: vertex average), as vertex clustering does.
  std::vector<Vec3> sum(m, Vec3::Zero());
  std::vector<int> count(m, 0);
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const int l = seg.label[v];
    if (l >= 0 && l < m)
    {
      sum[l] += mesh.points[v];
      ++count[l];
    }
  }
  TriMesh out;
  out.points.resize(m);
  for (int i = 0; i < m; ++i)
  {
    out.points[i] = count[i] ? Vec3(sum[i] / count[i]) : mesh.points[seg.sites[i]];
  }
  std::set<std::array<int, 3>> seen;
  for (const Face& f : mesh.faces)
  {
    const int a = seg.label[f[0]], b = seg.label[f[1]], c = seg.label[f[2]];
    if (a < 0 || b < 0 || c < 0 || a == b || b == c || a == c)
    {
      continue;
    }
    std::array<int, 3> key = { a, b, c };
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
    {
      out.faces.push_back({ a, b, c });
    }
  }
  return out;
}

} // namespace srmesh
