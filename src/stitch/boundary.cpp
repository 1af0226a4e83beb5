#include "stitch/boundary.h"

#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/edit_mesh.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srmesh
{

namespace
{

// Moves apex c of face f onto the rim point `rim` when every other triangle of c keeps its
// orientation and a smallest angle of min(min_angle, its angle before); false (and c stays)
// otherwise. A point within 1e-9 of the rim is there already.
bool apex_onto_rim(TriMesh& mesh, const Topology& topo, int f, int c, const Vec3& rim,
  double min_angle)
{
  const Vec3 old = mesh.points[c];
  if ((rim - old).norm() <= 1e-9 * std::max(1.0, old.norm()))
  {
    return true;
  }
  std::vector<Vec3> normal;
  std::vector<double> angle;
  for (const int* g = topo.vertex_faces_begin(c); g != topo.vertex_faces_end(c); ++g)
  {
    normal.push_back(face_normal(mesh, mesh.faces[*g]));
    angle.push_back(face_min_angle(mesh, mesh.faces[*g]));
  }
  mesh.points[c] = rim;
  int k = 0;
  for (const int* g = topo.vertex_faces_begin(c); g != topo.vertex_faces_end(c); ++g, ++k)
  {
    if (*g == f)
    {
      continue;
    }
    if (face_normal(mesh, mesh.faces[*g]).dot(normal[k]) <= 0 ||
      face_min_angle(mesh, mesh.faces[*g]) < std::min(min_angle, angle[k]))
    {
      mesh.points[c] = old;
      return false;
    }
  }
  return true;
}

// A move of an apex onto the rim may not leave one of its other triangles with a smallest angle
// under this (degrees) that was larger before: on a rim whose holes are a few edges long the
// apex can land on the line of two rim vertices and flatten their triangle.
constexpr double kAbsorbMinAngle = 1.0;

} // namespace

int absorb_boundary_apexes(TriMesh& mesh, const SurfaceProjector& surface,
  const BoundaryApexOptions& options, std::vector<int>* face_data)
{
  if (!surface.has_boundary() || mesh.faces.empty())
  {
    return 0;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  const double cos_limit = std::cos(options.min_apex_angle * kStitchPi / 180.0);
  int dropped_total = 0;
  for (int pass = 0; pass < options.passes; ++pass)
  {
    const Topology topo(mesh);
    std::vector<char> touched(mesh.points.size(), 0);
    std::vector<char> drop(mesh.faces.size(), 0);
    int dropped = 0;
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      const Face& t = mesh.faces[f];
      // An ear: a boundary vertex x with this face only, almost on the segment between its two
      // neighbours, whose edge is interior. The face goes, and x with it.
      for (int k = 0; k < 3 && !drop[f]; ++k)
      {
        const int x = t[k], b = t[(k + 1) % 3], a = t[(k + 2) % 3];
        if (topo.vertex_face_count(x) != 1 || touched[a] || touched[b] || touched[x] ||
          topo.is_boundary_edge(topo.face_edge(f, (k + 1) % 3)))
        {
          continue;
        }
        const Vec3 u = (mesh.points[a] - mesh.points[x]).normalized();
        const Vec3 w = (mesh.points[b] - mesh.points[x]).normalized();
        if (u.dot(w) <= cos_limit)
        {
          drop[f] = 1;
          touched[a] = touched[b] = touched[x] = 1;
          ++dropped;
        }
      }
      for (int k = 0; k < 3 && !drop[f]; ++k)
      {
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        const int e = topo.face_edge(f, k);
        if (!topo.is_boundary_edge(e) || topo.is_boundary_vertex(c) ||
          topo.vertex_face_count(c) < 4 || touched[a] || touched[b] || touched[c])
        {
          continue;
        }
        const Vec3 u = (mesh.points[a] - mesh.points[c]).normalized();
        const Vec3 w = (mesh.points[b] - mesh.points[c]).normalized();
        if (u.dot(w) > cos_limit)
        {
          continue;
        }
        bool ok = false;
        const Vec3 p = surface.onto_boundary(mesh.points[c], &ok);
        // The apex's other triangles keep their orientation and do not become flat.
        if (!ok || !apex_onto_rim(mesh, topo, f, c, p, kAbsorbMinAngle))
        {
          continue;
        }
        drop[f] = 1;
        touched[a] = touched[b] = touched[c] = 1;
        ++dropped;
        break;
      }
    }
    if (dropped == 0)
    {
      break;
    }
    remove_faces(mesh, drop, face_data);
    dropped_total += dropped;
  }
  if (dropped_total > 0)
  {
    remove_unused_vertices(mesh); // ears leave their tip unused
  }
  return dropped_total;
}


InputRim::InputRim(const SurfaceProjector& surface)
  : surface_(surface)
  , input_(surface.surface())
  , loops_(Topology(input_).boundary_loops())
  , where_(input_.points.size(), { -1, -1 })
{
  double length = 0;
  int count = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t l = 0; l < loops_.size(); ++l)
  {
    const std::vector<int>& loop = loops_[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      where_[loop[i]] = { static_cast<int>(l), static_cast<int>(i) };
      const Vec3& p = input_.points[loop[i]];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      length += (input_.points[loop[(i + 1) % loop.size()]] - p).norm();
      ++count;
    }
  }
  if (count == 0)
  {
    return;
  }
  // Cells of the mean rim edge (at least a millionth of the rim's box, at most 2^20 a side).
  const double extent = (hi - lo).maxCoeff();
  cell_ = std::max({ length / count, 1e-6 * extent, extent / (1 << 20), 1e-300 });
  origin_ = lo;
  int order = 0;
  for (const std::vector<int>& loop : loops_)
  {
    for (int v : loop)
    {
      grid_[cell_key(cell_of(input_.points[v]))].push_back({ order++, v });
    }
  }
  cells_ = ((hi - lo) / cell_).cast<int>() + Eigen::Vector3i::Ones();
}

Eigen::Vector3i InputRim::cell_of(const Vec3& p) const
{
  return ((p - origin_) / cell_).array().floor().cast<int>();
}

std::uint64_t InputRim::cell_key(const Eigen::Vector3i& c)
{
  const auto u = [](int x) { return static_cast<std::uint64_t>(x + (1 << 20)) & 0x1fffffu; };
  return (u(c.x()) << 42) | (u(c.y()) << 21) | u(c.z());
}

int InputRim::farthest_vertex(const Vec3& pa, const Vec3& pb, double tau) const
{
  const int ia = nearest_loop_vertex(pa), ib = nearest_loop_vertex(pb);
  if (ia < 0 || ib < 0 || ia == ib || where_[ia].first != where_[ib].first)
  {
    return -1;
  }
  const std::vector<int>& loop = loops_[where_[ia].first];
  const int n = static_cast<int>(loop.size());
  const int forward = (where_[ib].second - where_[ia].second + n) % n;
  const int step = forward <= n - forward ? 1 : n - 1;
  const int count = std::min(forward, n - forward);
  int far = -1;
  double far_d = tau;
  for (int i = 1, j = (where_[ia].second + step) % n; i < count; ++i, j = (j + step) % n)
  {
    const double d = segment_distance(input_.points[loop[j]], pa, pb);
    if (d > far_d)
    {
      far_d = d;
      far = loop[j];
    }
  }
  return far;
}

int InputRim::nearest_loop_vertex(const Vec3& p) const
{
  const Vec3 q = surface_.onto_boundary(p);
  if (grid_.empty())
  {
    return -1;
  }
  // Shells of cells around q's cell, until no unvisited cell can hold a vertex as near as the
  // best (cells of shell r + 1 are at least r cells away). Among equally near vertices the
  // first in loop order wins.
  const Eigen::Vector3i c = cell_of(q);
  int best = -1, best_order = std::numeric_limits<int>::max();
  double best_d = std::numeric_limits<double>::infinity();
  int max_r = 1; // the farthest cell of the grid from c
  for (int k = 0; k < 3; ++k)
  {
    max_r = std::max({ max_r, std::abs(c[k]), std::abs(cells_[k] - 1 - c[k]) });
  }
  for (int r = 0; r <= max_r; ++r)
  {
    for (int dx = -r; dx <= r; ++dx)
    {
      for (int dy = -r; dy <= r; ++dy)
      {
        // The shell's cells only: all of a column on its sides, its two ends inside them.
        const bool side = std::abs(dx) == r || std::abs(dy) == r;
        for (int dz = -r; dz <= r; dz += side || r == 0 ? 1 : 2 * r)
        {
          const auto it = grid_.find(cell_key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid_.end())
          {
            continue;
          }
          for (const auto& [order, v] : it->second)
          {
            const double d = (input_.points[v] - q).squaredNorm();
            if (d < best_d || (d == best_d && order < best_order))
            {
              best_d = d;
              best = v;
              best_order = order;
            }
          }
        }
      }
    }
    if (best >= 0 && best_d < (r * cell_) * (r * cell_))
    {
      break;
    }
  }
  return best;
}

double InputRim::segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}


int split_far_boundary_edges(TriMesh& mesh, const SurfaceProjector& surface,
  const HoleChordOptions& options, std::vector<int>* face_data)
{
  const double threshold = options.threshold, min_angle = options.min_angle;
  const int passes = options.passes;
  if (threshold <= 0 || passes <= 0 || mesh.faces.empty() || !surface.has_boundary())
  {
    return 0;
  }
  if (face_data && face_data->size() != mesh.faces.size())
  {
    face_data = nullptr;
  }
  const TriMesh& input = surface.surface();
  const double tau = threshold * bounding_box_diagonal(input.points);
  const InputRim rim(surface);
  int splits = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    const Topology topo(mesh);
    const int faces_before = mesh.num_faces();
    std::vector<char> drop(faces_before, 0), dropped(mesh.points.size(), 0);
    std::vector<char> split(mesh.points.size(), 0); ///< vertices of faces split in this pass
    int done = 0;
    for (int f = 0; f < faces_before; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!topo.is_boundary_edge(topo.face_edge(f, k)) || dropped[mesh.faces[f][0]] ||
          dropped[mesh.faces[f][1]] || dropped[mesh.faces[f][2]])
        {
          continue;
        }
        const Face t = mesh.faces[f];
        const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        const Vec3 pa = mesh.points[a], pb = mesh.points[b], pc = mesh.points[c];
        const Vec3 mid = 0.5 * (pa + pb);
        if ((surface.onto_boundary(mid) - mid).norm() <= tau)
        {
          continue;
        }
        // The centroid over the hole: farther than tau from the input, which lies beside it
        // (more than 45 degrees from the triangle's normal; under a curved part of the input
        // it lies along the normal). The triangle covers part of the hole whichever arc the
        // chord cuts off (a chord near a diameter of a small hole). It goes, its apex onto the
        // rim, unless a split of this pass changed the apex's faces.
        const Vec3 centroid = (pa + pb + pc) / 3.0;
        const Vec3 to_input = surface.onto_surface(centroid).point - centroid;
        const Vec3 normal = triangle_normal(pa, pb, pc);
        if (!topo.is_boundary_vertex(c) && !dropped[c] && !split[c] && to_input.norm() > tau &&
          std::abs(to_input.dot(normal)) < std::sqrt(0.5) * to_input.norm() * normal.norm() &&
          apex_onto_rim(mesh, topo, f, c, surface.onto_boundary(pc), min_angle))
        {
          drop[f] = 1;
          dropped[a] = dropped[b] = dropped[c] = 1;
          ++done;
          break;
        }
        const int far = rim.farthest_vertex(pa, pb, tau);
        if (far < 0)
        {
          continue;
        }
        const Vec3 m = input.points[far];
        if ((m - pc).norm() <= 1e-3 * tau)
        {
          // The apex already lies on that boundary point: the triangle covers part of the hole
          // and goes (the apex joins the boundary: one face and one edge fewer, Euler
          // characteristic and loops kept), unless the apex is on the boundary already.
          if (!topo.is_boundary_vertex(c) && !dropped[c])
          {
            drop[f] = 1;
            dropped[a] = dropped[b] = dropped[c] = 1;
            ++done;
            break;
          }
          continue;
        }
        if (triangle_min_angle(pa, m, pc) < min_angle || triangle_min_angle(m, pb, pc) < min_angle)
        {
          continue;
        }
        // Both halves face the way the triangle did.
        const Vec3 n0 = (pb - pa).cross(pc - pa);
        if ((m - pa).cross(pc - pa).dot(n0) <= 0 || (pb - m).cross(pc - m).dot(n0) <= 0)
        {
          continue;
        }
        const int v = mesh.num_vertices();
        mesh.points.push_back(m);
        split[a] = split[b] = split[c] = 1;
        mesh.faces[f] = { a, v, c };
        mesh.faces.push_back({ v, b, c });
        if (face_data)
        {
          face_data->push_back((*face_data)[f]);
        }
        ++done;
        break; // one edge per face and pass
      }
    }
    remove_faces(mesh, drop, face_data);
    splits += done;
    if (done == 0)
    {
      break;
    }
  }
  return splits;
}


} // namespace srmesh
