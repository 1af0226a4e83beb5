// Components: faces joined through glued edges; components smaller than the minimum are
// dropped (the largest is always kept), and the output is compacted.
#include "clean/clean_internal.h"

#include <algorithm>
#include <functional>

namespace srmesh
{
namespace clean_internal
{

int glued_components(const std::vector<int>& mate, int nf, std::vector<int>& comp)
{
  int ncomp = 0;
  MinUnionFind uf(nf);
  for (int s = 0; s < 3 * nf; ++s)
  {
    if (mate[s] >= 0)
    {
      uf.unite(s / 3, mate[s] / 3);
    }
  }
  comp.assign(nf, -1);
  std::vector<int> label(nf, -1);
  for (int f = 0; f < nf; ++f)
  {
    const int root = uf.find(f);
    if (label[root] < 0)
    {
      label[root] = ncomp++;
    }
    comp[f] = label[root];
  }
  return ncomp;
}

std::vector<char> kept_components(
  const std::vector<int>& comp, int num_components, int min_faces, CleanResult& r)
{
  const int ncomp = num_components;
  std::vector<int> size(ncomp, 0);
  for (int c : comp)
  {
    ++size[c];
  }
  const int largest =
    static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<char> keep_comp(ncomp, 1);
  for (int c = 0; c < ncomp; ++c)
  {
    if (c != largest && size[c] < min_faces)
    {
      keep_comp[c] = 0;
      ++r.small_components_removed;
      r.small_component_faces_removed += size[c];
    }
    else
    {
      r.component_sizes.push_back(size[c]);
    }
  }
  std::sort(r.component_sizes.begin(), r.component_sizes.end(), std::greater<int>());
  return keep_comp;
}

void compact_output(const FanMesh& fans, const std::vector<char>& keep_comp,
  const std::vector<int>& comp, const std::vector<int>& fmap, int nv, CleanResult& r)
{
  const TriMesh& out = fans.mesh;
  const std::vector<int>& copy_of = fans.copy_of;
  const int nf = out.num_faces();
  std::vector<int> new_id(out.points.size(), -1);
  for (int f = 0; f < nf; ++f)
  {
    if (keep_comp[comp[f]])
    {
      for (int v : out.faces[f])
      {
        new_id[v] = 0;
      }
    }
  }
  int next = 0;
  r.mesh.points.reserve(out.points.size());
  r.vertex_map.reserve(out.points.size());
  r.mesh.faces.reserve(nf);
  r.face_map.reserve(nf);
  for (std::size_t v = 0; v < new_id.size(); ++v)
  {
    if (new_id[v] == 0)
    {
      new_id[v] = next++;
      r.mesh.points.push_back(out.points[v]);
      r.vertex_map.push_back(static_cast<int>(v) < nv ? static_cast<int>(v) : copy_of[v - nv]);
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    if (keep_comp[comp[f]])
    {
      const Face& o = out.faces[f];
      r.mesh.faces.push_back({ new_id[o[0]], new_id[o[1]], new_id[o[2]] });
      r.face_map.push_back(fmap[f]);
    }
  }
  // Copies that survived, minus originals that lost all their faces to a split elsewhere.
  {
    std::vector<char> orig_used(nv, 0);
    int distinct = 0;
    for (int v : r.vertex_map)
    {
      if (!orig_used[v])
      {
        orig_used[v] = 1;
        ++distinct;
      }
    }
    r.vertices_added_by_splitting = static_cast<int>(r.vertex_map.size()) - distinct;
  }
}

} // namespace clean_internal
} // namespace srmesh
