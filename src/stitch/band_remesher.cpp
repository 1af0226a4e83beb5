#include "stitch/band_remesher.h"

#include "mesh/closest_point.h"
#include "quality/quality.h"
#include "stitch/feature_flips.h"
#include "stitch/mesh_geometry.h"
#include "stitch/boundary.h"
#include "stitch/projection.h"

#include <cmath>
#include <limits>
#include <utility>

namespace srmesh
{

namespace
{

constexpr double kSameSideCos = 0.8660254037844386; // cos 30 deg

Face replaced(Face t, int from, int to)
{
  for (int& v : t)
  {
    if (v == from)
    {
      v = to;
    }
  }
  return t;
}

} // namespace

InputGuard::InputGuard(const std::vector<Vec3>& points, const ClosestPointQuery& input)
  : points_(points)
  , input_(input)
{
}

void InputGuard::inherit(int face, int parent)
{
  if (parent < static_cast<int>(owned_.size()))
  {
    if (face >= static_cast<int>(owned_.size()))
    {
      owned_.resize(face + 1);
    }
    owned_[face] = owned_[parent];
  }
}

void InputGuard::hand_over(int from, const std::vector<int>& to)
{
  if (from >= static_cast<int>(owned_.size()) || owned_[from].empty())
  {
    return;
  }
  for (int f : to)
  {
    if (f >= static_cast<int>(owned_.size()))
    {
      owned_.resize(f + 1);
    }
    owned_[f].insert(owned_[f].end(), owned_[from].begin(), owned_[from].end());
  }
  owned_[from].clear();
}

int InputGuard::folded(const std::array<Vec3, 3>& t) const
{
  return triangle_folded_against(t[0], t[1], t[2], input_) ? 1 : 0;
}

void InputGuard::assign(const TriMesh& mesh, const std::vector<char>& band, double radius)
{
  owned_.assign(mesh.faces.size(), {});
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f)
  {
    const Face& t = mesh.faces[f];
    if (band[t[0]] || band[t[1]] || band[t[2]])
    {
      faces.push_back(f);
    }
  }
  if (faces.empty())
  {
    return;
  }
  const ClosestPointQuery q(mesh, std::move(faces));
  const double r2 = radius * radius;
  for (int i = 0; i < static_cast<int>(points_.size()); ++i)
  {
    const int f = q.closest_within(points_[i], r2).face;
    if (f >= 0)
    {
      owned_[f].push_back(i);
    }
  }
}

bool InputGuard::keeps(const TriMesh& m, const std::vector<int>& old_faces,
  const std::vector<std::array<Vec3, 3>>& new_triangles, double tol, bool same_faces) const
{
  // Folds: with `same_faces` (new_triangles[i] is old_faces[i] moved) a triangle that turns by
  // less than 30 degrees keeps its side of the input, and only the others are looked up.
  int folded_after = 0, folded_before = 0;
  for (std::size_t i = 0; i < new_triangles.size(); ++i)
  {
    const auto& t = new_triangles[i];
    if (same_faces)
    {
      const Face& o = m.faces[old_faces[i]];
      const Vec3 n0 = triangle_normal(m.points[o[0]], m.points[o[1]], m.points[o[2]]);
      const Vec3 n1 = triangle_normal(t[0], t[1], t[2]);
      if (n0.dot(n1) > kSameSideCos * n0.norm() * n1.norm())
      {
        continue;
      }
      folded_before += folded({ m.points[o[0]], m.points[o[1]], m.points[o[2]] });
    }
    folded_after += folded(t);
  }
  if (folded_after > 0 && !same_faces)
  {
    for (int f : old_faces)
    {
      const Face& t = m.faces[f];
      folded_before += folded({ m.points[t[0]], m.points[t[1]], m.points[t[2]] });
    }
  }
  if (folded_after > folded_before)
  {
    return false;
  }
  const double tol2 = tol * tol;
  for (int f : old_faces)
  {
    if (f >= static_cast<int>(owned_.size()))
    {
      continue; // a face made this round owns nothing yet
    }
    for (int i : owned_[f])
    {
      // Kept when a new triangle is within the tolerance, or none of the old ones was nearer
      // than the new ones are (both searches stop at the first triangle that decides).
      const Vec3& p = points_[i];
      double after = std::numeric_limits<double>::infinity();
      for (const auto& t : new_triangles)
      {
        after = std::min(after, (closest_point_on_triangle(p, t[0], t[1], t[2]) - p).squaredNorm());
        if (after <= tol2)
        {
          break;
        }
      }
      if (after <= tol2)
      {
        continue;
      }
      for (int g : old_faces)
      {
        const Face& t = m.faces[g];
        if ((closest_point_on_triangle(p, m.points[t[0]], m.points[t[1]], m.points[t[2]]) - p)
              .squaredNorm() < after)
        {
          return false;
        }
      }
    }
  }
  return true;
}

BandRemesher::BandRemesher(TriMesh& mesh, const FeatureProjector& features, FeatureConstraints& fc,
  const FeatureBandOptions& options, std::vector<int>* face_data, std::vector<double>& target,
  const std::vector<char>* seeds, std::vector<char>* flags,
  InputGuard* guard)
  : em_(mesh)
  , fp_(features)
  , fc_(fc)
  , o_(options)
  , face_data_(face_data)
  , target_(target)
  , flags_(flags)
  , guard_(guard)
{
  for (const auto& e : fc_.line_edges)
  {
    line_.insert(edge_key(e[0], e[1]));
  }
  mark_band(seeds);
}

int BandRemesher::split_long()
{
  TriMesh& m = em_.mesh();
  std::vector<std::pair<double, std::pair<int, int>>> cand;
  for (const Face& t : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && in_band(a) && in_band(b))
      {
        const double ratio = (m.points[a] - m.points[b]).norm() / edge_target(a, b);
        // A boundary edge also when it cuts across the input's rim.
        if (ratio > o_.split_ratio || (boundary_ && em_.boundary(a) && em_.boundary(b) &&
              boundary_edge(a, b) && !near_boundary(m.points[a], m.points[b])))
        {
          cand.push_back({ -ratio, { a, b } });
        }
      }
    }
  }
  std::sort(cand.begin(), cand.end());
  int done = 0;
  for (const auto& c : cand)
  {
    done += split(c.second.first, c.second.second);
  }
  return done;
}

int BandRemesher::collapse_short()
{
  TriMesh& m = em_.mesh();
  std::vector<std::pair<double, std::pair<int, int>>> cand;
  for (int f = 0; f < m.num_faces(); ++f)
  {
    if (!em_.alive(f))
    {
      continue;
    }
    const Face& t = m.faces[f];
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && in_band(a) && in_band(b))
      {
        const double ratio = (m.points[a] - m.points[b]).norm() / edge_target(a, b);
        if (ratio < o_.collapse_ratio)
        {
          cand.push_back({ ratio, { a, b } });
        }
      }
    }
  }
  std::sort(cand.begin(), cand.end());
  int done = 0;
  for (const auto& c : cand)
  {
    const int a = c.second.first, b = c.second.second;
    if (!em_.used(a) || !em_.used(b) || !em_.has_edge(a, b))
    {
      continue;
    }
    if ((m.points[a] - m.points[b]).norm() >= o_.collapse_ratio * edge_target(a, b))
    {
      continue;
    }
    done += collapse(a, b) || collapse(b, a);
  }
  return done;
}

int BandRemesher::flip_valence()
{
  TriMesh& m = em_.mesh();
  int done = 0;
  for (int f = 0; f < m.num_faces(); ++f)
  {
    if (!em_.alive(f))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Face t = m.faces[f];
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && (in_band(a) || in_band(b)) && flip(a, b))
      {
        ++done;
        break; // the face changed
      }
    }
  }
  return done;
}

void BandRemesher::compact()
{
  TriMesh& m = em_.mesh();
  const int nv = m.num_vertices();
  std::vector<int> map(nv, -1);
  int next = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (em_.used(v))
    {
      map[v] = next++;
    }
  }
  TriMesh out;
  out.points.resize(next);
  FeatureConstraints fc = fc_;
  fc.kind.assign(next, FeatureConstraints::Smooth);
  fc.chain.assign(next, -1);
  fc.region.assign(next, -1);
  fc.line_neighbors.assign(next, { -1, -1 });
  fc.corner_position.assign(next, Vec3::Zero());
  std::vector<double> target(next, 0.0);
  std::vector<char> flags(flags_ ? next : 0, 0);
  for (int v = 0; v < nv; ++v)
  {
    const int w = map[v];
    if (w < 0)
    {
      continue;
    }
    out.points[w] = m.points[v];
    fc.kind[w] = fc_.kind[v];
    fc.chain[w] = fc_.chain[v];
    fc.region[w] = fc_.region[v];
    for (int k = 0; k < 2; ++k)
    {
      const int x = fc_.line_neighbors[v][k];
      fc.line_neighbors[w][k] = x >= 0 ? map[x] : -1;
    }
    fc.corner_position[w] = fc_.corner_position[v];
    target[w] = target_[v];
    if (flags_)
    {
      flags[w] = (*flags_)[v];
    }
  }
  std::vector<int> data;
  for (int f = 0; f < m.num_faces(); ++f)
  {
    if (em_.alive(f))
    {
      const Face& t = m.faces[f];
      out.faces.push_back({ map[t[0]], map[t[1]], map[t[2]] });
      if (face_data_)
      {
        data.push_back((*face_data_)[f]);
      }
    }
  }
  fc.line_edges.clear();
  for (std::uint64_t e : line_)
  {
    const int a = map[e & 0xffffffffu], b = map[e >> 32];
    if (a >= 0 && b >= 0)
    {
      fc.line_edges.push_back({ std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(fc.line_edges.begin(), fc.line_edges.end());
  m = std::move(out);
  fc_ = std::move(fc);
  target_ = std::move(target);
  if (flags_)
  {
    *flags_ = std::move(flags);
  }
  if (face_data_)
  {
    *face_data_ = std::move(data);
  }
}

void BandRemesher::mark_band(const std::vector<char>* seeds)
{
  const TriMesh& m = em_.mesh();
  const int nv = m.num_vertices();
  band_.assign(nv, 0);
  std::vector<int> front, next, nb;
  for (int v = 0; v < nv; ++v)
  {
    if (em_.used(v) && (seeds ? (*seeds)[v] != 0 : constrained(v)))
    {
      band_[v] = 1;
      front.push_back(v);
    }
  }
  for (int r = 0; r < o_.rings; ++r)
  {
    next.clear();
    for (int v : front)
    {
      em_.neighbors(v, nb);
      for (int w : nb)
      {
        if (!band_[w])
        {
          band_[w] = 1;
          next.push_back(w);
        }
      }
    }
    front.swap(next);
  }
}

void BandRemesher::relink(int z, int from, int to)
{
  if (fc_.kind[z] != FeatureConstraints::OnLine)
  {
    return;
  }
  for (int& w : fc_.line_neighbors[z])
  {
    if (w == from)
    {
      w = to;
    }
  }
}

int BandRemesher::region_between(int a, int b, const Vec3& p) const
{
  for (int v : { a, b })
  {
    if (!constrained(v) && fc_.region[v] >= 0)
    {
      return fc_.region[v];
    }
  }
  if (fp_.lines().face_region.empty())
  {
    return -1;
  }
  int face = -1;
  fp_.onto_region(-1, p, nullptr, &face);
  return face >= 0 ? fp_.lines().face_region[face] : -1;
}

double rim_tolerance(const FeatureBandOptions& options, const SurfaceProjector& surface)
{
  return options.boundary_tolerance * bounding_box_diagonal(surface.surface().points);
}

void BandRemesher::edit_boundary(const SurfaceProjector& surface, const InputRim& rim,
  double tolerance)
{
  if (o_.boundary_edits && surface.has_boundary())
  {
    boundary_ = &surface;
    rim_ = &rim;
    boundary_tolerance_ = tolerance;
  }
}

bool BandRemesher::over_input(const std::array<Vec3, 3>& t) const
{
  for (const Vec3& x : { Vec3((t[0] + t[1] + t[2]) / 3.0), Vec3(0.5 * (t[0] + t[1])),
         Vec3(0.5 * (t[1] + t[2])), Vec3(0.5 * (t[2] + t[0])) })
  {
    if ((boundary_->onto_surface(x).point - x).norm() > boundary_tolerance_)
    {
      return false;
    }
  }
  return true;
}

bool BandRemesher::near_boundary(const Vec3& p, const Vec3& q) const
{
  return boundary_edge_distance(*boundary_, p, q) <= boundary_tolerance_;
}

bool BandRemesher::boundary_edge(int a, int b) const
{
  int faces[2];
  return em_.edge_faces(a, b, faces) == 1;
}

int BandRemesher::boundary_loop_size(int x, int limit) const
{
  thread_local std::vector<int> nb; // no allocation per call (the finishes run on two threads)
  int prev = -1, cur = x, count = 0;
  do
  {
    em_.neighbors(cur, nb);
    int ends[2] = { -1, -1 };
    int found = 0;
    for (int w : nb)
    {
      if (boundary_edge(cur, w))
      {
        if (found < 2)
        {
          ends[found] = w;
        }
        ++found;
      }
    }
    if (found != 2)
    {
      return 0;
    }
    const int next = ends[0] != prev ? ends[0] : ends[1];
    prev = cur;
    cur = next;
    ++count;
  } while (cur != x && count < limit);
  return count;
}

bool BandRemesher::split_boundary(int a, int b)
{
  TriMesh& m = em_.mesh();
  int c = -1;
  int f = em_.directed_face(a, b, &c);
  if (f < 0)
  {
    std::swap(a, b);
    f = em_.directed_face(a, b, &c);
  }
  if (f < 0 || line_.count(edge_key(a, b)))
  {
    return false;
  }
  const Vec3 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c];
  const int far = rim_->farthest_vertex(pa, pb, boundary_tolerance_);
  const Vec3 p = far >= 0 ? boundary_->surface().points[far]
                          : boundary_->onto_boundary(0.5 * (pa + pb));
  const Vec3 nf = triangle_normal(pa, pb, pc);
  // A split onto the rim may make a sliver: the band's flips and relaxation see to it, and
  // the shape comes first.
  const double before = far >= 0 ? 0.0 : face_min_angle(m, m.faces[f]);
  for (const std::array<Vec3, 3>& t : { std::array<Vec3, 3>{ pa, p, pc },
         std::array<Vec3, 3>{ p, pb, pc } })
  {
    const double after = triangle_min_angle(t[0], t[1], t[2]);
    if (triangle_normal(t[0], t[1], t[2]).dot(nf) <= 0 ||
      (after < o_.collapse_min_angle && after < before))
    {
      return false;
    }
  }
  const int v = em_.add_vertex(p, true);
  fc_.kind.push_back(FeatureConstraints::Smooth);
  fc_.chain.push_back(-1);
  fc_.region.push_back(region_between(a, b, p));
  fc_.line_neighbors.push_back({ -1, -1 });
  fc_.corner_position.push_back(Vec3::Zero());
  target_.push_back(edge_target(a, b));
  band_.push_back(1);
  if (flags_)
  {
    flags_->push_back(0);
  }
  const Face tf = m.faces[f];
  em_.set_face(f, replaced(tf, b, v));
  const int f2 = em_.add_face(replaced(tf, a, v));
  if (guard_)
  {
    guard_->inherit(f2, f);
  }
  if (face_data_)
  {
    face_data_->push_back((*face_data_)[f]);
  }
  return true;
}

bool BandRemesher::split(int a, int b)
{
  TriMesh& m = em_.mesh();
  if (boundary_ && boundary_edge(a, b))
  {
    return split_boundary(a, b);
  }
  int c = -1, d = -1;
  const int f = em_.directed_face(a, b, &c);
  const int g = em_.directed_face(b, a, &d);
  if (f < 0 || g < 0 || c == d)
  {
    return false;
  }
  const bool is_line = line_.count(edge_key(a, b)) > 0;
  const Vec3 mid = 0.5 * (m.points[a] + m.points[b]);
  Vec3 p;
  int chain = -1, region = -1;
  if (is_line)
  {
    chain = fc_.chain[a] >= 0 ? fc_.chain[a] : fc_.chain[b];
    if (chain < 0)
    {
      return false; // an edge between two corners: no chain to put the vertex on
    }
    p = fp_.onto_chain(chain, mid);
  }
  else
  {
    region = region_between(a, b, mid);
    p = fp_.onto_region(region, mid);
  }
  // The four new triangles must face the way the two old ones did, and may not be slivers
  // worse than the old ones (splitting the long edge of a flat triangle puts the new vertex
  // next to its apex).
  const Vec3 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c], &pd = m.points[d];
  const Vec3 nf = triangle_normal(pa, pb, pc);
  const Vec3 ng = triangle_normal(pb, pa, pd);
  const std::array<std::array<Vec3, 3>, 4> halves = { { { pa, p, pc }, { p, pb, pc },
    { pb, p, pd }, { p, pa, pd } } };
  const double before = std::min(face_min_angle(m, m.faces[f]), face_min_angle(m, m.faces[g]));
  for (int k = 0; k < 4; ++k)
  {
    const std::array<Vec3, 3>& t = halves[k];
    const double after = triangle_min_angle(t[0], t[1], t[2]);
    if (triangle_normal(t[0], t[1], t[2]).dot(k < 2 ? nf : ng) <= 0 ||
      (after < o_.collapse_min_angle && after < before))
    {
      return false;
    }
  }
  const int v = em_.add_vertex(p);
  fc_.kind.push_back(is_line ? FeatureConstraints::OnLine : FeatureConstraints::Smooth);
  fc_.chain.push_back(chain);
  fc_.region.push_back(region);
  fc_.line_neighbors.push_back(is_line ? std::array<int, 2>{ a, b } : std::array<int, 2>{ -1, -1 });
  fc_.corner_position.push_back(Vec3::Zero());
  target_.push_back(edge_target(a, b));
  band_.push_back(1);
  if (flags_)
  {
    flags_->push_back(0);
  }
  const Face tf = m.faces[f], tg = m.faces[g];
  em_.set_face(f, replaced(tf, b, v));
  const int f2 = em_.add_face(replaced(tf, a, v));
  em_.set_face(g, replaced(tg, a, v));
  const int g2 = em_.add_face(replaced(tg, b, v));
  if (guard_)
  {
    guard_->inherit(f2, f);
    guard_->inherit(g2, g);
  }
  if (face_data_)
  {
    face_data_->push_back((*face_data_)[f]);
    face_data_->push_back((*face_data_)[g]);
  }
  if (is_line)
  {
    line_.erase(edge_key(a, b));
    line_.insert(edge_key(a, v));
    line_.insert(edge_key(v, b));
    relink(a, b, v);
    relink(b, a, v);
  }
  return true;
}

bool BandRemesher::collapse(int x, int y)
{
  TriMesh& m = em_.mesh();
  const bool bx = em_.boundary(x), by = em_.boundary(y);
  if (fc_.kind[x] == FeatureConstraints::Corner || ((bx || by) && !boundary_))
  {
    return false;
  }
  // With boundary edits: an interior vertex onto a boundary one, or a boundary vertex along a
  // boundary edge of a loop of four vertices or more; never off the boundary or across it.
  const bool along = bx && by;
  if ((bx && !by) || (bx && constrained(x)) ||
    (along && (!boundary_edge(x, y) || boundary_loop_size(x, 4) < 4)))
  {
    return false;
  }
  int other = -1;
  if (fc_.kind[x] == FeatureConstraints::OnLine)
  {
    // Only along its own line, onto a line neighbour.
    const auto& ln = fc_.line_neighbors[x];
    if (!line_.count(edge_key(x, y)) || (ln[0] != y && ln[1] != y))
    {
      return false;
    }
    other = ln[0] == y ? ln[1] : ln[0];
    if (other < 0 || other == y || line_.count(edge_key(y, other)))
    {
      return false;
    }
  }
  else if (!constrained(y) && fc_.region[x] >= 0 && fc_.region[y] >= 0 &&
    fc_.region[x] != fc_.region[y])
  {
    return false;
  }
  int c = -1, d = -1;
  const bool fxy = em_.directed_face(x, y, &c) >= 0, fyx = em_.directed_face(y, x, &d) >= 0;
  if (along ? fxy == fyx : (!fxy || !fyx || c == d))
  {
    return false;
  }
  // Link condition: x and y share exactly the opposite vertices (one along the boundary).
  em_.neighbors(x, nx_);
  em_.neighbors(y, ny_);
  int common = 0;
  for (int w : nx_)
  {
    common += std::find(ny_.begin(), ny_.end(), w) != ny_.end();
  }
  if (common != (along ? 1 : 2))
  {
    return false;
  }
  const int vx = static_cast<int>(nx_.size()), vy = static_cast<int>(ny_.size());
  auto min_valence = [&](int v) { return constrained(v) || (boundary_ && em_.boundary(v)) ? 3 : 4; };
  auto keeps_valence = [&](int v) { return v < 0 || em_.valence(v) - 1 >= min_valence(v); };
  if (vx + vy - common - 2 > 9 || !keeps_valence(c) || !keeps_valence(d))
  {
    return false;
  }
  const Vec3& py = m.points[y];
  for (int w : nx_)
  {
    if (w != y && (m.points[w] - py).norm() > o_.split_ratio * edge_target(w, y))
    {
      return false; // would make an edge to split again
    }
    if (along && w != y && boundary_edge(x, w) && !near_boundary(m.points[w], py))
    {
      return false; // the new boundary edge would cut across the input's rim
    }
  }
  for (int f : em_.faces_of(x))
  {
    const Face& t = m.faces[f];
    if (t[0] == y || t[1] == y || t[2] == y)
    {
      continue;
    }
    const Face u = replaced(t, x, y);
    const Vec3 n0 = triangle_normal(m.points[t[0]], m.points[t[1]], m.points[t[2]]);
    const Vec3 n1 = triangle_normal(m.points[u[0]], m.points[u[1]], m.points[u[2]]);
    if (n1.dot(n0) <= 0.5 * n0.norm() * n1.norm())
    {
      return false;
    }
    const double after = face_min_angle(m, u);
    if (after < o_.collapse_min_angle && after < face_min_angle(m, t))
    {
      return false;
    }
  }
  const std::vector<int> faces = em_.faces_of(x);
  if (bx || by)
  {
    for (int f : faces)
    {
      const Face u = replaced(m.faces[f], x, y);
      if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2] &&
        !over_input({ m.points[u[0]], m.points[u[1]], m.points[u[2]] }))
      {
        return false;
      }
    }
  }
  if (guard_)
  {
    std::vector<std::array<Vec3, 3>> after;
    for (int f : faces)
    {
      const Face u = replaced(m.faces[f], x, y);
      if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2])
      {
        after.push_back({ m.points[u[0]], m.points[u[1]], m.points[u[2]] });
      }
    }
    // Along the boundary the input's rim stays as near as split_far_boundary_edges wants it.
    const double tol = o_.guard_tolerance * edge_target(x, y);
    if (!guard_->keeps(m, faces, after, along ? std::min(tol, boundary_tolerance_) : tol))
    {
      return false;
    }
  }
  std::vector<int> killed, kept;
  for (int f : faces)
  {
    const Face& t = m.faces[f];
    if (t[0] == y || t[1] == y || t[2] == y)
    {
      em_.kill_face(f);
      killed.push_back(f);
    }
    else
    {
      em_.set_face(f, replaced(t, x, y));
      kept.push_back(f);
    }
  }
  if (guard_)
  {
    for (int f : killed)
    {
      guard_->hand_over(f, kept);
    }
  }
  if (other >= 0)
  {
    line_.erase(edge_key(x, y));
    line_.erase(edge_key(x, other));
    line_.insert(edge_key(y, other));
    relink(y, x, other);
    relink(other, x, y);
  }
  fc_.kind[x] = FeatureConstraints::Smooth;
  fc_.chain[x] = -1;
  fc_.line_neighbors[x] = { -1, -1 };
  return true;
}

bool BandRemesher::flip(int a, int b)
{
  TriMesh& m = em_.mesh();
  if (line_.count(edge_key(a, b)) || ((em_.boundary(a) || em_.boundary(b)) && !boundary_))
  {
    return false;
  }
  int c = -1, d = -1;
  const int f = em_.directed_face(a, b, &c);
  const int g = em_.directed_face(b, a, &d);
  if (f < 0 || g < 0 || c == d || em_.has_edge(c, d))
  {
    return false;
  }
  const int va = em_.valence(a), vb = em_.valence(b), vc = em_.valence(c), vd = em_.valence(d);
  auto min_valence = [&](int v) { return constrained(v) || em_.boundary(v) ? 3 : 4; };
  if (va - 1 < min_valence(a) || vb - 1 < min_valence(b))
  {
    return false;
  }
  // Valence deviation from 6 (4 on the boundary); corners have no ideal valence.
  auto dev = [&](int v, int val) {
    if (fc_.kind[v] == FeatureConstraints::Corner)
    {
      return 0;
    }
    const int ideal = em_.boundary(v) ? 4 : 6;
    return (val - ideal) * (val - ideal);
  };
  const int before = dev(a, va) + dev(b, vb) + dev(c, vc) + dev(d, vd);
  const int after = dev(a, va - 1) + dev(b, vb - 1) + dev(c, vc + 1) + dev(d, vd + 1);
  if (after >= before)
  {
    return false;
  }
  const Vec3 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c], &pd = m.points[d];
  const bool near_line = constrained(a) || constrained(b) || constrained(c) || constrained(d);
  if (!flip_keeps_facing(pa, pb, pc, pd, near_line ? kNearLineFlatness : 0.0))
  {
    return false;
  }
  const FlipAngles q = flip_angles(pa, pb, pc, pd);
  if (q.after < std::min(q.before, o_.flip_min_angle))
  {
    return false;
  }
  if (boundary_ && (em_.boundary(a) || em_.boundary(b) || em_.boundary(c) || em_.boundary(d)) &&
    (!over_input({ pa, pd, pc }) || !over_input({ pd, pb, pc })))
  {
    return false;
  }
  if (guard_ && !guard_->keeps(m, { f, g }, { { pa, pd, pc }, { pd, pb, pc } },
                  o_.flip_guard_tolerance * edge_target(a, b)))
  {
    return false;
  }
  em_.flip(f, g, a, b, c, d);
  return true;
}

BandRound BandRemesher::run_round(int flip_passes)
{
  BandRound r;
  r.splits = split_long();
  r.collapses = collapse_short();
  for (int pass = 0; pass < flip_passes; ++pass)
  {
    const int n = flip_valence();
    r.flips += n;
    if (n == 0)
    {
      break;
    }
  }
  return r;
}

} // namespace srmesh
