#include "fit/subdivision_fit.h"

#include "mesh/closest_point.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace srmesh
{
namespace
{

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// A position primvar for Far::PrimvarRefiner.
struct Point3
{
  double p[3] = { 0.0, 0.0, 0.0 };
  void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0.0; }
  void AddWithWeight(const Point3& s, double w)
  {
    p[0] += w * s.p[0];
    p[1] += w * s.p[1];
    p[2] += w * s.p[2];
  }
};

// A sparse stencil primvar: refining / limiting it gives the weights of the source points.
struct Stencil
{
  std::vector<std::pair<int, double>> w;
  void Clear(void* = nullptr) { w.clear(); }
  void AddWithWeight(const Stencil& s, double weight)
  {
    for (const auto& e : s.w)
    {
      w.push_back({ e.first, e.second * weight });
    }
  }
  void compact()
  {
    std::sort(w.begin(), w.end());
    std::vector<std::pair<int, double>> out;
    for (const auto& e : w)
    {
      if (!out.empty() && out.back().first == e.first)
      {
        out.back().second += e.second;
      }
      else
      {
        out.push_back(e);
      }
    }
    w.swap(out);
  }
};

using Refiner = std::unique_ptr<Far::TopologyRefiner>;

Refiner make_refiner(const std::vector<int>& verts_per_face, const std::vector<int>& face_verts,
  int num_vertices, const std::vector<int>& sharp_corners, Sdc::Options::VtxBoundaryInterpolation
  boundary, int levels)
{
  Far::TopologyDescriptor desc;
  desc.numVertices = num_vertices;
  desc.numFaces = static_cast<int>(verts_per_face.size());
  desc.numVertsPerFace = verts_per_face.data();
  desc.vertIndicesPerFace = face_verts.data();
  std::vector<float> weights(sharp_corners.size(), Sdc::Crease::SHARPNESS_INFINITE);
  desc.numCorners = static_cast<int>(sharp_corners.size());
  desc.cornerVertexIndices = sharp_corners.empty() ? nullptr : sharp_corners.data();
  desc.cornerWeights = sharp_corners.empty() ? nullptr : weights.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(boundary);
  Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options opts(Sdc::SCHEME_LOOP, sdc);
  Refiner refiner(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(desc, opts));
  if (!refiner)
  {
    throw ProcessingError("OpenSubdiv could not build the topology refiner");
  }
  Far::TopologyRefiner::UniformOptions uniform(levels);
  uniform.fullTopologyInLastLevel = true;
  refiner->RefineUniform(uniform);
  return refiner;
}

// Refines coarse positions to the last level.
std::vector<Point3> refine_positions(const Far::TopologyRefiner& refiner,
  const std::vector<Point3>& coarse)
{
  Far::PrimvarRefinerReal<double> primvar(refiner);
  std::vector<Point3> cur = coarse;
  for (int l = 1; l <= refiner.GetMaxLevel(); ++l)
  {
    std::vector<Point3> next(refiner.GetLevel(l).GetNumVertices());
    Point3* dst = next.data();
    primvar.Interpolate(l, cur.data(), dst);
    cur.swap(next);
  }
  return cur;
}

Point3 to_point(const Vec3& v)
{
  Point3 p;
  p.p[0] = v.x();
  p.p[1] = v.y();
  p.p[2] = v.z();
  return p;
}

Vec3 to_vec(const Point3& p) { return Vec3(p.p[0], p.p[1], p.p[2]); }


class PatchFitter
{
public:
  PatchFitter(const TriMesh& mesh, const Segmentation& seg, const PatchLayout& layout,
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

  Submesh fit(int s) const
  {
    const Patch& patch = layout_.patches[s];
    const int n = static_cast<int>(patch.sides.size());
    const int L = options_.levels;
    const int m = 1 << L;

    // Local copy of the segment's faces, normalised into [0,1]^3.
    TriMesh local;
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
    auto normalise = [&](const Vec3& p) { return Vec3((p - lo) / scale); };
    auto denormalise = [&](const Vec3& p) { return Vec3(p * scale + lo); };
    for (Vec3& p : local.points)
    {
      p = normalise(p);
    }
    std::vector<Vec3> face_normal(local.num_faces());
    for (int f = 0; f < local.num_faces(); ++f)
    {
      const Face& t = local.faces[f];
      Vec3 nrm = (local.points[t[1]] - local.points[t[0]])
                   .cross(local.points[t[2]] - local.points[t[0]]);
      const double len = nrm.norm();
      face_normal[f] = len > 0.0 ? Vec3(nrm / len) : Vec3(0, 0, 1);
    }
    ClosestPointQuery query(local);

    // The patch fan and its refinement.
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
    const Far::TopologyLevel& last = refiner->GetLevel(L);
    const int nv = last.GetNumVertices();

    // Side chains at level L: side i runs corner i -> corner i+1 with m + 1 vertices.
    std::vector<std::vector<int>> chains(n);
    for (int i = 0; i < n; ++i)
    {
      std::vector<int> chain = { 1 + i, 1 + (i + 1) % n };
      for (int l = 0; l < L; ++l)
      {
        const Far::TopologyLevel& lev = refiner->GetLevel(l);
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

    Submesh sub;
    sub.segment = s;
    sub.corner.assign(nv, -1);
    sub.arc.assign(nv, -1);
    sub.arc_param.assign(nv, -1);
    std::vector<char> fixed(nv, 0);
    std::vector<Vec3> fixed_world(nv, Vec3::Zero());  // exact boundary limit points (world)
    std::vector<Vec3> fixed_control(nv, Vec3::Zero()); // boundary control points (world)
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

    // Initial control points: the refined fan, boundary replaced by the arc fits.
    std::vector<Point3> coarse(n + 1);
    coarse[0] = to_point(normalise(patch.center));
    for (int i = 0; i < n; ++i)
    {
      coarse[1 + i] = to_point(normalise(layout_.corners[patch.sides[i].corner0].position));
    }
    std::vector<Point3> refined = refine_positions(*refiner, coarse);
    std::vector<Vec3> P(nv);
    for (int v = 0; v < nv; ++v)
    {
      P[v] = fixed[v] ? normalise(fixed_control[v]) : to_vec(refined[v]);
    }

    // Interior control points start as the membrane (uniform Laplacian) interpolation of the
    // fixed boundary control points and the centre: the rows next to the boundary then follow
    // the arc polylines instead of the chords of the coarse fan (which made slivers and folds
    // where an arc bulges).
    if (options_.membrane_start && L > 0)
    {
      int centre = 0;
      for (int l = 0; l < L; ++l)
      {
        centre = refiner->GetLevel(l).GetVertexChildVertex(centre);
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
          const int a = ev[0], b = ev[1];
          const int ia = index[a], ib = index[b];
          if (ia >= 0)
          {
            trip.push_back({ ia, ia, 1.0 });
            if (ib >= 0)
            {
              trip.push_back({ ia, ib, -1.0 });
            }
            else
            {
              rhs.row(ia) += P[b].transpose();
            }
          }
          if (ib >= 0)
          {
            trip.push_back({ ib, ib, 1.0 });
            if (ia >= 0)
            {
              trip.push_back({ ib, ia, -1.0 });
            }
            else
            {
              rhs.row(ib) += P[a].transpose();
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
    std::vector<Stencil> src(nv), lim(nv);
    for (int v = 0; v < nv; ++v)
    {
      src[v].w.push_back({ v, 1.0 });
    }
    {
      Far::PrimvarRefinerReal<double> primvar(*refiner);
      Stencil* dst = lim.data();
      primvar.Limit(src.data(), dst);
    }
    for (Stencil& st : lim)
    {
      st.compact();
    }

    // Unknowns: the interior control points.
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

    auto limit_points = [&](const std::vector<Vec3>& ctrl) {
      std::vector<Vec3> x(nv, Vec3::Zero());
      for (int v = 0; v < nv; ++v)
      {
        for (const auto& e : lim[v].w)
        {
          x[v] += e.second * ctrl[e.first];
        }
      }
      return x;
    };
    // RMS distance of the limit points to the segment (world units / diagonal).
    // RMS distance of the limit points to the input surface (world units / diagonal). The
    // whole input is used: corners moved by contraction may sit just outside the segment.
    auto error_of = [&](const std::vector<Vec3>& x) {
      double sum = 0.0;
      for (int v = 0; v < nv; ++v)
      {
        const Vec3 p = fixed[v] ? fixed_world[v] : denormalise(x[v]);
        sum += surface_.closest(p).distance2;
      }
      return std::sqrt(sum / nv) / diagonal_;
    };

    std::vector<Vec3> X = limit_points(P);
    // The boundary control points were fitted with the cubic B-spline limit mask; OpenSubdiv's
    // own masks must give the same boundary limit points.
    for (int v = 0; v < nv; ++v)
    {
      if (fixed[v] && (X[v] - normalise(fixed_world[v])).norm() > 1e-7)
      {
        throw ProcessingError("fit_submeshes: boundary limit mask mismatch in patch " +
          std::to_string(s));
      }
    }
    double err = error_of(X);
    sub.fit_error.push_back(err);
    const double wt = options_.tangent_weight;
    const double lambda = options_.fairness;
    const double mu = 1e-8;
    for (int it = 0; it < options_.max_iterations && nu > 0; ++it)
    {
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
        break;
      }
      const Eigen::VectorXd sol = solver.solve(b);
      if (solver.info() != Eigen::Success || !sol.allFinite())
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
        Xn = limit_points(Pn);
        errn = error_of(Xn);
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

    // Output: the level-L mesh at the limit positions, boundary exactly on the arc fits.
    sub.mesh.points.resize(nv);
    for (int v = 0; v < nv; ++v)
    {
      sub.mesh.points[v] = fixed[v] ? fixed_world[v] : denormalise(X[v]);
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
    return sub;
  }

private:
  const TriMesh& mesh_;
  const Segmentation& seg_;
  const PatchLayout& layout_;
  const FitOptions& options_;
  const std::vector<std::vector<Vec3>>& arc_controls_;
  const std::vector<std::vector<Vec3>>& arc_limits_;
  const std::vector<std::vector<int>>& segment_faces_;
  const ClosestPointQuery& surface_;
  double diagonal_;
};

} // namespace

std::vector<Vec3> fit_arc_controls(const std::vector<Vec3>& polyline, int levels,
  std::vector<Vec3>* limits, const std::function<Vec3(const Vec3&)>& project)
{
  const int m = 1 << levels;
  // Targets at uniform arc length.
  std::vector<double> cum(polyline.size(), 0.0);
  for (size_t i = 1; i < polyline.size(); ++i)
  {
    cum[i] = cum[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  }
  const double total = cum.back();
  std::vector<Vec3> t(m + 1);
  t[0] = polyline.front();
  t[m] = polyline.back();
  size_t seg = 0;
  for (int k = 1; k < m; ++k)
  {
    const double target = total * k / m;
    while (seg + 2 < polyline.size() && cum[seg + 1] < target)
    {
      ++seg;
    }
    const double len = cum[seg + 1] - cum[seg];
    const double u = len > 0.0 ? std::min(1.0, std::max(0.0, (target - cum[seg]) / len)) : 0.0;
    t[k] = polyline[seg] + u * (polyline[seg + 1] - polyline[seg]);
    if (project)
    {
      t[k] = project(t[k]);
    }
  }
  // Solve (Q_{k-1} + 4 Q_k + Q_{k+1}) / 6 = t_k, k = 1..m-1, Q_0 = t_0, Q_m = t_m (Thomas).
  std::vector<Vec3> q(m + 1);
  q[0] = t[0];
  q[m] = t[m];
  if (m > 1)
  {
    const int nk = m - 1;
    std::vector<double> c(nk);
    std::vector<Vec3> d(nk);
    for (int i = 0; i < nk; ++i)
    {
      Vec3 rhs = 6.0 * t[i + 1];
      if (i == 0)
      {
        rhs -= q[0];
      }
      if (i == nk - 1)
      {
        rhs -= q[m];
      }
      const double denom = 4.0 - (i > 0 ? c[i - 1] : 0.0);
      c[i] = 1.0 / denom;
      d[i] = (rhs - (i > 0 ? d[i - 1] : Vec3::Zero())) / denom;
    }
    for (int i = nk - 1; i >= 0; --i)
    {
      q[i + 1] = (i + 1 < nk) ? Vec3(d[i] - c[i] * q[i + 2]) : d[i];
    }
  }
  if (limits)
  {
    *limits = t;
  }
  return q;
}

TriMesh loop_refine(const TriMesh& mesh, int levels)
{
  if (levels < 0 || levels > 6)
  {
    throw InvalidParameter("loop_refine: levels must be in [0, 6]");
  }
  std::vector<int> vpf(mesh.faces.size(), 3), fv;
  for (const Face& f : mesh.faces)
  {
    fv.insert(fv.end(), f.begin(), f.end());
  }
  Refiner refiner =
    make_refiner(vpf, fv, mesh.num_vertices(), {}, Sdc::Options::VTX_BOUNDARY_EDGE_ONLY, levels);
  std::vector<Point3> coarse;
  for (const Vec3& p : mesh.points)
  {
    coarse.push_back(to_point(p));
  }
  const std::vector<Point3> refined = refine_positions(*refiner, coarse);
  TriMesh out;
  for (const Point3& p : refined)
  {
    out.points.push_back(to_vec(p));
  }
  const Far::TopologyLevel& last = refiner->GetLevel(levels);
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const auto t = last.GetFaceVertices(f);
    out.faces.push_back({ t[0], t[1], t[2] });
  }
  return out;
}

std::vector<Submesh> fit_submeshes(const TriMesh& mesh, const Segmentation& seg,
  const PatchLayout& layout, const FitOptions& options)
{
  validate_mesh(mesh);
  if (options.levels < 0 || options.levels > 6)
  {
    throw InvalidParameter("fit_submeshes: levels must be in [0, 6]");
  }
  if (options.max_iterations < 0)
  {
    throw InvalidParameter("fit_submeshes: max_iterations must be >= 0");
  }
  if (!(options.tangent_weight >= 0.0 && options.tangent_weight <= 1.0))
  {
    throw InvalidParameter("fit_submeshes: tangent_weight must be in [0, 1]");
  }
  if (!(options.fairness >= 0.0) || !(options.tolerance >= 0.0))
  {
    throw InvalidParameter("fit_submeshes: fairness and tolerance must be >= 0");
  }
  if (options.threads < 1)
  {
    throw InvalidParameter("fit_submeshes: threads must be >= 1");
  }
  if (seg.label.size() != mesh.points.size() || layout.patches.size() != seg.sites.size())
  {
    throw InvalidInput("fit_submeshes: the segmentation and the layout do not match the mesh");
  }
  long long triangles = 0;
  for (const Patch& p : layout.patches)
  {
    triangles += static_cast<long long>(p.sides.size()) << (2 * options.levels);
  }
  if (triangles > options.max_triangles)
  {
    throw InvalidParameter("fit_submeshes: " + std::to_string(triangles) +
      " triangles at this level exceed the limit of " + std::to_string(options.max_triangles));
  }
  const int ns = static_cast<int>(layout.patches.size());
  // The segment's own surface for the closest points: the faces with a vertex in the segment,
  // plus one ring of faces around them (merged / clustered corners may sit just outside).
  std::vector<std::vector<int>> faces(ns);
  {
    std::vector<std::vector<int>> vertex_faces(mesh.points.size());
    for (int f = 0; f < mesh.num_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        vertex_faces[mesh.faces[f][k]].push_back(f);
      }
    }
    std::vector<int> mark(mesh.faces.size(), -1), vmark(mesh.points.size(), -1);
    std::vector<std::vector<int>> members(ns);
    for (int v = 0; v < mesh.num_vertices(); ++v)
    {
      if (seg.label[v] >= 0 && seg.label[v] < ns)
      {
        members[seg.label[v]].push_back(v);
      }
    }
    for (int s = 0; s < ns; ++s)
    {
      std::vector<int> ring;
      for (int v : members[s])
      {
        for (int f : vertex_faces[v])
        {
          for (int k = 0; k < 3; ++k)
          {
            const int w = mesh.faces[f][k];
            if (vmark[w] != s)
            {
              vmark[w] = s;
              ring.push_back(w);
            }
          }
        }
      }
      for (int v : ring)
      {
        for (int f : vertex_faces[v])
        {
          if (mark[f] != s)
          {
            mark[f] = s;
            faces[s].push_back(f);
          }
        }
      }
      std::sort(faces[s].begin(), faces[s].end());
    }
  }
  for (int s = 0; s < ns; ++s)
  {
    if (faces[s].empty())
    {
      throw InvalidInput("fit_submeshes: segment " + std::to_string(s) + " has no faces");
    }
  }
  // Boundary control points, once per arc in the arc's own direction.
  const ClosestPointQuery surface(mesh);
  std::vector<std::vector<Vec3>> controls(layout.arcs.size()), limits(layout.arcs.size());
  for (size_t a = 0; a < layout.arcs.size(); ++a)
  {
    controls[a] = fit_arc_controls(layout.arcs[a].polyline, options.levels, &limits[a],
      [&](const Vec3& p) { return surface.closest(p).point; });
  }
  const double diagonal = std::max(bounding_box_diagonal(mesh.points), 1e-300);
  PatchFitter fitter(mesh, seg, layout, options, controls, limits, faces, surface, diagonal);

  std::vector<Submesh> out(ns);
  std::atomic<int> next(0);
  std::atomic<bool> stop(false);
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<int> done(0);
  auto work = [&]() {
    while (!stop)
    {
      const int s = next++;
      if (s >= ns)
      {
        return;
      }
      try
      {
        out[s] = fitter.fit(s);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        stop = true;
      }
      ++done;
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < std::min(options.threads, ns); ++t)
  {
    workers.emplace_back(work);
  }
  // The calling thread works too and reports progress.
  while (!stop)
  {
    const int s = next++;
    if (s >= ns)
    {
      break;
    }
    try
    {
      out[s] = fitter.fit(s);
      report_progress(options.progress, static_cast<double>(++done) / ns);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
      stop = true;
    }
  }
  for (std::thread& t : workers)
  {
    t.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  return out;
}

} // namespace srmesh
