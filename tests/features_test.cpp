// Feature-preserving stitching (stitch/features.h) on procedural meshes with known creases.
#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/features.h"
#include "stitch/relax.h"
#include "stitch/stitch.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

using namespace srmesh;

namespace
{

// Axis-aligned box [-a, a] x [-b, b] x [-c, c], every side an n x n grid of quads split into
// triangles, welded, oriented outwards.
TriMesh box(int n, double a = 1.0, double b = 1.0, double c = 1.0)
{
  TriMesh m;
  std::map<std::tuple<long, long, long>, int> index;
  auto vertex = [&](const Vec3& p) {
    const auto key = std::make_tuple(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
      std::lround(p.z() * 1e6));
    auto it = index.find(key);
    if (it != index.end())
    {
      return it->second;
    }
    m.points.push_back(p);
    return index[key] = static_cast<int>(m.points.size()) - 1;
  };
  const Vec3 half(a, b, c);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { -1, 1 })
    {
      // u, v span the side with u x v pointing along sign * axis.
      const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      std::vector<std::vector<int>> id(n + 1, std::vector<int>(n + 1));
      for (int i = 0; i <= n; ++i)
      {
        for (int j = 0; j <= n; ++j)
        {
          Vec3 p;
          p[axis] = sign * half[axis];
          p[ua] = half[ua] * (2.0 * i / n - 1.0);
          p[va] = half[va] * (2.0 * j / n - 1.0);
          id[i][j] = vertex(p);
        }
      }
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          const int p00 = id[i][j], p10 = id[i + 1][j], p01 = id[i][j + 1], p11 = id[i + 1][j + 1];
          if (sign > 0)
          {
            m.faces.push_back({ p00, p10, p11 });
            m.faces.push_back({ p00, p11, p01 });
          }
          else
          {
            m.faces.push_back({ p00, p11, p10 });
            m.faces.push_back({ p00, p01, p11 });
          }
        }
      }
    }
  }
  return m;
}

// An icosphere pushed radially onto the box: on the box, but its edges ignore the creases.
TriMesh sphere_on_box(int levels, const Vec3& half)
{
  TriMesh m = test::icosphere(levels, 1.0);
  for (Vec3& p : m.points)
  {
    const Vec3 q = p.cwiseQuotient(half);
    p = p / q.cwiseAbs().maxCoeff();
  }
  return m;
}

// Largest distance from the input's vertices to `mesh` (one side of the Hausdorff distance,
// the side that sees cut creases).
double max_distance_from(const TriMesh& input, const TriMesh& mesh)
{
  const ClosestPointQuery q(mesh);
  double d = 0;
  for (const Vec3& p : input.points)
  {
    d = std::max(d, std::sqrt(q.closest(p).distance2));
  }
  return d;
}

double min_angle(const TriMesh& m)
{
  double a = 180;
  for (const Face& f : m.faces)
  {
    a = std::min(a, triangle_min_angle(m.points[f[0]], m.points[f[1]], m.points[f[2]]));
  }
  return a;
}

} // namespace

TEST(FeatureLines, BoxHasTwelveCreasesAndSixSides)
{
  const int n = 6;
  const TriMesh b = box(n);
  const FeatureLines lines = detect_features(b, 45.0);
  EXPECT_EQ(lines.num_feature_edges, 12 * n);
  EXPECT_EQ(lines.chains.size(), 12u);
  EXPECT_EQ(lines.num_regions, 6);
  int corners = 0;
  for (char c : lines.corner)
  {
    corners += c;
  }
  EXPECT_EQ(corners, 8);
  for (const auto& chain : lines.chains)
  {
    EXPECT_EQ(chain.size(), static_cast<std::size_t>(n + 1));
    EXPECT_TRUE(lines.corner[chain.front()] && lines.corner[chain.back()]);
  }
}

TEST(FeatureLines, SmoothSphereHasNone)
{
  const FeatureLines lines = detect_features(test::icosphere(3), 45.0);
  EXPECT_EQ(lines.num_feature_edges, 0);
  EXPECT_TRUE(lines.chains.empty());
  EXPECT_EQ(lines.num_regions, 1);
}

TEST(FeatureLines, ThresholdDecides)
{
  // A box's creases are 90 degrees: none above 95.
  EXPECT_EQ(detect_features(box(4), 95.0).num_feature_edges, 0);
  EXPECT_THROW(detect_features(box(4), 0.0), InvalidParameter);
  EXPECT_THROW(detect_features(box(4), 180.0), InvalidParameter);
}

TEST(FeatureLines, ClosedLoopIsSplitIntoThreeChains)
{
  // A cylinder-like prism: the rim of a cube side cut by a fold along a closed line. Use a
  // torus made of 4 x 4 quads: every edge between the square tube's sides is a closed crease.
  const TriMesh t = test::torus(16, 4, 3.0, 1.0);
  const FeatureLines lines = detect_features(t, 45.0);
  // 4 closed creases around the tube (the minor circle has 4 segments: 90-degree folds), each
  // split into 3 open chains at arc-length thirds.
  EXPECT_EQ(lines.chains.size(), 12u);
  for (const auto& chain : lines.chains)
  {
    EXPECT_GE(chain.size(), 2u);
    EXPECT_TRUE(lines.corner[chain.front()] && lines.corner[chain.back()]);
  }
}

// The remedy on a box: an unaligned mesh on the box is constrained and relaxed; the box's
// creases and corners must be reproduced (Hausdorff small), and far better than by the
// ordinary relaxation.
TEST(FeatureConstraints, ReproduceTheCreasesOfABox)
{
  const Vec3 half(1.0, 0.7, 0.5);
  const TriMesh input = box(16, half.x(), half.y(), half.z());
  const double diag = bounding_box_diagonal(input.points);
  const SurfaceProjector projector(input);

  TriMesh plain = sphere_on_box(3, half);
  for (Vec3& p : plain.points)
  {
    p = projector.onto_surface(p).point;
  }
  TriMesh feat = plain;
  RelaxOptions ro;
  relax_on_surface(plain, projector, ro);
  const double plain_error = max_distance_from(input, plain);

  const FeatureLines lines = detect_features(input, 45.0);
  const FeatureProjector fp(input, lines);
  FeatureConstraints fc = constrain_to_features(feat, fp);
  EXPECT_EQ(fc.chains_found, 12);
  EXPECT_EQ(fc.chains_skipped, 0);
  relax_with_features(feat, projector, fp, fc, 10, 0.5);
  absorb_flat_apexes(feat, fp, fc);
  relax_with_features(feat, projector, fp, fc, 5, 0.5);
  flip_with_features(feat, fc);
  optimize_with_features(feat, projector, fp, fc, 30.0, 8);
  const double feat_error = max_distance_from(input, feat);

  EXPECT_GT(plain_error, 0.02 * diag) << "the ordinary relaxation cuts the box's corners";
  EXPECT_LT(feat_error, 0.004 * diag) << "the feature lines are followed";
  // Every corner of the box is an output vertex, exactly.
  int corners = 0;
  for (int v = 0; v < feat.num_vertices(); ++v)
  {
    if (fc.kind[v] == FeatureConstraints::Corner)
    {
      ++corners;
      EXPECT_NEAR(feat.points[v].cwiseAbs().cwiseQuotient(half).minCoeff(), 1.0, 1e-12);
    }
  }
  EXPECT_EQ(corners, 8);
  // Line vertices lie on two sides of the box at once (on an edge line).
  for (int v = 0; v < feat.num_vertices(); ++v)
  {
    if (fc.kind[v] == FeatureConstraints::OnLine)
    {
      const Vec3 q = feat.points[v].cwiseAbs().cwiseQuotient(half);
      int on = 0;
      for (int k = 0; k < 3; ++k)
      {
        on += std::abs(q[k] - 1.0) < 1e-9;
      }
      EXPECT_EQ(on, 2) << "vertex " << v;
    }
  }
  // Shapes: no sliver, still a closed manifold with the same connectivity size.
  EXPECT_GT(min_angle(feat), 15.0);
  const Topology topo(feat);
  EXPECT_TRUE(topo.is_manifold());
  EXPECT_EQ(topo.euler_characteristic(), 2);
  EXPECT_EQ(feat.faces.size(), plain.faces.size());
}

TEST(FeatureConstraints, EdgesAlongTheLinesAreNeverFlipped)
{
  const Vec3 half(1.0, 1.0, 1.0);
  const TriMesh input = box(12);
  const SurfaceProjector projector(input);
  TriMesh m = sphere_on_box(3, half);
  for (Vec3& p : m.points)
  {
    p = projector.onto_surface(p).point;
  }
  const FeatureLines lines = detect_features(input, 45.0);
  const FeatureProjector fp(input, lines);
  FeatureConstraints fc = constrain_to_features(m, fp);
  ASSERT_FALSE(fc.line_edges.empty());
  flip_with_features(m, fc, 60.0, 0.0, 5); // flip whatever can be flipped
  const Topology topo(m);
  for (const auto& e : fc.line_edges)
  {
    EXPECT_GE(topo.find_edge(e[0], e[1]), 0) << "line edge " << e[0] << "-" << e[1];
  }
}

TEST(FeatureConstraints, FinishDeclinesSmoothInput)
{
  const TriMesh sphere = test::icosphere(4);
  TriMesh out = test::icosphere(2);
  const SurfaceProjector projector(sphere);
  StitchOptions options;
  StitchResult result;
  const TriMesh before = out;
  EXPECT_FALSE(finish_with_features(out, sphere, projector, options, result));
  EXPECT_EQ(out.points, before.points);
  options.features.enabled = false;
  EXPECT_FALSE(finish_with_features(out, box(4), SurfaceProjector(box(4)), options, result));
}

TEST(FeatureSelection, ScoreOfAKnownMesh)
{
  const TriMesh b = box(4);
  const FinishScore s = score_finish(b, b);
  EXPECT_NEAR(s.max_distance_pct, 0.0, 1e-12);
  EXPECT_NEAR(s.min_angle, 45.0, 1e-9);       // right isosceles triangles
  EXPECT_NEAR(s.pct_under_30, 0.0, 1e-12);
  const double q = (6.0 / std::sqrt(3.0)) * (1.0 / (2.0 + std::sqrt(2.0))) / std::sqrt(2.0);
  EXPECT_NEAR(s.mean_quality, q, 1e-9);
  EXPECT_GE(s.failures, 1); // Qavg 0.72 < 0.85
}

TEST(FeatureSelection, Rules)
{
  FinishScore feat, plain;
  feat.mean_quality = plain.mean_quality = 0.86;
  feat.max_distance_pct = plain.max_distance_pct = 1.0;
  feat.failures = 1;
  plain.failures = 2;
  EXPECT_TRUE(prefer_features(feat, plain)) << "fewer targets missed";
  feat.failures = 3;
  EXPECT_FALSE(prefer_features(feat, plain));
  feat.failures = plain.failures;
  feat.mean_quality = 0.80;
  feat.max_distance_pct = 0.7;
  EXPECT_TRUE(prefer_features(feat, plain)) << "tie: distance 30 % smaller";
  feat.mean_quality = 0.90;
  feat.max_distance_pct = 1.15;
  EXPECT_FALSE(prefer_features(feat, plain)) << "tie: distance 15 % larger";
  feat.max_distance_pct = 1.05;
  EXPECT_TRUE(prefer_features(feat, plain)) << "tie, close distances: better quality";
  feat.mean_quality = 0.85;
  EXPECT_FALSE(prefer_features(feat, plain));
}
