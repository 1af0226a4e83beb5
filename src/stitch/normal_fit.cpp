#include "stitch/normal_fit.h"

#include "mesh/closest_point.h"
#include "mesh/threads.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{

namespace
{

struct Sample
{
  Vec3 point;
  double weight; ///< the input area it stands for
};

// The input's vertices and, for its triangles larger than `large_area`, their centroids: a
// vertex stands for a third of its small triangles' area and a sixth of its large ones', a
// centroid for half its triangle's area, so the samples weigh the input's whole area.
std::vector<Sample> input_samples(const TriMesh& input, double large_area)
{
  std::vector<double> vertex_area(input.points.size(), 0.0);
  std::vector<Sample> samples;
  for (const Face& f : input.faces)
  {
    const double area = 0.5 * face_normal(input, f).norm();
    const bool large = area > large_area;
    for (int v : f)
    {
      vertex_area[v] += area / (large ? 6.0 : 3.0);
    }
    if (large)
    {
      samples.push_back({ (input.points[f[0]] + input.points[f[1]] + input.points[f[2]]) / 3.0,
        0.5 * area });
    }
  }
  for (std::size_t v = 0; v < input.points.size(); ++v)
  {
    if (vertex_area[v] > 0)
    {
      samples.push_back({ input.points[v], vertex_area[v] });
    }
  }
  return samples;
}

// An eighth of the mean area of the triangles of `mesh`.
double eighth_of_mean_area(const TriMesh& mesh)
{
  double area = 0;
  for (const Face& f : mesh.faces)
  {
    area += 0.5 * face_normal(mesh, f).norm();
  }
  return area / (8.0 * std::max<std::size_t>(1, mesh.faces.size()));
}

class NormalFitter
{
public:
  NormalFitter(TriMesh& mesh, const SurfaceProjector& surface, const std::vector<char>* fixed,
    const NormalFitOptions& options)
    : mesh_(mesh)
    , surface_(surface)
    , topo_(mesh)
    , o_(options)
    , samples_(input_samples(surface.surface(), eighth_of_mean_area(mesh)))
  {
    movable_.assign(mesh.points.size(), 0);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      movable_[v] = topo_.is_used(v) && !topo_.is_boundary_vertex(v) &&
        !(fixed && v < static_cast<int>(fixed->size()) && (*fixed)[v]);
    }
  }

  // One round: every movable vertex towards its offset (clamped; half of it when the whole is
  // refused); returns the moves kept.
  int round(NormalFitResult& result)
  {
    const std::vector<double> offset = offsets();
    const std::vector<double> edge = mean_edge_lengths();
    int moves = 0;
    for (int v = 0; v < mesh_.num_vertices(); ++v)
    {
      if (!movable_[v] || normal_[v].squaredNorm() == 0.0)
      {
        continue;
      }
      const double limit = o_.max_move * edge[v];
      const double t = std::clamp(offset[v], -limit, limit);
      if (std::abs(t) < o_.min_move * edge[v])
      {
        continue;
      }
      if (try_move(v, t * normal_[v]) || try_move(v, 0.5 * t * normal_[v]))
      {
        ++moves;
      }
      else
      {
        ++result.refused;
      }
    }
    return moves;
  }

private:
  // The offset of every vertex along its normal: the weighted mean of the residuals that pull
  // it (input samples through the output triangle nearest to them, by barycentric weight; the
  // vertex's own distance to the input).
  std::vector<double> offsets()
  {
    const int nv = mesh_.num_vertices();
    std::vector<Vec3> face_unit(mesh_.faces.size());
    std::vector<double> vertex_area(nv, 0.0);
    normal_.assign(nv, Vec3::Zero());
    for (int f = 0; f < mesh_.num_faces(); ++f)
    {
      const Vec3 n = face_normal(mesh_, mesh_.faces[f]);
      const double len = n.norm();
      face_unit[f] = len > 0 ? Vec3(n / len) : Vec3::Zero();
      for (int v : mesh_.faces[f])
      {
        normal_[v] += n;
        vertex_area[v] += len / 6.0;
      }
    }
    for (Vec3& n : normal_)
    {
      const double len = n.norm();
      n = len > 0 ? Vec3(n / len) : Vec3::Zero();
    }
    // The queries run on the workers, a block of samples at a time; the sums are made in
    // sample order, so the offsets do not depend on the number of threads.
    const ClosestPointQuery output(mesh_);
    const std::size_t block = 1 << 16;
    std::vector<ClosestPointQuery::Hit> hits(std::min(block, samples_.size()));
    std::vector<double> num(nv, 0.0), den(nv, 0.0);
    const int threads = std::max(1, o_.threads);
    for (std::size_t begin = 0; begin < samples_.size(); begin += block)
    {
      const std::size_t end = std::min(samples_.size(), begin + block);
      {
        ThreadGroup pool;
        for (int t = 0; t < threads; ++t)
        {
          pool.run([&, t] {
            for (std::size_t i = begin + t; i < end; i += threads)
            {
              hits[i - begin] = output.closest(samples_[i].point);
            }
          });
        }
        pool.join();
      }
      for (std::size_t i = begin; i < end; ++i)
      {
        const Sample& s = samples_[i];
        const ClosestPointQuery::Hit& hit = hits[i - begin];
        if (hit.face < 0)
        {
          continue; // no finite distance (a non-finite point): nothing to pull
        }
        const double r = (s.point - hit.point).dot(face_unit[hit.face]);
        const Face& t = mesh_.faces[hit.face];
        for (int k = 0; k < 3; ++k)
        {
          num[t[k]] += s.weight * hit.bary[k] * r;
          den[t[k]] += s.weight * hit.bary[k];
        }
      }
    }
    std::vector<double> offset(nv, 0.0);
    for (int v = 0; v < nv; ++v)
    {
      if (!movable_[v])
      {
        continue;
      }
      const Vec3 own = surface_.onto_surface(mesh_.points[v]).point;
      const double w = o_.output_weight * vertex_area[v];
      const double total = den[v] + w;
      offset[v] = total > 0 ? (num[v] + w * (own - mesh_.points[v]).dot(normal_[v])) / total : 0.0;
    }
    return offset;
  }

  std::vector<double> mean_edge_lengths() const
  {
    std::vector<double> edge(mesh_.points.size(), 0.0);
    for (int v = 0; v < mesh_.num_vertices(); ++v)
    {
      int n = 0;
      for (const int* w = topo_.neighbors_begin(v); w != topo_.neighbors_end(v); ++w, ++n)
      {
        edge[v] += (mesh_.points[*w] - mesh_.points[v]).norm();
      }
      edge[v] /= std::max(1, n);
    }
    return edge;
  }

  // Moves v by `d` when none of its triangles turns by more than 60 degrees, falls under
  // min(min_angle, its angle before) or folds against the input unless it was folded before;
  // else undoes it.
  bool try_move(int v, const Vec3& d)
  {
    const Vec3 old = mesh_.points[v];
    std::vector<Vec3> normal_before;
    std::vector<double> angle_before;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      normal_before.push_back(face_normal(mesh_, mesh_.faces[*f]));
      angle_before.push_back(face_min_angle(mesh_, mesh_.faces[*f]));
    }
    mesh_.points[v] = old + d;
    const double cos_turn = 0.5;
    std::vector<int> folded_after;
    int k = 0;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f, ++k)
    {
      const Vec3 n = face_normal(mesh_, mesh_.faces[*f]);
      if (!(n.dot(normal_before[k]) > cos_turn * n.norm() * normal_before[k].norm()) ||
        face_min_angle(mesh_, mesh_.faces[*f]) < std::min(o_.min_angle, angle_before[k]))
      {
        mesh_.points[v] = old;
        return false;
      }
      if (face_folded_against(mesh_, *f, surface_.surface_query()))
      {
        folded_after.push_back(*f);
      }
    }
    mesh_.points[v] = old;
    for (int f : folded_after)
    {
      if (!face_folded_against(mesh_, f, surface_.surface_query()))
      {
        return false;
      }
    }
    mesh_.points[v] = old + d;
    return true;
  }

  TriMesh& mesh_;
  const SurfaceProjector& surface_;
  const Topology topo_;
  const NormalFitOptions& o_;
  const std::vector<Sample> samples_;
  std::vector<char> movable_;
  std::vector<Vec3> normal_; ///< unit vertex normals of the round (area-weighted)
};

} // namespace

NormalFitResult fit_along_normals(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed, const NormalFitOptions& options)
{
  if (options.rounds < 0)
  {
    throw InvalidParameter("normal fit rounds must be >= 0");
  }
  if (!(options.output_weight >= 0) || !(options.max_move >= 0))
  {
    throw InvalidParameter("normal fit output weight and largest move must be >= 0");
  }
  NormalFitResult result;
  if (options.rounds == 0 || mesh.faces.empty() || surface.surface().faces.empty())
  {
    return result;
  }
  NormalFitter fitter(mesh, surface, fixed, options);
  for (int i = 0; i < options.rounds; ++i)
  {
    const int moves = fitter.round(result);
    result.moves += moves;
    if (moves == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace srmesh
