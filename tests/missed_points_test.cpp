// missed_points: where a remeshed surface misses its input (the remesher pins sites there).
#include "remesh/remesh.h"

#include "mesh/topology.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace srmesh;

TEST(MissedPoints, FindsTheTipsFarthestFirstAndThinsThem)
{
  const TriMesh output = test::icosphere(4);
  TriMesh input = output;
  // Two tips: vertex 0 pulled out to radius 1.3, vertex 1 to 1.2, and a neighbour of vertex 0
  // to 1.25 (thinned away by a spacing larger than their distance).
  const Topology topo(input);
  const Face& f = input.faces[*topo.vertex_faces_begin(0)];
  const int near0 = f[0] != 0 ? f[0] : f[1];
  ASSERT_NE(near0, 1);
  input.points[0] *= 1.3;
  input.points[1] *= 1.2;
  input.points[near0] *= 1.25;
  const MissedPoints all = missed_points(input, output, 0.1, 0.0, 10);
  ASSERT_EQ(all.vertices.size(), 3u);
  EXPECT_EQ(all.vertices[0], 0);
  EXPECT_EQ(all.vertices[1], near0);
  EXPECT_EQ(all.vertices[2], 1);
  EXPECT_NEAR(all.max_distance, 0.3, 0.01);
  const MissedPoints thinned = missed_points(input, output, 0.1, 0.5, 10);
  ASSERT_EQ(thinned.vertices.size(), 2u);
  EXPECT_EQ(thinned.vertices[0], 0);
  EXPECT_EQ(thinned.vertices[1], 1);
  const MissedPoints capped = missed_points(input, output, 0.1, 0.0, 1);
  EXPECT_EQ(capped.vertices, std::vector<int>{ 0 });
  const MissedPoints none = missed_points(input, output, 0.31, 0.0, 10);
  EXPECT_TRUE(none.vertices.empty());
  EXPECT_NEAR(none.max_distance, 0.3, 0.01);
  // One thread gives the same answer.
  EXPECT_EQ(missed_points(input, output, 0.1, 0.5, 10, 1).vertices, thinned.vertices);
}

TEST(MissedPoints, BadArguments)
{
  const TriMesh mesh = test::icosahedron();
  try
  {
    missed_points(mesh, mesh, -1.0, 0.0, 10);
    FAIL();
  }
  catch (const InvalidParameter& e)
  {
    EXPECT_STREQ(e.what(), "missed points: the threshold and the spacing must be at least 0");
  }
  TriMesh empty;
  empty.points = mesh.points;
  try
  {
    missed_points(mesh, empty, 0.1, 0.0, 10);
    FAIL();
  }
  catch (const ProcessingError& e)
  {
    EXPECT_STREQ(e.what(), "missed points: the output has no triangles");
  }
}
