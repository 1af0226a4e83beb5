// Quality statistics and two-sided distances against hand-computed values on tiny meshes.
#include "quality/quality.h"
#include "mesh/closest_point.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

using namespace srmesh;

namespace
{
TriMesh single(const Vec3& a, const Vec3& b, const Vec3& c)
{
  TriMesh m;
  m.points = { a, b, c };
  m.faces = { { 0, 1, 2 } };
  return m;
}

TriMesh translated(TriMesh m, const Vec3& t)
{
  for (Vec3& p : m.points)
  {
    p += t;
  }
  return m;
}
} // namespace

TEST(TriangleQuality, EquilateralIsOne)
{
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(1, std::sqrt(3.0), 0);
  EXPECT_NEAR(triangle_quality(a, b, c), 1.0, 1e-12);
  EXPECT_NEAR(triangle_min_angle(a, b, c), 60.0, 1e-10);
  // Invariant under scaling and rigid motion.
  EXPECT_NEAR(triangle_quality(5 * a + Vec3(1, 2, 3), 5 * c + Vec3(1, 2, 3), 5 * b + Vec3(1, 2, 3)),
    1.0, 1e-12);
}

TEST(TriangleQuality, RightTriangles)
{
  // Isosceles right triangle, legs 1: r = 1 / (2 + sqrt 2), longest edge sqrt 2.
  const double q_iso = (6 / std::sqrt(3.0)) * (1 / (2 + std::sqrt(2.0))) / std::sqrt(2.0);
  EXPECT_NEAR(triangle_quality(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)), q_iso, 1e-12);
  EXPECT_NEAR(q_iso, 0.7174389352, 1e-9);
  EXPECT_NEAR(triangle_min_angle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)), 45.0, 1e-10);
  // 30-60-90 triangle with sides 1, sqrt 3, 2: r = (sqrt 3 - 1) / 2, Q = (3 - sqrt 3) / 2.
  const Vec3 a(0, 0, 0), b(std::sqrt(3.0), 0, 0), c(0, 1, 0);
  EXPECT_NEAR(triangle_quality(a, b, c), (3 - std::sqrt(3.0)) / 2, 1e-12);
  EXPECT_NEAR(triangle_min_angle(a, b, c), 30.0, 1e-10);
}

TEST(TriangleQuality, KnownSliver)
{
  // Base 1, apex height 0.1 above the midpoint: area 0.05, sides 1 and 2 x sqrt(0.26).
  // Q = (6/sqrt 3) * (2 * 0.05 / (1 + 2 sqrt 0.26)) / 1 = 0.171506828...; smallest angle
  // atan(0.1 / 0.5) = 11.3099325 degrees.
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, 0.1, 0);
  EXPECT_NEAR(triangle_quality(a, b, c), 0.17150682848346, 1e-12);
  EXPECT_NEAR(triangle_min_angle(a, b, c), 11.309932474020215, 1e-10);
  // A needle: three nearly collinear points still get an accurate tiny angle.
  EXPECT_NEAR(triangle_min_angle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1e-9, 0)),
    std::atan2(1e-9, 2.0) * 180 / M_PI, 1e-15);
}

TEST(TriangleQuality, MinAngleIsTheSmallestOfTheThreeCornersExactly)
{
  // triangle_min_angle computes one corner when the shortest side is clear; it must give, bit
  // for bit, the smallest of the three corner angles: on random, isosceles, equilateral, thin
  // and collapsed triangles.
  auto corner = [](const Vec3& p, const Vec3& q, const Vec3& r) {
    const Vec3 u = q - p, v = r - p;
    return u.squaredNorm() == 0 || v.squaredNorm() == 0 ? 0.0
                                                        : std::atan2(u.cross(v).norm(), u.dot(v));
  };
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  auto random = [&] { return Vec3(n(rng), n(rng), n(rng)); };
  for (int i = 0; i < 60000; ++i)
  {
    const Vec3 a = random(), b = random();
    const Vec3 m = 0.5 * (a + b);
    const Vec3 side = (b - a).cross(random()).normalized();
    Vec3 c = random();
    switch (i % 5)
    {
      case 1: c = m + side * (b - a).norm() * std::sqrt(0.75); break; // equilateral
      case 2: c = m + side * n(rng) * std::pow(10.0, -(i % 13)); break; // isosceles to needle
      case 3: c = a + (b - a) * 1e-7 + random() * 1e-3; break;       // two corners close
      case 4: c = (i % 2) ? b : a + 0.5 * (b - a);                    // collapsed
    }
    const double expected =
      std::min({ corner(a, b, c), corner(b, c, a), corner(c, a, b) }) * 180.0 / M_PI;
    ASSERT_EQ(triangle_min_angle(a, b, c), expected) << "triangle " << i;
  }
}

TEST(ClosestPoint, TreeGivesTheBruteForceAnswer)
{
  // The tree's nearest distance equals the least over all triangles tested in turn, for points
  // on, near and far from a torus, over all its faces and over half of them; also far from the
  // origin, where the rounding of both distances is largest against the plane test's slack.
  for (const Vec3& offset : { Vec3(0, 0, 0), Vec3(1e5, -2e5, 3e5) })
  {
    TriMesh torus = test::torus(40, 20, 2.0, 0.5);
    for (Vec3& x : torus.points)
    {
      x += offset;
    }
    std::vector<int> every(torus.num_faces()), half;
    for (int f = 0; f < torus.num_faces(); ++f)
    {
      every[f] = f;
      if (f % 2 == 0)
      {
        half.push_back(f);
      }
    }
    const ClosestPointQuery all(torus), some(torus, half);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 3000; ++i)
    {
      const Vec3 p = i % 3 == 0 ? torus.points[i % torus.num_vertices()]
                                : Vec3(Vec3(u(rng), u(rng), u(rng) / 3) + offset);
      for (const bool subset : { false, true })
      {
        double best = std::numeric_limits<double>::infinity();
        for (const int f : subset ? half : every)
        {
          const Face& t = torus.faces[f];
          const Vec3 q = closest_point_on_triangle(p, torus.points[t[0]], torus.points[t[1]], torus.points[t[2]]);
          best = std::min(best, (q - p).squaredNorm());
        }
        const ClosestPointQuery::Hit hit = (subset ? some : all).closest(p);
        ASSERT_EQ(hit.distance2, best) << "point " << i << (subset ? " (subset)" : "");
        const Face& t = torus.faces[hit.face];
        EXPECT_EQ(hit.point, closest_point_on_triangle(p, torus.points[t[0]], torus.points[t[1]], torus.points[t[2]]));
      }
    }
  }
}

TEST(ClosestPoint, FacingGivesTheBruteForceAnswerOverTheFacingTriangles)
{
  // closest_facing equals the least distance over the triangles whose normal has a positive dot
  // product with the given one; with a zero normal no triangle faces it.
  const TriMesh torus = test::torus(30, 16, 2.0, 0.5);
  const ClosestPointQuery query(torus);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 1000; ++i)
  {
    const Vec3 p(u(rng), u(rng), u(rng) / 3);
    const Vec3 n(u(rng), u(rng), u(rng));
    double best = std::numeric_limits<double>::infinity();
    for (const Face& t : torus.faces)
    {
      const Vec3 &a = torus.points[t[0]], &b = torus.points[t[1]], &c = torus.points[t[2]];
      if ((b - a).cross(c - a).dot(n) > 0.0)
      {
        best = std::min(best, (closest_point_on_triangle(p, a, b, c) - p).squaredNorm());
      }
    }
    const ClosestPointQuery::Hit hit = query.closest_facing(p, n);
    ASSERT_GE(hit.face, 0) << "point " << i;
    ASSERT_EQ(hit.distance2, best) << "point " << i;
  }
  EXPECT_EQ(query.closest_facing(Vec3(0, 0, 0), Vec3::Zero()).face, -1);
}

TEST(ClosestPoint, ALargeMeshEqualByteForByteSharesTheTreeAndAChangedOneGetsItsOwn)
{
  // Trees over 100k faces or more are remembered with a copy of their mesh: a second mesh with
  // the same bytes gets the remembered tree, one point moved gives a new tree.
  const TriMesh a = test::torus(320, 160, 2.0, 0.5);
  ASSERT_GE(a.num_faces(), 100000);
  TriMesh b = a;
  const ClosestPointQuery qa(a);
  const ClosestPointQuery qb(b);
  const Vec3 p(2.6, 0.1, 0.05);
  const ClosestPointQuery::Hit ha = qa.closest(p), hb = qb.closest(p);
  EXPECT_EQ(ha.face, hb.face);
  EXPECT_EQ(ha.point, hb.point);
  EXPECT_EQ(&qb.mesh(), &b);
  // Move the vertices of the face hit outwards: the new tree must see them there.
  for (const int v : b.faces[ha.face])
  {
    b.points[v] *= 1.2;
  }
  const ClosestPointQuery qc(b);
  const ClosestPointQuery::Hit hc = qc.closest(p);
  EXPECT_NE(hc.point, ha.point);
  double best = std::numeric_limits<double>::infinity();
  for (const Face& t : b.faces)
  {
    best = std::min(best, (closest_point_on_triangle(p, b.points[t[0]], b.points[t[1]], b.points[t[2]]) - p).squaredNorm());
  }
  EXPECT_EQ(hc.distance2, best);
  // The first query still answers for its own mesh.
  EXPECT_EQ(qa.closest(p).point, ha.point);
}

TEST(TriangleQuality, DegenerateTrianglesAreZero)
{
  // Collinear and coincident corners.
  EXPECT_EQ(triangle_quality(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)), 0.0);
  EXPECT_EQ(triangle_min_angle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)), 0.0);
  EXPECT_EQ(triangle_quality(Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)), 0.0);
  EXPECT_EQ(triangle_min_angle(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)), 0.0);
}

TEST(MeshQuality, IcosahedronAllValenceFive)
{
  const QualityResult r = compute_quality(test::icosahedron(1.5));
  EXPECT_EQ(r.vertices, 12);
  EXPECT_EQ(r.triangles, 20);
  EXPECT_NEAR(r.q_min, 1.0, 1e-9);
  EXPECT_NEAR(r.q_avg, 1.0, 1e-9);
  EXPECT_NEAR(r.theta_min, 60.0, 1e-7);
  EXPECT_NEAR(r.theta_min_avg, 60.0, 1e-7);
  EXPECT_EQ(r.pct_theta_lt_30, 0.0);
  EXPECT_EQ(r.regular_vertex_pct, 0.0); // every vertex has valence 5
  EXPECT_EQ(r.irregular_vertices, 12);
  EXPECT_EQ(r.boundary_loops, 0);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(r.degenerate_triangles, 0);
  ASSERT_EQ(r.quality.size(), 20u);
  ASSERT_EQ(r.min_angle.size(), 20u);
}

TEST(MeshQuality, IcosphereInteriorIsMostlyRegular)
{
  // Level-2 icosphere: 162 vertices, 12 of valence 5, the other 150 of valence 6.
  const QualityResult r = compute_quality(test::icosphere(2));
  EXPECT_EQ(r.vertices, 162);
  EXPECT_EQ(r.irregular_vertices, 12);
  EXPECT_NEAR(r.regular_vertex_pct, 100.0 * 150 / 162, 1e-12);
  EXPECT_EQ(r.euler, 2);
}

TEST(MeshQuality, FlatGridWithBoundary)
{
  // 4 x 3 squares, every square split along the same diagonal: interior vertices have valence
  // 6, the 10 non-corner boundary vertices valence 4 (regular), the 4 corners 2 or 3.
  const QualityResult r = compute_quality(test::grid(4, 3, 4.0, 3.0));
  EXPECT_EQ(r.vertices, 20);
  EXPECT_EQ(r.triangles, 24);
  EXPECT_EQ(r.irregular_vertices, 4);
  EXPECT_NEAR(r.regular_vertex_pct, 80.0, 1e-12);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.euler, 1);
  EXPECT_NEAR(r.q_min, 0.7174389352, 1e-9); // all isosceles right triangles
  EXPECT_NEAR(r.q_avg, 0.7174389352, 1e-9);
  EXPECT_NEAR(r.theta_min, 45.0, 1e-9);
  EXPECT_EQ(r.pct_theta_lt_30, 0.0);
  // Checkerboard diagonals: interior valences alternate 8 and 4, nothing is regular.
  const QualityResult alt = compute_quality(test::grid(2, 2, 1.0, 1.0, true));
  EXPECT_EQ(alt.regular_vertex_pct, 0.0);
}

TEST(MeshQuality, DegenerateAndUnusedVertices)
{
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 5, 5, 5 } /* unused */,
    { 0.5, 0.5 + 1e-15, 0 } };
  m.faces = { { 0, 1, 2 }, { 0, 1, 3 } /* collinear */, { 1, 2, 5 } /* 1e-15 sliver */ };
  const QualityResult r = compute_quality(m);
  EXPECT_EQ(r.vertices, 5); // the unused point is not counted
  EXPECT_EQ(r.triangles, 3);
  EXPECT_EQ(r.degenerate_triangles, 2);
  EXPECT_EQ(r.q_min, 0.0);
  EXPECT_EQ(r.theta_min, 0.0);
  EXPECT_NEAR(r.pct_theta_lt_30, 200.0 / 3.0, 1e-12);
  QualityOptions strict;
  strict.degenerate_tolerance = 0.0; // only exactly zero area
  EXPECT_EQ(compute_quality(m, strict).degenerate_triangles, 1);
}

TEST(MeshQuality, RejectsInvalidInput)
{
  EXPECT_THROW(compute_quality(TriMesh{}), InvalidInput);
  TriMesh nan = single(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, NAN, 0));
  EXPECT_THROW(compute_quality(nan), InvalidInput);
  QualityOptions bad;
  bad.degenerate_tolerance = -1;
  EXPECT_THROW(compute_quality(test::icosahedron(), bad), InvalidParameter);
}

TEST(Sampling, AreaWeightedAndOnTheSurface)
{
  // Two triangles with areas 1 and 3 sharing no vertex.
  TriMesh m;
  m.points = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 }, { 10, 0, 0 }, { 13, 0, 0 }, { 10, 2, 0 } };
  m.faces = { { 0, 1, 2 }, { 3, 4, 5 } };
  const std::vector<Vec3> s = sample_surface(m, 4000);
  ASSERT_EQ(s.size(), 6u + 4000u);
  int first = 0;
  for (std::size_t i = 6; i < s.size(); ++i)
  {
    const Vec3& p = s[i];
    EXPECT_EQ(p.z(), 0.0);
    if (p.x() < 5)
    {
      ++first;
      EXPECT_GE(p.x(), 0.0);
      EXPECT_GE(p.y(), 0.0);
      EXPECT_LE(p.x() / 2 + p.y(), 1.0 + 1e-12);
    }
    else
    {
      EXPECT_LE((p.x() - 10) / 3 + p.y() / 2, 1.0 + 1e-12);
    }
  }
  EXPECT_EQ(first, 1000);
  // Deterministic.
  EXPECT_EQ(sample_surface(m, 4000), s);
}

TEST(Distance, MeshAgainstItselfIsZero)
{
  const TriMesh m = test::icosphere(3, 2.0);
  const DistanceResult d = compute_distance(m, m);
  EXPECT_LT(d.hausdorff, 1e-12);
  EXPECT_LT(d.rms, 1e-12);
  EXPECT_NEAR(d.reference_diagonal, 4 * std::sqrt(3.0), 1e-9);
  EXPECT_GT(d.samples_mesh, m.num_vertices());
}

TEST(Distance, TranslatedCopyGivesTheTranslation)
{
  // A convex polyhedron and its translate by t: the Hausdorff distance is |t|, reached at the
  // vertex extreme in the direction of t (the vertices are always sampled).
  const TriMesh m = test::icosphere(2, 1.0);
  const Vec3 t(0.0, 0.0, 0.05);
  const DistanceResult d = compute_distance(translated(m, t), m);
  EXPECT_NEAR(d.hausdorff, 0.05, 1e-12);
  EXPECT_NEAR(d.hausdorff_mesh_to_ref, 0.05, 1e-12);
  EXPECT_NEAR(d.hausdorff_ref_to_mesh, 0.05, 1e-12);
  EXPECT_NEAR(d.hausdorff_pct_diag, 100 * 0.05 / d.reference_diagonal, 1e-10);
  EXPECT_GT(d.rms, 0.0);
  EXPECT_LT(d.rms, 0.05);

  // A flat grid moved along its normal: every sample is exactly |t| away, so RMS = |t| too.
  const TriMesh g = test::grid(8, 8, 1.0, 1.0);
  const DistanceResult dg = compute_distance(translated(g, Vec3(0, 0, 0.01)), g);
  EXPECT_NEAR(dg.hausdorff, 0.01, 1e-12);
  EXPECT_NEAR(dg.rms, 0.01, 1e-12);
  EXPECT_NEAR(dg.hausdorff_pct_diag, 100 * 0.01 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(dg.rms_pct_diag, 100 * 0.01 / std::sqrt(2.0), 1e-9);
}

TEST(Distance, IsTwoSided)
{
  // The unit square against [0,2] x [0,1]: nothing of the small one is off the big one, but
  // the far edge of the big one is 1 away from the small one.
  const TriMesh small = test::grid(4, 4, 1.0, 1.0), big = test::grid(8, 4, 2.0, 1.0);
  const DistanceResult d = compute_distance(small, big);
  EXPECT_LT(d.hausdorff_mesh_to_ref, 1e-12);
  EXPECT_NEAR(d.hausdorff_ref_to_mesh, 1.0, 1e-12);
  EXPECT_NEAR(d.hausdorff, 1.0, 1e-12);
  EXPECT_NEAR(d.hausdorff_pct_diag, 100.0 / std::sqrt(5.0), 1e-9);
  // One-sided RMS from the big square: half of its area is at distance x - 1 for x in [1, 2],
  // mean of (x-1)^2 over [0,2] = 1/6.
  EXPECT_NEAR(d.rms_ref_to_mesh, std::sqrt(1.0 / 6.0), 0.01);
}

TEST(Distance, ThreadCountDoesNotChangeTheResult)
{
  const TriMesh m = test::torus(40, 20, 2.0, 0.5);
  const TriMesh r = test::icosphere(3, 2.2);
  DistanceOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.samples = two.samples = 50000;
  const DistanceResult a = compute_distance(m, r, one), b = compute_distance(m, r, two);
  EXPECT_EQ(a.hausdorff, b.hausdorff);
  EXPECT_NEAR(a.rms, b.rms, 1e-12 * a.rms);
  DistanceOptions bad;
  bad.samples = -1;
  EXPECT_THROW(compute_distance(m, r, bad), InvalidParameter);
}

namespace
{
// `m` with faces 0, stride, 2 * stride, ... (k of them) reversed.
TriMesh with_reversed_faces(TriMesh m, int k, int stride)
{
  for (int i = 0; i < k; ++i)
  {
    std::swap(m.faces[i * stride][1], m.faces[i * stride][2]);
  }
  return m;
}
} // namespace

TEST(Folded, ReversedTrianglesOfAFlatGridAreExactlyTheFolded)
{
  const TriMesh ref = test::grid(10, 10, 1.0, 1.0);
  const ClosestPointQuery query(ref);
  for (int k : { 0, 1, 7, 50 })
  {
    const TriMesh m = with_reversed_faces(ref, k, 3);
    const std::vector<char> folded = folded_triangles(m, query);
    EXPECT_EQ(count_folded(folded), k);
    for (int f = 0; f < m.num_faces(); ++f)
    {
      EXPECT_EQ(folded[f], f % 3 == 0 && f / 3 < k) << f;
    }
    const DistanceResult d = compute_distance(m, ref);
    EXPECT_EQ(d.folded_triangles, k);
    EXPECT_NEAR(d.folded_triangles_pct, 100.0 * k / m.num_faces(), 1e-12);
    EXPECT_EQ(d.folded, folded);
  }
}

TEST(Folded, DoesNotDependOnTheReferenceTriangulation)
{
  // The same square split along the other diagonals: nothing folded; the whole grid turned
  // over: everything folded.
  const TriMesh ref = test::grid(6, 6, 1.0, 1.0, true);
  const TriMesh m = test::grid(9, 5, 1.0, 1.0);
  EXPECT_EQ(compute_distance(m, ref).folded_triangles, 0);
  const TriMesh flipped = with_reversed_faces(m, m.num_faces(), 1);
  const DistanceResult d = compute_distance(flipped, ref);
  EXPECT_EQ(d.folded_triangles, m.num_faces());
  EXPECT_DOUBLE_EQ(d.folded_triangles_pct, 100.0);
}

TEST(Folded, ClosedSphereAgainstItselfAndTurnedInsideOut)
{
  const TriMesh s = test::icosphere(3, 1.0);
  EXPECT_EQ(compute_distance(s, s).folded_triangles, 0);
  // A coarser sphere against a finer one: still nothing folded.
  EXPECT_EQ(compute_distance(test::icosphere(1, 1.0), s).folded_triangles, 0);
  const TriMesh inside_out = with_reversed_faces(s, s.num_faces(), 1);
  EXPECT_EQ(compute_distance(inside_out, s).folded_triangles, s.num_faces());
}

TEST(Folded, ZeroAreaFacesAndThreadsDoNotFold)
{
  TriMesh m = test::grid(4, 4, 1.0, 1.0);
  const ClosestPointQuery query(m);
  m.faces.push_back({ 0, 1, 1 }); // zero area
  const std::vector<char> one = folded_triangles(m, query, 1);
  EXPECT_EQ(count_folded(one), 0);
  const TriMesh torus = test::torus(80, 40, 2.0, 0.5);
  const TriMesh big = with_reversed_faces(torus, 300, 7);
  const ClosestPointQuery torus_query(torus);
  const std::vector<char> serial = folded_triangles(big, torus_query, 1);
  EXPECT_EQ(count_folded(serial), 300);
  EXPECT_EQ(folded_triangles(big, torus_query, 2), serial);
}
