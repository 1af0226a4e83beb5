#include "curvature/curvature.h"

#include "mesh/topology.h"

#include <algorithm>
#include <cmath>

namespace srmesh
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

double cot(const Vec3& u, const Vec3& v)
{
  const double s = u.cross(v).norm();
  return s > 1e-300 ? u.dot(v) / s : 0.0;
}

// Adds the mixed-area contribution of one triangle to its three corners.
void add_mixed_area(const Vec3 p[3], double out[3])
{
  const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
  if (!(area > 0))
  {
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    const Vec3& a = p[k];
    const Vec3& b = p[(k + 1) % 3];
    const Vec3& c = p[(k + 2) % 3];
    const double angle_a = (b - a).dot(c - a);
    const double angle_b = (a - b).dot(c - b);
    const double angle_c = (a - c).dot(b - c);
    if (angle_a < 0)
    {
      out[k] += area / 2; // obtuse at this vertex
    }
    else if (angle_b < 0 || angle_c < 0)
    {
      out[k] += area / 4; // obtuse elsewhere
    }
    else
    {
      // Voronoi region: (|ab|^2 cot(c) + |ac|^2 cot(b)) / 8
      out[k] += ((b - a).squaredNorm() * cot(a - c, b - c) + (c - a).squaredNorm() * cot(a - b, c - b)) / 8.0;
    }
  }
}
} // namespace

std::vector<double> mixed_vertex_areas(const TriMesh& mesh)
{
  std::vector<double> area(mesh.points.size(), 0.0);
  for (const Face& f : mesh.faces)
  {
    const Vec3 p[3] = { mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]] };
    double a[3] = { 0, 0, 0 };
    add_mixed_area(p, a);
    for (int k = 0; k < 3; ++k)
    {
      area[f[k]] += a[k];
    }
  }
  return area;
}

CurvatureResult compute_curvature(const TriMesh& mesh, const CurvatureOptions& options)
{
  validate_mesh(mesh);
  const int nv = mesh.num_vertices();
  const Topology topo(mesh);
  CurvatureResult r;
  r.area.assign(nv, 0.0);
  std::vector<double> angle_sum(nv, 0.0);
  std::vector<Vec3> laplace(nv, Vec3::Zero()); // sum of cot weights * (p_i - p_j)
  std::vector<Vec3> normal(nv, Vec3::Zero());  // area-weighted vertex normals for the sign

  const int nf = mesh.num_faces();
  for (int fi = 0; fi < nf; ++fi)
  {
    const Face& f = mesh.faces[fi];
    const Vec3 p[3] = { mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]] };
    double a[3] = { 0, 0, 0 };
    add_mixed_area(p, a);
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    for (int k = 0; k < 3; ++k)
    {
      const int i = f[k], j = f[(k + 1) % 3], l = f[(k + 2) % 3];
      r.area[i] += a[k];
      normal[i] += n;
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double nu = u.norm(), nvv = v.norm();
      if (nu > 0 && nvv > 0)
      {
        angle_sum[i] += std::acos(std::clamp(u.dot(v) / (nu * nvv), -1.0, 1.0));
      }
      // The angle at corner k weighs the opposite edge (j, l).
      const double w = cot(u, v);
      laplace[j] += w * (mesh.points[j] - mesh.points[l]);
      laplace[l] += w * (mesh.points[l] - mesh.points[j]);
    }
    if ((fi & 0xffff) == 0)
    {
      report_progress(options.progress, 0.9 * fi / std::max(1, nf));
    }
  }

  r.gauss.assign(nv, 0.0);
  r.mean.assign(nv, 0.0);
  r.density.assign(nv, 0.0);
  for (int v = 0; v < nv; ++v)
  {
    if (!topo.is_used(v) || !(r.area[v] > 0))
    {
      continue;
    }
    // Boundary vertices: the geodesic-curvature-free deficit is pi - angle sum (a flat
    // boundary vertex has K = 0); interior vertices: 2 pi - angle sum.
    const double full = topo.is_boundary_vertex(v) ? kPi : 2 * kPi;
    r.gauss[v] = (full - angle_sum[v]) / r.area[v];
    // Mean curvature normal K(x) = laplace / (2 A) = 2 H n; the boundary has no well defined
    // mean curvature normal, so the one-sided estimate is kept as it is.
    const Vec3 hn = laplace[v] / (2.0 * r.area[v]);
    double h = 0.5 * hn.norm();
    if (hn.dot(normal[v]) < 0)
    {
      h = -h;
    }
    r.mean[v] = h;
    r.density[v] = std::abs(r.gauss[v]) + std::abs(r.mean[v]);
  }
  report_progress(options.progress, 1.0);
  return r;
}

} // namespace srmesh
