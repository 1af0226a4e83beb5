// build_patches: the input checks and the builder's steps (see patch_builder_internal.h for
// the files that hold them).
#include "patch/patch_builder.h"

#include "patch/patch_builder_internal.h"

#include <string>

namespace srmesh
{
namespace patch_internal
{

PatchBuilder::PatchBuilder(const TriMesh& mesh, const Topology& topo, const Segmentation& seg,
  const PatchOptions& options, AsyncClosestPointQuery& query)
  : mesh_(mesh)
  , topo_(topo)
  , seg_(seg)
  , options_(options)
  , async_query_(query)
{
}

// The builder's steps: close the mesh and find the corners, trace the contours into arcs,
// contract short arcs, add corners by the median rule, assemble and check the layout.
PatchLayout PatchBuilder::run()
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

namespace
{

// The options in range and the segmentation of the mesh's size, with at least two segments and
// every site in its own segment.
void check_inputs(const TriMesh& mesh, const Segmentation& seg, const PatchOptions& options)
{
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
}

// The Segmentation invariant: every segment's vertex-induced subcomplex is a disk
// (V - E + F = 1) and every used vertex has a valid label.
void check_segments_are_disks(const TriMesh& mesh, const Topology& topo, const Segmentation& seg)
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

} // namespace
} // namespace patch_internal

PatchLayout build_patches(const TriMesh& mesh, const Segmentation& seg, const PatchOptions& options)
{
  using namespace patch_internal;
  validate_mesh(mesh);
  check_inputs(mesh, seg, options);
  // The closest-point tree is built on a second thread meanwhile.
  AsyncClosestPointQuery query(mesh);
  const Topology topo(mesh);
  check_segments_are_disks(mesh, topo, seg);
  PatchBuilder builder(mesh, topo, seg, options, query);
  return builder.run();
}

} // namespace srmesh
