#include "quality/quality.h"

#include "mesh/closest_point.h"
#include "mesh/threads.h"
#include "mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

namespace srmesh
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

// Angle at corner p between the sides towards q and r, radians; 0 when a side has zero length.
double corner_angle(const Vec3& p, const Vec3& q, const Vec3& r)
{
  const Vec3 u = q - p, v = r - p;
  if (u.squaredNorm() == 0.0 || v.squaredNorm() == 0.0)
  {
    return 0.0;
  }
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

struct OneSided
{
  double max = 0.0;
  double rms = 0.0;
};

// Distances from `points` to the surface `query` answers for.
OneSided measure(const std::vector<Vec3>& points, const ClosestPointQuery& query, int threads,
  const ProgressCallback& progress, double begin, double end)
{
  OneSided out;
  double sum2 = 0.0;
  const int n = static_cast<int>(points.size());
  const int block = 32768;
  for (int b0 = 0; b0 < n; b0 += block)
  {
    const int b1 = std::min(n, b0 + block);
    std::vector<double> part_max(std::max(1, threads), 0.0), part_sum(std::max(1, threads), 0.0);
    const int nt = std::max(1, threads);
    const int chunk = (b1 - b0 + nt - 1) / nt;
    auto work = [&](int t) {
      const int s = b0 + t * chunk, e = std::min(b1, s + chunk);
      double m = 0.0, acc = 0.0;
      for (int i = s; i < e; ++i)
      {
        const double d2 = query.closest(points[i]).distance2;
        m = std::max(m, d2);
        acc += d2;
      }
      part_max[t] = m;
      part_sum[t] = acc;
    };
    ThreadGroup workers;
    for (int t = 1; t < nt && b0 + t * chunk < b1; ++t)
    {
      workers.run([&work, t] { work(t); });
    }
    work(0);
    workers.join();
    for (int t = 0; t < nt; ++t)
    {
      out.max = std::max(out.max, part_max[t]);
      sum2 += part_sum[t];
    }
    report_progress(progress, begin + (end - begin) * b1 / std::max(1, n));
  }
  out.max = std::sqrt(out.max);
  out.rms = n > 0 ? std::sqrt(sum2 / n) : 0.0;
  return out;
}

// Unnormalised normal of face f (twice its area long).
Vec3 face_normal(const TriMesh& mesh, int f)
{
  const Face& t = mesh.faces[f];
  return (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]);
}

// Runs work(begin, end) over [0, n) split into `threads` contiguous ranges.
template <class Work>
void parallel_ranges(int n, int threads, const Work& work)
{
  const int nt = std::max(1, std::min(threads, n / 1024 + 1));
  const int chunk = (n + nt - 1) / nt;
  ThreadGroup workers;
  for (int t = 1; t < nt; ++t)
  {
    workers.run([&, t]() { work(std::min(n, t * chunk), std::min(n, (t + 1) * chunk)); });
  }
  work(0, std::min(n, chunk));
  workers.join();
}
} // namespace

double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double perimeter = la + lb + lc;
  const double longest = std::max({ la, lb, lc });
  if (perimeter == 0.0 || longest == 0.0)
  {
    return 0.0;
  }
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double inradius = 2.0 * area / perimeter;
  return (6.0 / std::sqrt(3.0)) * inradius / longest;
}

double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  // The smallest angle is the one opposite the shortest side. The other corners are computed
  // too when that is not clear from the rounded values: a second side as short to 1e-6, or an
  // angle under a degree (where the cross product's rounding is large against the angle).
  // The result is the minimum of the three corner angles either way.
  const double sa = (b - c).squaredNorm(), sb = (c - a).squaredNorm(), sc = (a - b).squaredNorm();
  const double shortest = std::min({ sa, sb, sc });
  const double near = shortest * (1.0 + 1e-6);
  const int count_near = (sa <= near) + (sb <= near) + (sc <= near);
  double m = sa == shortest ? corner_angle(a, b, c)
    : sb == shortest        ? corner_angle(b, c, a)
                            : corner_angle(c, a, b);
  if (count_near > 1 || m < kPi / 180.0)
  {
    m = std::min({ corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b) });
  }
  return m * 180.0 / kPi;
}

QualityResult compute_quality(const TriMesh& mesh, const QualityOptions& options)
{
  validate_mesh(mesh);
  if (!(options.degenerate_tolerance >= 0.0))
  {
    throw InvalidParameter("degenerate_tolerance must be >= 0");
  }
  QualityResult r;
  const int nf = mesh.num_faces();
  r.triangles = nf;
  r.quality.resize(nf);
  r.min_angle.resize(nf);
  const double diag = bounding_box_diagonal(mesh.points);
  r.q_min = std::numeric_limits<double>::infinity();
  r.theta_min = std::numeric_limits<double>::infinity();
  double q_sum = 0.0, theta_sum = 0.0;
  int below_30 = 0;
  for (int f = 0; f < nf; ++f)
  {
    const Vec3& a = mesh.points[mesh.faces[f][0]];
    const Vec3& b = mesh.points[mesh.faces[f][1]];
    const Vec3& c = mesh.points[mesh.faces[f][2]];
    const double q = triangle_quality(a, b, c);
    const double t = triangle_min_angle(a, b, c);
    r.quality[f] = q;
    r.min_angle[f] = t;
    r.q_min = std::min(r.q_min, q);
    r.theta_min = std::min(r.theta_min, t);
    q_sum += q;
    theta_sum += t;
    below_30 += t < 30.0;
    r.degenerate_triangles += degenerate_triangle(a, b, c, diag, options.degenerate_tolerance);
  }
  r.q_avg = q_sum / nf;
  r.theta_min_avg = theta_sum / nf;
  r.pct_theta_lt_30 = 100.0 * below_30 / nf;
  report_progress(options.progress, 0.5);

  const Topology topo(mesh);
  int regular = 0;
  for (int v = 0; v < topo.num_vertices(); ++v)
  {
    if (!topo.is_used(v))
    {
      continue;
    }
    ++r.vertices;
    const int want = topo.is_boundary_vertex(v) ? 4 : 6;
    regular += topo.valence(v) == want;
  }
  r.irregular_vertices = r.vertices - regular;
  r.regular_vertex_pct = r.vertices > 0 ? 100.0 * regular / r.vertices : 0.0;
  r.boundary_loops = static_cast<int>(topo.boundary_loops().size());
  r.nonmanifold_edges = topo.num_nonmanifold_edges();
  r.euler = topo.euler_characteristic();
  report_progress(options.progress, 1.0);
  return r;
}

std::vector<char> folded_triangles(const TriMesh& mesh, const ClosestPointQuery& reference,
  int threads)
{
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  const int nf = mesh.num_faces();
  std::vector<char> folded(nf, 0);
  if (reference.empty())
  {
    return folded;
  }
  parallel_ranges(nf, threads, [&](int begin, int end) {
    for (int f = begin; f < end; ++f)
    {
      folded[f] = face_folded_against(mesh, f, reference);
    }
  });
  return folded;
}

bool face_folded_against(const TriMesh& mesh, int f, const ClosestPointQuery& reference)
{
  const Face& t = mesh.faces[f];
  return triangle_folded_against(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
    reference);
}

bool triangle_folded_against(const Vec3& a, const Vec3& b, const Vec3& c,
  const ClosestPointQuery& reference)
{
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() == 0.0)
  {
    return false; // zero area: the dot product below would be 0 too
  }
  return n.dot(face_normal(reference.mesh(), reference.closest((a + b + c) / 3.0).face)) < 0.0;
}

int count_folded(const std::vector<char>& folded)
{
  return static_cast<int>(std::count(folded.begin(), folded.end(), 1));
}

std::vector<Vec3> sample_surface(const TriMesh& mesh, int count)
{
  std::vector<Vec3> out;
  std::vector<char> used(mesh.points.size(), 0);
  for (const Face& f : mesh.faces)
  {
    for (int v : f)
    {
      used[v] = 1;
    }
  }
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (used[v])
    {
      out.push_back(mesh.points[v]);
    }
  }
  if (count <= 0)
  {
    return out;
  }
  std::vector<double> area(mesh.faces.size());
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const Face& t = mesh.faces[f];
    area[f] = 0.5 * (mesh.points[t[1]] - mesh.points[t[0]]).cross(mesh.points[t[2]] - mesh.points[t[0]]).norm();
    total += area[f];
  }
  if (!(total > 0.0))
  {
    return out;
  }
  out.reserve(out.size() + count);
  // Error diffusion keeps the running number of samples at round(cumulative expected count),
  // so the counts add up to `count` exactly and small faces still get their share on average.
  // Positions inside a face follow the R2 low-discrepancy sequence (Roberts 2018), folded
  // into the triangle, with one global index so that neighbouring faces do not repeat.
  const double g = 1.32471795724474602596; // plastic number
  const double a1 = 1.0 / g, a2 = 1.0 / (g * g);
  double cumulative = 0.0;
  long emitted = 0, index = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    cumulative += area[f] / total * count;
    const long target = std::min<long>(count, std::lround(cumulative));
    const Vec3& a = mesh.points[mesh.faces[f][0]];
    const Vec3 e1 = mesh.points[mesh.faces[f][1]] - a, e2 = mesh.points[mesh.faces[f][2]] - a;
    for (; emitted < target; ++emitted, ++index)
    {
      double u = std::fmod(0.5 + a1 * (index + 1), 1.0);
      double v = std::fmod(0.5 + a2 * (index + 1), 1.0);
      if (u + v > 1.0)
      {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      out.push_back(a + u * e1 + v * e2);
    }
  }
  return out;
}

DistanceResult compute_distance(const TriMesh& mesh, const TriMesh& reference,
  const DistanceOptions& options)
{
  validate_mesh(mesh);
  validate_mesh(reference);
  // Each sample is a point (24 bytes) on each surface plus its closest-point query: 10 million
  // per surface is about 0.5 GB and minutes; more is refused rather than allocated.
  constexpr int kMaxSamples = 10000000;
  if (options.samples < 0 || options.samples > kMaxSamples)
  {
    throw InvalidParameter("the number of distance samples must be in [0, " +
      std::to_string(kMaxSamples) + "], got " + std::to_string(options.samples));
  }
  if (options.threads < 0)
  {
    throw InvalidParameter("the number of threads must be >= 0, got " +
      std::to_string(options.threads));
  }
  int threads = options.threads;
  if (threads == 0)
  {
    threads = std::max(1u, std::thread::hardware_concurrency());
  }
  int samples = options.samples;
  if (samples == 0)
  {
    samples = std::clamp(4 * std::max(mesh.num_faces(), reference.num_faces()), 50000, 1000000);
  }
  DistanceResult r;
  r.reference_diagonal = bounding_box_diagonal(reference.points);
  // Build the two trees and the two sample sets on two threads.
  std::unique_ptr<ClosestPointQuery> to_mesh_ptr;
  std::vector<Vec3> from_ref;
  auto second = [&]() {
    to_mesh_ptr = std::make_unique<ClosestPointQuery>(mesh);
    from_ref = sample_surface(reference, samples);
  };
  // What the helper throws (out of memory) is rethrown here by join().
  ThreadGroup helper;
  if (threads > 1)
  {
    helper.run(second);
  }
  const ClosestPointQuery to_ref(reference);
  const std::vector<Vec3> from_mesh = sample_surface(mesh, samples);
  if (threads > 1)
  {
    helper.join();
  }
  else
  {
    second();
  }
  const ClosestPointQuery& to_mesh = *to_mesh_ptr;
  report_progress(options.progress, 0.05);
  r.samples_mesh = static_cast<int>(from_mesh.size());
  r.samples_ref = static_cast<int>(from_ref.size());
  const OneSided a = measure(from_mesh, to_ref, threads, options.progress, 0.05, 0.5);
  const OneSided b = measure(from_ref, to_mesh, threads, options.progress, 0.5, 1.0);
  r.hausdorff_mesh_to_ref = a.max;
  r.hausdorff_ref_to_mesh = b.max;
  r.rms_mesh_to_ref = a.rms;
  r.rms_ref_to_mesh = b.rms;
  r.hausdorff = std::max(a.max, b.max);
  r.rms = std::max(a.rms, b.rms);
  r.folded = folded_triangles(mesh, to_ref, threads);
  r.folded_triangles = count_folded(r.folded);
  r.folded_triangles_pct =
    mesh.num_faces() > 0 ? 100.0 * r.folded_triangles / mesh.num_faces() : 0.0;
  if (r.reference_diagonal > 0.0)
  {
    r.hausdorff_pct_diag = 100.0 * r.hausdorff / r.reference_diagonal;
    r.rms_pct_diag = 100.0 * r.rms / r.reference_diagonal;
  }
  return r;
}

} // namespace srmesh
