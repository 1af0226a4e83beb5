#include "stitch/unfold.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <limits>

namespace srmesh
{

namespace
{

// Whether face `t` of `mesh` is folded against the surface of `query` (as folded_triangles()).
bool is_folded(const TriMesh& mesh, const Face& t, const ClosestPointQuery& query)
{
  const Vec3 n = face_normal(mesh, t);
  if (n.squaredNorm() == 0.0)
  {
    return false;
  }
  const Vec3 centroid = (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]]) / 3.0;
  const TriMesh& ref = query.mesh();
  return n.dot(face_normal(ref, ref.faces[query.closest(centroid).face])) < 0.0;
}

class Unfolder
{
public:
  Unfolder(TriMesh& mesh, const ClosestPointQuery& query, const std::vector<char>* fixed,
    const UnfoldOptions& options)
    : mesh_(mesh)
    , query_(query)
    , topo_(mesh)
    , fixed_(fixed)
    , o_(options)
  {
  }

  // One round over the vertices of the folded faces; returns the moves kept.
  int round(const std::vector<char>& folded)
  {
    std::vector<char> candidate(mesh_.points.size(), 0);
    for (int f = 0; f < mesh_.num_faces(); ++f)
    {
      if (folded[f])
      {
        for (int v : mesh_.faces[f])
        {
          candidate[v] = 1;
        }
      }
    }
    int moves = move_sheets(folded);
    for (int v = 0; v < static_cast<int>(candidate.size()); ++v)
    {
      if (candidate[v] && movable(v))
      {
        moves += try_move(v);
      }
    }
    return moves;
  }

private:
  // The folded faces joined through shared vertices form sheets; each sheet's movable vertices
  // move together, kept when the sheet's faces and their neighbours fold less. Returns the
  // moves kept.
  int move_sheets(const std::vector<char>& folded)
  {
    const int nf = mesh_.num_faces();
    std::vector<int> sheet(nf, -1);
    std::vector<int> stack, verts;
    std::vector<char> in_verts(mesh_.points.size(), 0), in_faces(nf, 0);
    int moves = 0;
    for (int seed = 0; seed < nf; ++seed)
    {
      if (!folded[seed] || sheet[seed] >= 0)
      {
        continue;
      }
      verts.clear();
      stack.assign(1, seed);
      sheet[seed] = seed;
      while (!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        for (int v : mesh_.faces[f])
        {
          if (!in_verts[v])
          {
            in_verts[v] = 1;
            verts.push_back(v);
          }
          for (const int* g = topo_.vertex_faces_begin(v); g != topo_.vertex_faces_end(v); ++g)
          {
            if (folded[*g] && sheet[*g] < 0)
            {
              sheet[*g] = seed;
              stack.push_back(*g);
            }
          }
        }
      }
      std::sort(verts.begin(), verts.end());
      moves += move_together(verts, in_faces);
      for (int v : verts)
      {
        in_verts[v] = 0;
      }
    }
    return moves;
  }

  // Moves `verts` (the movable ones) at once onto their facing projections; undone unless
  // the faces around them fold less, none turns over and their angles hold.
  int move_together(const std::vector<int>& verts, std::vector<char>& in_faces)
  {
    std::vector<int> moved;
    std::vector<Vec3> target;
    for (int v : verts)
    {
      Vec3 p;
      if (movable(v) && facing_target(v, false, p))
      {
        moved.push_back(v);
        target.push_back(p);
      }
    }
    if (moved.empty())
    {
      return 0;
    }
    std::vector<int> around;
    for (int v : moved)
    {
      for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
      {
        if (!in_faces[*f])
        {
          in_faces[*f] = 1;
          around.push_back(*f);
        }
      }
    }
    before_.clear();
    int folded_before = 0;
    for (int f : around)
    {
      const Face& t = mesh_.faces[f];
      const bool folded = is_folded(mesh_, t, query_);
      before_.push_back({ face_normal(mesh_, t), face_min_angle(mesh_, t), folded });
      folded_before += folded;
      in_faces[f] = 0;
    }
    std::vector<Vec3> old(moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      old[i] = mesh_.points[moved[i]];
      mesh_.points[moved[i]] = target[i];
    }
    int folded_after = 0;
    bool ok = true;
    for (std::size_t i = 0; ok && i < around.size(); ++i)
    {
      const Face& t = mesh_.faces[around[i]];
      ok = keeps_shape(t, before_[i]);
      folded_after += ok && is_folded(mesh_, t, query_);
    }
    if (!ok || folded_after >= folded_before)
    {
      for (std::size_t i = 0; i < moved.size(); ++i)
      {
        mesh_.points[moved[i]] = old[i];
      }
      return 0;
    }
    return static_cast<int>(moved.size());
  }

  bool movable(int v) const
  {
    return topo_.is_used(v) && !topo_.is_boundary_vertex(v) &&
      !(fixed_ && v < static_cast<int>(fixed_->size()) && (*fixed_)[v]);
  }

  // The nearest input point to `from` (v itself, or the centroid of its neighbours) among the
  // input triangles facing like v's triangles, within max_move mean edges of v.
  bool facing_target(int v, bool from_centroid, Vec3& target) const
  {
    Vec3 normal = Vec3::Zero();
    Vec3 centroid = Vec3::Zero();
    double edge_sum = 0;
    int edges = 0;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      const Face& t = mesh_.faces[*f];
      normal += face_normal(mesh_, t);
      for (int w : t)
      {
        if (w != v)
        {
          edge_sum += (mesh_.points[w] - mesh_.points[v]).norm();
          centroid += mesh_.points[w];
          ++edges;
        }
      }
    }
    if (normal.squaredNorm() == 0.0 || edges == 0)
    {
      return false;
    }
    const Vec3 from = from_centroid ? Vec3(centroid / edges) : mesh_.points[v];
    const ClosestPointQuery::Hit hit = query_.closest_facing(from, normal);
    const double reach = o_.max_move * edge_sum / edges;
    if (hit.face < 0 || (hit.point - mesh_.points[v]).squaredNorm() > reach * reach)
    {
      return false;
    }
    target = hit.point;
    return true;
  }

  struct Shape
  {
    Vec3 normal;
    double min_angle;
    bool folded; ///< folded against the input
  };

  // Face t still faces the way it did, or, when it was folded and `ring` is given, the way the
  // ring of the moved vertex faces (a triangle turned over against its ring turns back); its
  // smallest angle holds.
  bool keeps_shape(const Face& t, const Shape& was, const Vec3* ring = nullptr) const
  {
    const Vec3 n = face_normal(mesh_, t);
    const bool facing = was.folded && ring ? n.dot(*ring) > 0.0 : n.dot(was.normal) > 0.0;
    return facing && face_min_angle(mesh_, t) >= std::min(o_.min_angle, was.min_angle);
  }

  // Tries v's facing projection, then its neighbours' centroid projected the same way (which
  // untangles a triangle turned over against its ring).
  bool try_move(int v)
  {
    Vec3 target;
    return (facing_target(v, false, target) && try_move_to(v, target, false)) ||
      (facing_target(v, true, target) && try_move_to(v, target, true));
  }

  // With `keep_point`, the point v leaves must stay within o_.keep_ratio mean edges of its
  // triangles: a move towards the centroid may not cut a tip off.
  bool try_move_to(int v, const Vec3& target, bool keep_point)
  {
    const int* begin = topo_.vertex_faces_begin(v);
    const int* end = topo_.vertex_faces_end(v);
    const Vec3 old = mesh_.points[v];
    before_.clear();
    int folded_before = 0;
    Vec3 ring = Vec3::Zero();
    for (const int* f = begin; f != end; ++f)
    {
      const Face& t = mesh_.faces[*f];
      ring += face_normal(mesh_, t);
      const bool folded = is_folded(mesh_, t, query_);
      before_.push_back({ face_normal(mesh_, t), face_min_angle(mesh_, t), folded });
      folded_before += folded;
    }
    mesh_.points[v] = target;
    int folded_after = 0;
    bool ok = true;
    for (const int* f = begin; ok && f != end; ++f)
    {
      const Face& t = mesh_.faces[*f];
      ok = keeps_shape(t, before_[f - begin], &ring);
      folded_after += ok && is_folded(mesh_, t, query_);
    }
    if (ok && keep_point)
    {
      double d2 = std::numeric_limits<double>::infinity(), edge_sum = 0;
      int edges = 0;
      for (const int* f = begin; f != end; ++f)
      {
        const Face& t = mesh_.faces[*f];
        const Vec3 &a = mesh_.points[t[0]], &b = mesh_.points[t[1]], &c = mesh_.points[t[2]];
        d2 = std::min(d2, (closest_point_on_triangle(old, a, b, c) - old).squaredNorm());
        for (int w : t)
        {
          if (w != v)
          {
            edge_sum += (mesh_.points[w] - target).norm();
            ++edges;
          }
        }
      }
      const double keep = o_.keep_ratio * edge_sum / std::max(1, edges);
      ok = d2 <= keep * keep;
    }
    if (!ok || folded_after >= folded_before)
    {
      mesh_.points[v] = old;
      return false;
    }
    return true;
  }


  TriMesh& mesh_;
  const ClosestPointQuery& query_;
  Topology topo_;
  const std::vector<char>* fixed_;
  const UnfoldOptions& o_;
  std::vector<Shape> before_;
};

} // namespace

UnfoldResult unfold_against_input(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed, const UnfoldOptions& options)
{
  UnfoldResult result;
  const ClosestPointQuery& query = surface.surface_query();
  if (mesh.faces.empty() || query.empty())
  {
    return result;
  }
  std::vector<char> folded = folded_triangles(mesh, query, 1);
  result.folded_before = result.folded_after = count_folded(folded);
  if (result.folded_before == 0 || options.rounds <= 0)
  {
    return result;
  }
  Unfolder unfolder(mesh, query, fixed, options);
  for (int r = 0; r < options.rounds; ++r)
  {
    const int moves = unfolder.round(folded);
    result.moves += moves;
    folded = folded_triangles(mesh, query, 1);
    result.folded_after = count_folded(folded);
    if (moves == 0 || result.folded_after == 0)
    {
      break;
    }
  }
  return result;
}

} // namespace srmesh
