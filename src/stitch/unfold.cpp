#include "stitch/unfold.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/edit_mesh.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <limits>

namespace srmesh
{

namespace
{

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
    , in_around_(mesh.faces.size(), 0)
  {
  }

  // One round: the sheets of `folded` faces, then the vertices of folded faces one by one;
  // returns the moves kept.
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
        moves += move_vertex(v);
      }
    }
    return moves;
  }

private:
  struct Shape
  {
    Vec3 normal;
    double min_angle;
    bool folded; ///< folded against the input
  };

  // The folded faces joined through shared vertices form sheets; each sheet's movable vertices
  // move together onto their facing projections. Returns the moves kept.
  int move_sheets(const std::vector<char>& folded)
  {
    const int nf = mesh_.num_faces();
    std::vector<char> in_sheet(nf, 0), in_verts(mesh_.points.size(), 0);
    std::vector<int> stack, verts, moved;
    std::vector<Vec3> targets;
    int moves = 0;
    for (int seed = 0; seed < nf; ++seed)
    {
      if (!folded[seed] || in_sheet[seed])
      {
        continue;
      }
      verts.clear();
      stack.assign(1, seed);
      in_sheet[seed] = 1;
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
            if (folded[*g] && !in_sheet[*g])
            {
              in_sheet[*g] = 1;
              stack.push_back(*g);
            }
          }
        }
      }
      std::sort(verts.begin(), verts.end());
      moved.clear();
      targets.clear();
      for (int v : verts)
      {
        in_verts[v] = 0;
        Vec3 p;
        if (movable(v) && facing_target(v, false, p))
        {
          moved.push_back(v);
          targets.push_back(p);
        }
      }
      if (!moved.empty() && try_moves(moved, targets, nullptr, false))
      {
        moves += static_cast<int>(moved.size());
      }
    }
    return moves;
  }

  // v onto its facing projection, else onto its neighbours' centroid projected the same way
  // (which untangles a triangle turned over against its ring).
  bool move_vertex(int v)
  {
    Vec3 ring = Vec3::Zero();
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      ring += face_normal(mesh_, mesh_.faces[*f]);
    }
    const std::vector<int> one{ v };
    Vec3 target;
    return (facing_target(v, false, target) && try_moves(one, { target }, &ring, false)) ||
      (facing_target(v, true, target) && try_moves(one, { target }, &ring, true));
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

  // Face t still faces the way it did, or, when it was folded and `ring` is given, the way the
  // ring of the moved vertex faces (a triangle turned over against its ring turns back); its
  // smallest angle holds.
  bool keeps_shape(const Face& t, const Shape& was, const Vec3* ring) const
  {
    const Vec3 n = face_normal(mesh_, t);
    const bool facing = was.folded && ring ? n.dot(*ring) > 0.0 : n.dot(was.normal) > 0.0;
    return facing && face_min_angle(mesh_, t) >= std::min(o_.min_angle, was.min_angle);
  }

  // With `keep_point` (one vertex), the point the vertex leaves must stay within
  // o_.keep_ratio mean edges of its triangles: a move towards the centroid may not cut a tip off.
  bool keeps_point(int v, const Vec3& old) const
  {
    double d2 = std::numeric_limits<double>::infinity(), edge_sum = 0;
    int edges = 0;
    for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
    {
      const Face& t = mesh_.faces[*f];
      const Vec3 &a = mesh_.points[t[0]], &b = mesh_.points[t[1]], &c = mesh_.points[t[2]];
      d2 = std::min(d2, (closest_point_on_triangle(old, a, b, c) - old).squaredNorm());
      for (int w : t)
      {
        if (w != v)
        {
          edge_sum += (mesh_.points[w] - mesh_.points[v]).norm();
          ++edges;
        }
      }
    }
    const double keep = o_.keep_ratio * edge_sum / std::max(1, edges);
    return d2 <= keep * keep;
  }

  // Moves `moved` to `targets` at once; undone unless the faces around them fold less, every
  // one keeps its shape (keeps_shape with `ring`) and, with `keep_point`, keeps_point holds for
  // the one moved vertex. Returns whether the moves stay.
  bool try_moves(const std::vector<int>& moved, const std::vector<Vec3>& targets,
    const Vec3* ring, bool keep_point)
  {
    around_.clear();
    for (int v : moved)
    {
      for (const int* f = topo_.vertex_faces_begin(v); f != topo_.vertex_faces_end(v); ++f)
      {
        if (!in_around_[*f])
        {
          in_around_[*f] = 1;
          around_.push_back(*f);
        }
      }
    }
    before_.clear();
    int folded_before = 0;
    for (int f : around_)
    {
      const Face& t = mesh_.faces[f];
      const bool folded = face_folded_against(mesh_, f, query_);
      before_.push_back({ face_normal(mesh_, t), face_min_angle(mesh_, t), folded });
      folded_before += folded;
      in_around_[f] = 0;
    }
    old_.resize(moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      old_[i] = mesh_.points[moved[i]];
      mesh_.points[moved[i]] = targets[i];
    }
    int folded_after = 0;
    bool ok = true;
    for (std::size_t i = 0; ok && i < around_.size(); ++i)
    {
      ok = keeps_shape(mesh_.faces[around_[i]], before_[i], ring);
      folded_after += ok && face_folded_against(mesh_, around_[i], query_);
    }
    ok = ok && (!keep_point || keeps_point(moved[0], old_[0]));
    if (!ok || folded_after >= folded_before)
    {
      for (std::size_t i = 0; i < moved.size(); ++i)
      {
        mesh_.points[moved[i]] = old_[i];
      }
      return false;
    }
    return true;
  }

  TriMesh& mesh_;
  const ClosestPointQuery& query_;
  Topology topo_;
  const std::vector<char>* fixed_;
  const UnfoldOptions& o_;
  std::vector<char> in_around_; ///< per face: listed in around_ (cleared after each try)
  std::vector<int> around_;     ///< the faces of the vertices a try moves
  std::vector<Shape> before_;   ///< their shape before it
  std::vector<Vec3> old_;       ///< the moved vertices' positions before it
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

int flip_folded_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const std::vector<char>* fixed, const FoldFlipOptions& options)
{
  const ClosestPointQuery& query = surface.surface_query();
  if (options.passes <= 0 || mesh.faces.empty() || query.empty())
  {
    return 0;
  }
  std::vector<char> folded = folded_triangles(mesh, query, 1);
  if (count_folded(folded) == 0)
  {
    return 0;
  }
  const double max_error = options.max_edge_error * bounding_box_diagonal(query.mesh().points);
  EdgeMesh em(mesh);
  int flips = 0;
  for (int pass = 0; pass < options.passes; ++pass)
  {
    int done = 0;
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      if (!folded[f] || !em.alive(f))
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const Face t = mesh.faces[f];
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        int g = -1, d = -1;
        if ((fixed && (*fixed)[a] && (*fixed)[b]) || !em.opposite(f, a, b, g, d) ||
          em.has_edge(c, d))
        {
          continue;
        }
        const auto min_valence = [&](int v) { return em.boundary(v) ? 3 : 4; };
        if (em.valence(a) - 1 < min_valence(a) || em.valence(b) - 1 < min_valence(b))
        {
          continue;
        }
        const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c],
                   &pd = mesh.points[d];
        const int before = folded[f] + folded[g];
        const int after = triangle_folded_against(pa, pd, pc, query) +
          triangle_folded_against(pd, pb, pc, query);
        const Vec3 n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);
        const FlipAngles q = flip_angles(pa, pb, pc, pd);
        if (after >= before || n1.dot(n2) <= 0 || q.after < std::min(q.before, options.min_angle))
        {
          continue;
        }
        if (max_error > 0 && edge_distance(surface, pc, pd) >
              std::max(max_error, edge_distance(surface, pa, pb)))
        {
          continue;
        }
        em.flip(f, g, a, b, c, d);
        folded[f] = static_cast<char>(triangle_folded_against(pa, pd, pc, query));
        folded[g] = static_cast<char>(triangle_folded_against(pd, pb, pc, query));
        ++done;
        break;
      }
    }
    flips += done;
    if (done == 0)
    {
      break;
    }
  }
  return flips;
}

} // namespace srmesh
