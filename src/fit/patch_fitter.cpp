// The SDM fit of one patch (paper 3.2): the segment normalised, the patch fan Loop-refined with
// its boundary fixed on the arc fits, interior control points started as a membrane and moved
// by squared-distance-minimisation steps while the fit error falls.
#include "fit/subdivision_fit_internal.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace srmesh
{
namespace fit_internal
{
namespace
{

// The patch fan (centre 0, corners 1..n, corners infinitely sharp) refined L times.
Refiner fan_refiner(int n, int L)
{
  std::vector<int> vpf(n, 3), fv;
  std::vector<int> sharp;
  for (int i = 0; i < n; ++i)
  {
    fv.push_back(0);
    fv.push_back(1 + i);
    fv.push_back(1 + (i + 1) % n);
    sharp.push_back(1 + i);
  }
  Refiner refiner = make_refiner(
    vpf, fv, n + 1, sharp, Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER, L);
  return refiner;
}

// Dyadic barycentric coordinates of the level-L vertices of patch s's fan (fan vertex 0 is the
// centre, 1 + i the corner0 of side i): every vertex child keeps its parent's weights and every
// edge child gets the mean of its edge's, in integers summing to 2^L.
std::vector<BaseCoordinate> base_coordinates(
  const Far::TopologyRefiner& refiner, const PatchLayout& layout, int s, int L)
{
  const Patch& patch = layout.patches[s];
  const int n = static_cast<int>(patch.sides.size());
  std::vector<int> control(n + 1);
  control[0] = layout.center_vertex(s);
  for (int i = 0; i < n; ++i)
  {
    control[1 + i] = layout.corner_vertex(patch.sides[i].corner0);
  }
  // Per vertex: up to three (fan vertex, weight) pairs.
  using Weights = std::array<std::pair<int, int>, 3>;
  const Weights none{ { { -1, 0 }, { -1, 0 }, { -1, 0 } } };
  std::vector<Weights> w(n + 1, none);
  for (int v = 0; v <= n; ++v)
  {
    w[v][0] = { v, 1 << L };
  }
  for (int l = 0; l < L; ++l)
  {
    const Far::TopologyLevel& lev = refiner.GetLevel(l);
    std::vector<Weights> next(refiner.GetLevel(l + 1).GetNumVertices(), none);
    for (int v = 0; v < lev.GetNumVertices(); ++v)
    {
      next[lev.GetVertexChildVertex(v)] = w[v];
    }
    for (int e = 0; e < lev.GetNumEdges(); ++e)
    {
      const auto ev = lev.GetEdgeVertices(e);
      std::map<int, int> sum;
      for (const int end : { ev[0], ev[1] })
      {
        for (const auto& [fan_vertex, weight] : w[end])
        {
          if (fan_vertex >= 0)
          {
            sum[fan_vertex] += weight;
          }
        }
      }
      if (sum.size() > 3)
      {
        throw ProcessingError("fit_submeshes: a refined edge of patch " + std::to_string(s) +
          " spans more than one fan triangle");
      }
      Weights& mid = next[lev.GetEdgeChildVertex(e)];
      int k = 0;
      for (const auto& [fan_vertex, weight] : sum)
      {
        mid[k++] = { fan_vertex, weight / 2 };
      }
    }
    w.swap(next);
  }
  std::vector<BaseCoordinate> base(w.size());
  for (std::size_t v = 0; v < w.size(); ++v)
  {
    std::array<int, 3> vertex{ { -1, -1, -1 } }, weight{ { 0, 0, 0 } };
    for (int j = 0; j < 3; ++j)
    {
      if (w[v][j].first >= 0)
      {
        vertex[j] = control[w[v][j].first];
        weight[j] = w[v][j].second;
      }
    }
    base[v] = make_base_coordinate(vertex, weight, s);
  }
  return base;
}

// Side chains at level L: side i runs corner i -> corner i+1 with m + 1 vertices.
std::vector<std::vector<int>> side_chains(const Far::TopologyRefiner& refiner, int n, int L)
{
  std::vector<std::vector<int>> chains(n);
  for (int i = 0; i < n; ++i)
  {
    std::vector<int> chain = { 1 + i, 1 + (i + 1) % n };
    for (int l = 0; l < L; ++l)
    {
      const Far::TopologyLevel& lev = refiner.GetLevel(l);
      std::vector<int> next;
      for (size_t k = 0; k + 1 < chain.size(); ++k)
      {
        next.push_back(lev.GetVertexChildVertex(chain[k]));
        const int e = lev.FindEdge(chain[k], chain[k + 1]);
        next.push_back(lev.GetEdgeChildVertex(e));
      }
      next.push_back(lev.GetVertexChildVertex(chain.back()));
      chain.swap(next);
    }
    chains[i] = chain;
  }
  return chains;
}

// Interior control points start as the membrane (uniform Laplacian) interpolation of the fixed
// boundary control points and the centre: the rows next to the boundary then follow the arc
// polylines instead of the chords of the coarse fan (which made slivers and folds where an arc
// bulges). P is left as it is when the system cannot be solved.
void membrane_start(const Far::TopologyRefiner& refiner, int L, const std::vector<char>& fixed,
  std::vector<Vec3>& P)
{
  const Far::TopologyLevel& last = refiner.GetLevel(L);
  const int nv = static_cast<int>(P.size());
  int centre = 0;
  for (int l = 0; l < L; ++l)
  {
    centre = refiner.GetLevel(l).GetVertexChildVertex(centre);
  }
  std::vector<int> index(nv, -1);
  int nfree = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (!fixed[v] && v != centre)
    {
      index[v] = nfree++;
    }
  }
  if (nfree > 0)
  {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nfree, 3);
    for (int e = 0; e < last.GetNumEdges(); ++e)
    {
      const auto ev = last.GetEdgeVertices(e);
      // Each free end x of the edge gets its row: +1 on x, -1 on the other end y when y is
      // free, y's fixed position on the right-hand side otherwise.
      const int ends[2][2] = { { ev[0], ev[1] }, { ev[1], ev[0] } };
      for (const auto& xy : ends)
      {
        const int x = xy[0], y = xy[1];
        const int ix = index[x], iy = index[y];
        if (ix < 0)
        {
          continue;
        }
        trip.push_back({ ix, ix, 1.0 });
        if (iy >= 0)
        {
          trip.push_back({ ix, iy, -1.0 });
        }
        else
        {
          rhs.row(ix) += P[y].transpose();
        }
      }
    }
    Eigen::SparseMatrix<double> Lap(nfree, nfree);
    Lap.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> lap_solver(Lap);
    if (lap_solver.info() == Eigen::Success)
    {
      const Eigen::MatrixXd x = lap_solver.solve(rhs);
      if (lap_solver.info() == Eigen::Success && x.allFinite())
      {
        for (int v = 0; v < nv; ++v)
        {
          if (index[v] >= 0)
          {
            P[v] = x.row(index[v]).transpose();
          }
        }
      }
    }
  }
}

// Limit stencils of the level-L vertices in terms of the level-L control points.
std::vector<Stencil> limit_stencils(const Far::TopologyRefiner& refiner, int nv)
{
  std::vector<Stencil> src(nv), lim(nv);
  for (int v = 0; v < nv; ++v)
  {
    src[v].w.push_back({ v, 1.0 });
  }
  {
    Far::PrimvarRefinerReal<double> primvar(refiner);
    Stencil* dst = lim.data();
    primvar.Limit(src.data(), dst);
  }
  for (Stencil& st : lim)
  {
    st.compact();
  }
  return lim;
}

// The limit points of control points `ctrl`.
std::vector<Vec3> limit_points(const std::vector<Stencil>& lim, const std::vector<Vec3>& ctrl)
{
  const int nv = static_cast<int>(lim.size());
  std::vector<Vec3> x(nv, Vec3::Zero());
  for (int v = 0; v < nv; ++v)
  {
    for (const auto& e : lim[v].w)
    {
      x[v] += e.second * ctrl[e.first];
    }
  }
  return x;
}

} // namespace

PatchFitter::PatchFitter(const TriMesh& mesh, const Segmentation& seg, const PatchLayout& layout,
  const FitOptions& options, const std::vector<std::vector<Vec3>>& arc_controls,
  const std::vector<std::vector<Vec3>>& arc_limits, const std::vector<std::vector<int>>& faces,
  const ClosestPointQuery& surface, double diagonal)
  : mesh_(mesh)
  , seg_(seg)
  , layout_(layout)
  , options_(options)
  , arc_controls_(arc_controls)
  , arc_limits_(arc_limits)
  , segment_faces_(faces)
  , surface_(surface)
  , diagonal_(diagonal)
{
}

Submesh PatchFitter::fit(int s) const
{
  const Patch& patch = layout_.patches[s];
  const int n = static_cast<int>(patch.sides.size());
  const int L = options_.levels;

  // 1. The segment normalised into [0,1]^3, and its closest-point tree.
  const LocalSurface local = local_surface(s);
  const ClosestPointQuery query(local.mesh);

  // 2. The patch fan refined L times, and its sides at level L.
  const Refiner refiner = fan_refiner(n, L);
  const Far::TopologyLevel& last = refiner->GetLevel(L);
  const int nv = last.GetNumVertices();
  const std::vector<std::vector<int>> chains = side_chains(*refiner, n, L);

  // 3. The boundary fixed on the arc fits.
  Submesh sub;
  sub.segment = s;
  const PatchBoundary boundary = fix_boundary(patch, chains, nv, sub);
  const std::vector<char>& fixed = boundary.fixed;

  // 4. Initial control points.
  std::vector<Vec3> P = initial_controls(patch, *refiner, boundary, local);

  // 5. Limit stencils; the unknowns are the interior control points.
  const std::vector<Stencil> lim = limit_stencils(*refiner, nv);
  std::vector<int> unknown(nv, -1);
  int nu = 0;
  for (int v = 0; v < nv; ++v)
  {
    if (!fixed[v])
    {
      unknown[v] = nu++;
    }
  }
  std::vector<std::pair<int, int>> edges;
  for (int e = 0; e < last.GetNumEdges(); ++e)
  {
    const auto ev = last.GetEdgeVertices(e);
    edges.push_back({ ev[0], ev[1] });
  }

  // 6. The boundary control points were fitted with the cubic B-spline limit mask; OpenSubdiv's
  // own masks must give the same boundary limit points.
  std::vector<Vec3> X = limit_points(lim, P);
  for (int v = 0; v < nv; ++v)
  {
    if (fixed[v] && (X[v] - local.normalise(boundary.fixed_world[v])).norm() > 1e-7)
    {
      throw ProcessingError("fit_submeshes: boundary limit mask mismatch in patch " +
        std::to_string(s));
    }
  }

  // 7. SDM iterations while the error falls.
  sdm_iterations(lim, unknown, nu, edges, query, boundary, local, P, X, sub);

  // 8. Output: the level-L mesh at the limit positions, boundary exactly on the arc fits.
  sub.mesh.points.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    sub.mesh.points[v] = fixed[v] ? boundary.fixed_world[v] : local.denormalise(X[v]);
    if (!sub.mesh.points[v].allFinite())
    {
      throw ProcessingError("fit_submeshes: non-finite position in patch " + std::to_string(s));
    }
  }
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const auto t = last.GetFaceVertices(f);
    sub.mesh.faces.push_back({ t[0], t[1], t[2] });
  }
  sub.base = base_coordinates(*refiner, layout_, s, L);
  return sub;
}

// Local copy of the segment's faces, normalised into [0,1]^3 by its bounding box.
LocalSurface PatchFitter::local_surface(int s) const
{
  LocalSurface out;
  TriMesh& local = out.mesh;
  std::map<int, int> vmap;
  for (int f : segment_faces_[s])
  {
    Face t;
    for (int k = 0; k < 3; ++k)
    {
      auto it = vmap.find(mesh_.faces[f][k]);
      if (it == vmap.end())
      {
        it = vmap.emplace(mesh_.faces[f][k], local.num_vertices()).first;
        local.points.push_back(mesh_.points[mesh_.faces[f][k]]);
      }
      t[k] = it->second;
    }
    local.faces.push_back(t);
  }
  Vec3 lo = local.points[0], hi = local.points[0];
  for (const Vec3& p : local.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double scale = (hi - lo).maxCoeff();
  if (!(scale > 0.0))
  {
    scale = 1.0;
  }
  out.lo = lo;
  out.scale = scale;
  for (Vec3& p : local.points)
  {
    p = out.normalise(p);
  }
  std::vector<Vec3>& face_normal = out.face_normal;
  face_normal.resize(local.num_faces());
  for (int f = 0; f < local.num_faces(); ++f)
  {
    const Face& t = local.faces[f];
    Vec3 nrm = (local.points[t[1]] - local.points[t[0]])
                 .cross(local.points[t[2]] - local.points[t[0]]);
    const double len = nrm.norm();
    face_normal[f] = len > 0.0 ? Vec3(nrm / len) : Vec3(0, 0, 1);
  }
  return out;
}

// Fixes the level-L vertices of the sides: control and limit points from the arc fits (in the
// side's direction), and their corner or arc position in `sub`.
PatchBoundary PatchFitter::fix_boundary(const Patch& patch,
  const std::vector<std::vector<int>>& chains, int nv, Submesh& sub) const
{
  const int n = static_cast<int>(patch.sides.size());
  const int m = 1 << options_.levels;
  sub.corner.assign(nv, -1);
  sub.arc.assign(nv, -1);
  sub.arc_param.assign(nv, -1);
  PatchBoundary b;
  std::vector<char>& fixed = b.fixed;
  std::vector<Vec3>& fixed_world = b.fixed_world;
  std::vector<Vec3>& fixed_control = b.fixed_control;
  fixed.assign(nv, 0);
  fixed_world.assign(nv, Vec3::Zero());
  fixed_control.assign(nv, Vec3::Zero());
  for (int i = 0; i < n; ++i)
  {
    const PatchSide& side = patch.sides[i];
    const std::vector<Vec3>& q = arc_controls_[side.arc];
    const std::vector<Vec3>& t = arc_limits_[side.arc];
    for (int k = 0; k <= m; ++k)
    {
      const int v = chains[i][k];
      const int ak = side.reversed ? m - k : k;
      fixed[v] = 1;
      fixed_control[v] = q[ak];
      fixed_world[v] = t[ak];
      if (k == 0)
      {
        sub.corner[v] = side.corner0;
      }
      else if (k < m)
      {
        sub.arc[v] = side.arc;
        sub.arc_param[v] = ak;
      }
    }
  }
  return b;
}

// Initial control points: the refined fan, boundary replaced by the arc fits, interior as a
// membrane when options.membrane_start.
std::vector<Vec3> PatchFitter::initial_controls(const Patch& patch,
  const Far::TopologyRefiner& refiner, const PatchBoundary& boundary,
  const LocalSurface& local) const
{
  const int n = static_cast<int>(patch.sides.size());
  const int L = options_.levels;
  const int nv = refiner.GetLevel(L).GetNumVertices();
  std::vector<Point3> coarse(n + 1);
  coarse[0] = to_point(local.normalise(patch.center));
  for (int i = 0; i < n; ++i)
  {
    coarse[1 + i] = to_point(local.normalise(layout_.corners[patch.sides[i].corner0].position));
  }
  std::vector<Point3> refined = refine_positions(refiner, coarse);
  std::vector<Vec3> P(nv);
  for (int v = 0; v < nv; ++v)
  {
    P[v] = boundary.fixed[v] ? local.normalise(boundary.fixed_control[v]) : to_vec(refined[v]);
  }
  if (options_.membrane_start && L > 0)
  {
    membrane_start(refiner, L, boundary.fixed, P);
  }
  return P;
}

// RMS distance of the limit points to the input surface (world units / diagonal). The whole
// input is used: corners moved by contraction may sit just outside the segment.
double PatchFitter::fit_error(
  const std::vector<Vec3>& x, const PatchBoundary& boundary, const LocalSurface& local) const
{
  const int nv = static_cast<int>(x.size());
  double sum = 0.0;
  for (int v = 0; v < nv; ++v)
  {
    const Vec3 p = boundary.fixed[v] ? boundary.fixed_world[v] : local.denormalise(x[v]);
    sum += surface_.closest(p).distance2;
  }
  return std::sqrt(sum / nv) / diagonal_;
}

// SDM iterations (paper steps 4-7): each solves for new interior control points and accepts
// the step, or a shorter one, only when it lowers the fit error (monotone FitError); stops at
// max_iterations, when no step helps, or when the gain falls below options.tolerance.
void PatchFitter::sdm_iterations(const std::vector<Stencil>& lim, const std::vector<int>& unknown,
  int nu, const std::vector<std::pair<int, int>>& edges, const ClosestPointQuery& query,
  const PatchBoundary& boundary, const LocalSurface& local, std::vector<Vec3>& P,
  std::vector<Vec3>& X, Submesh& sub) const
{
  const int nv = static_cast<int>(P.size());
  double err = fit_error(X, boundary, local);
  sub.fit_error.push_back(err);
  for (int it = 0; it < options_.max_iterations && nu > 0; ++it)
  {
    Eigen::VectorXd sol;
    if (!solve_sdm_system(lim, unknown, nu, edges, query, local, boundary, P, X, sol))
    {
      break;
    }
    // Accept the step if it lowers the error, else try shorter steps (monotone FitError).
    bool accepted = false;
    double step = 1.0;
    std::vector<Vec3> Pn = P;
    std::vector<Vec3> Xn;
    double errn = err;
    for (int tries = 0; tries < 4 && !accepted; ++tries, step *= 0.5)
    {
      for (int v = 0; v < nv; ++v)
      {
        if (unknown[v] >= 0)
        {
          Pn[v] = P[v] + step * (Vec3(sol.segment<3>(3 * unknown[v])) - P[v]);
        }
      }
      Xn = limit_points(lim, Pn);
      errn = fit_error(Xn, boundary, local);
      accepted = errn <= err;
    }
    if (!accepted)
    {
      break;
    }
    const double improvement = err - errn;
    P = Pn;
    X = Xn;
    err = errn;
    sub.fit_error.push_back(err);
    if (improvement <= options_.tolerance * sub.fit_error[sub.fit_error.size() - 2])
    {
      break;
    }
  }
}

// The normal equations of one SDM step: squared distance (normal) plus tangent_weight x
// tangential distance of the limit points to their foot points on the segment, a membrane
// fairness term and a tiny damping towards the current control points; solved for the interior
// control points into `sol`. Returns false when the solver fails.
bool PatchFitter::solve_sdm_system(const std::vector<Stencil>& lim,
  const std::vector<int>& unknown, int nu, const std::vector<std::pair<int, int>>& edges,
  const ClosestPointQuery& query, const LocalSurface& local, const PatchBoundary& boundary,
  const std::vector<Vec3>& P, const std::vector<Vec3>& X, Eigen::VectorXd& sol) const
{
  const int nv = static_cast<int>(P.size());
  const std::vector<char>& fixed = boundary.fixed;
  const std::vector<Vec3>& face_normal = local.face_normal;
  const double wt = options_.tangent_weight;
  const double lambda = options_.fairness;
  const double mu = 1e-8;
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> trip;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * nu);
  for (int v = 0; v < nv; ++v)
  {
    if (fixed[v])
    {
      continue; // boundary limit points are exact already
    }
    const ClosestPointQuery::Hit hit = query.closest(X[v]);
    const Vec3& nrm = face_normal[hit.face];
    const Eigen::Matrix3d M = (1.0 - wt) * nrm * nrm.transpose() + wt * Eigen::Matrix3d::Identity();
    Vec3 r = hit.point;
    for (const auto& e : lim[v].w)
    {
      if (unknown[e.first] < 0)
      {
        r -= e.second * P[e.first];
      }
    }
    const Vec3 Mr = M * r;
    for (const auto& ej : lim[v].w)
    {
      const int j = unknown[ej.first];
      if (j < 0)
      {
        continue;
      }
      b.segment<3>(3 * j) += ej.second * Mr;
      for (const auto& ek : lim[v].w)
      {
        const int k = unknown[ek.first];
        if (k < 0)
        {
          continue;
        }
        const double a = ej.second * ek.second;
        for (int r0 = 0; r0 < 3; ++r0)
        {
          for (int c0 = 0; c0 < 3; ++c0)
          {
            if (M(r0, c0) != 0.0)
            {
              trip.push_back({ 3 * j + r0, 3 * k + c0, a * M(r0, c0) });
            }
          }
        }
      }
    }
  }
  for (const auto& e : edges)
  {
    const int a = unknown[e.first], c = unknown[e.second];
    for (int d = 0; d < 3; ++d)
    {
      if (a >= 0)
      {
        trip.push_back({ 3 * a + d, 3 * a + d, lambda });
      }
      if (c >= 0)
      {
        trip.push_back({ 3 * c + d, 3 * c + d, lambda });
      }
      if (a >= 0 && c >= 0)
      {
        trip.push_back({ 3 * a + d, 3 * c + d, -lambda });
        trip.push_back({ 3 * c + d, 3 * a + d, -lambda });
      }
      else if (a >= 0)
      {
        b[3 * a + d] += lambda * P[e.second][d];
      }
      else if (c >= 0)
      {
        b[3 * c + d] += lambda * P[e.first][d];
      }
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    if (unknown[v] >= 0)
    {
      for (int d = 0; d < 3; ++d)
      {
        trip.push_back({ 3 * unknown[v] + d, 3 * unknown[v] + d, mu });
        b[3 * unknown[v] + d] += mu * P[v][d];
      }
    }
  }
  Eigen::SparseMatrix<double> H(3 * nu, 3 * nu);
  H.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  sol = solver.solve(b);
  return solver.info() == Eigen::Success && sol.allFinite();
}

} // namespace fit_internal
} // namespace srmesh
