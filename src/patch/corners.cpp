// Corners of the layout: the input closed by one virtual vertex per boundary loop, the type III
// faces of the closed mesh grouped into corner clusters, and the corner placed for each cluster.
#include "patch/patch_builder_internal.h"

#include <numeric>
#include <string>

namespace srmesh
{
namespace patch_internal
{

// The input closed by one virtual vertex per boundary loop (label num_segments_ + loop), and
// the type III faces of the closed mesh in clusters.
void PatchBuilder::extend_mesh()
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
  close_boundary_loops(loops);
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
  cluster_type3_faces();
}

// Closes each boundary loop by a cap: a virtual vertex at the loop's centroid, labelled
// num_segments_ + loop, and one triangle per loop edge, oriented against the edge's face.
void PatchBuilder::close_boundary_loops(const std::vector<std::vector<int>>& loops)
{
  const Topology& topo = topo_;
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
}

// Face types in the closed mesh and clusters of touching type III faces (each face its own
// cluster unless options.cluster_corners).
void PatchBuilder::cluster_type3_faces()
{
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

// The corner of type III cluster cl, made on first use (corners are numbered in the order the
// contours meet them).
int PatchBuilder::corner_of_cluster(int cl)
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

// The faces of cluster cl (all clusters' lists built on first use).
const std::vector<int>& PatchBuilder::cluster_faces(int cl)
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

} // namespace patch_internal
} // namespace srmesh
