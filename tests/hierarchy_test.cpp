// The semi-regular hierarchy: the 1-to-4 split check on a hand-made triangle (and what it says
// when a level is tampered with), remesh with Connectivity::SemiRegular at 1 and 2 levels
// (every level the split of the one below, the finest the output), and `srmesh remesh
// --hierarchy` / `srmesh stats --hierarchy` end to end.
#include "cli.h"
#include "mesh/topology.h"
#include "remesh/hierarchy.h"
#include "remesh/remesh.h"
#include "remesh_pipeline.h"
#include "test_files.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

using namespace srmesh;

namespace
{
// Triangle (0, 1, 2) and its split: midpoints 3 = {0, 1}, 4 = {1, 2}, 5 = {0, 2}.
struct Split
{
  TriMesh coarse, fine;
  std::vector<std::array<int, 2>> parent;
};

Split one_triangle_split()
{
  Split s;
  s.coarse.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  s.coarse.faces = { { 0, 1, 2 } };
  s.fine.points = s.coarse.points;
  s.fine.points.push_back(Vec3(0.5, 0, 0));
  s.fine.points.push_back(Vec3(0.5, 0.5, 0));
  s.fine.points.push_back(Vec3(0, 0.5, 0));
  s.fine.faces = { { 0, 3, 5 }, { 1, 4, 3 }, { 2, 5, 4 }, { 3, 4, 5 } };
  s.parent = { { -1, -1 }, { -1, -1 }, { -1, -1 }, { 0, 1 }, { 1, 2 }, { 0, 2 } };
  return s;
}

// The number of edges of a mesh.
std::size_t edge_count(const TriMesh& m)
{
  std::set<std::pair<int, int>> e;
  for (const Face& f : m.faces)
  {
    for (int j = 0; j < 3; ++j)
    {
      e.insert(std::minmax(f[j], f[(j + 1) % 3]));
    }
  }
  return e.size();
}

RemeshResult semi_regular(const std::string& name, long target, int levels, RemeshOptions o = {})
{
  o.target_vertices = target;
  o.fit.levels = levels;
  o.connectivity = Connectivity::SemiRegular;
  return cli::run_remesh(cli::read_mesh(test::data_path(name)), o, false, false).core;
}

void expect_hierarchy(const RemeshResult& r, int levels)
{
  const SemiRegularHierarchy& h = r.hierarchy;
  ASSERT_EQ(h.num_levels(), levels);
  const int euler = Topology(r.clean.mesh).euler_characteristic();
  for (int k = 0; k <= levels; ++k)
  {
    const Topology t(h.levels[k]);
    EXPECT_TRUE(t.is_manifold()) << "level " << k;
    EXPECT_EQ(t.euler_characteristic(), euler) << "level " << k;
    if (k > 0)
    {
      EXPECT_EQ(check_subdivision_connectivity(h.levels[k - 1], h.levels[k], h.parent_edge[k]), "")
        << "level " << k;
      EXPECT_EQ(h.levels[k].points.size(), h.levels[k - 1].points.size() + edge_count(h.levels[k - 1]));
      EXPECT_EQ(h.levels[k].faces.size(), 4 * h.levels[k - 1].faces.size());
    }
  }
  EXPECT_EQ(h.levels.back().points, r.mesh.points);
  EXPECT_EQ(h.levels.back().faces, r.mesh.faces);
  EXPECT_EQ(r.face_segment.size(), r.mesh.faces.size());
}

std::string temp_dir()
{
  return test::test_directory("hierarchy_test", true);
}

using test::slurp;
} // namespace

TEST(Hierarchy, TheSplitOfOneTriangleIsRecognised)
{
  const Split s = one_triangle_split();
  EXPECT_EQ(check_subdivision_connectivity(s.coarse, s.fine, s.parent), "");
}

TEST(Hierarchy, ATamperedLevelIsNamed)
{
  Split flipped = one_triangle_split();
  // Flip the edge {3, 4}... as a child triangle that is not one: (1, 4, 5) for (1, 4, 3).
  flipped.fine.faces[1] = { 1, 4, 5 };
  EXPECT_EQ(check_subdivision_connectivity(flipped.coarse, flipped.fine, flipped.parent),
    "triangle 1 4 5 of the finer level is not a child of a coarser triangle");

  Split twice = one_triangle_split();
  twice.parent[5] = { 0, 1 };
  EXPECT_EQ(check_subdivision_connectivity(twice.coarse, twice.fine, twice.parent),
    "points 3 and 5 have the same parent edge");

  Split moved = one_triangle_split();
  moved.fine.points[2] = Vec3(0, 2, 0);
  EXPECT_EQ(check_subdivision_connectivity(moved.coarse, moved.fine, moved.parent),
    "point 2 moved between the levels");

  Split reversed = one_triangle_split();
  reversed.fine.faces[3] = { 3, 5, 4 };
  EXPECT_EQ(check_subdivision_connectivity(reversed.coarse, reversed.fine, reversed.parent),
    "triangle 3 5 4 of the finer level is not a child of a coarser triangle");
}

TEST(Hierarchy, SemiRegularRemeshOneLevel)
{
  const RemeshResult r = semi_regular("bunny_lowres.ply", 550, 1);
  expect_hierarchy(r, 1);
}

TEST(Hierarchy, SemiRegularRemeshTwoLevelsGenusTwo)
{
  const RemeshResult r = semi_regular("eight.ply", 600, 2);
  expect_hierarchy(r, 2);
  EXPECT_EQ(Topology(r.mesh).euler_characteristic(), -2);
}

TEST(Hierarchy, SemiRegularRemeshWithBoundary)
{
  const RemeshResult r = semi_regular("camelhead.ply", 1500, 1);
  expect_hierarchy(r, 1);
  EXPECT_EQ(Topology(r.mesh).boundary_loops().size(), 1u);
}

TEST(Hierarchy, SemiRegularCadKeepsItsConnectivityThroughTheFeatureFinish)
{
  // check_invariants: every stitching pass must leave the faces as they were.
  RemeshOptions o;
  o.stitch.check_invariants = true;
  const RemeshResult r = semi_regular("fandisk.obj", 2000, 1, o);
  expect_hierarchy(r, 1);
  EXPECT_GT(r.stitch.feature_chains, 0);
  EXPECT_GT(r.stitch.invariant_checks, 0);
}

TEST(Hierarchy, ZeroLevelsIsTheBaseMeshItself)
{
  const RemeshResult r = semi_regular("bunny_lowres.ply", 300, 0);
  expect_hierarchy(r, 0);
  EXPECT_EQ(r.hierarchy.levels[0].faces.size(), r.mesh.faces.size());
}

TEST(Hierarchy, CliWritesTheLevelsAndStatsChecksThem)
{
  const std::string dir = temp_dir();
  const std::string in = test::data_path("bunny_lowres.ply");
  const test::CommandRun r = test::run_srmesh(dir, "remesh '" + in + "' -o '" + dir + "/out.vtp' --levels 2 "
    "--target-vertices 1200 --connectivity semi-regular --hierarchy '" + dir + "/levels'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : { "level0.vtp", "level1.vtp", "level2.vtp", "levels.json" })
  {
    struct stat st;
    EXPECT_EQ(::stat((dir + "/levels/" + f).c_str(), &st), 0) << f;
  }
  EXPECT_NE(slurp(dir + "/levels/levels.json").find("\"level\": 2"), std::string::npos);

  const test::CommandRun ok = test::run_srmesh(dir, "stats '" + dir + "/out.vtp' --json --hierarchy '" + dir + "/levels'");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"hierarchy_levels\": 2"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("\"subdivision_connectivity\": true"), std::string::npos) << ok.out;

  // The finest level replaced by the base mesh: no longer a split of level 1.
  std::system(("cp '" + dir + "/levels/level0.vtp' '" + dir + "/levels/level2.vtp'").c_str());
  const test::CommandRun bad = test::run_srmesh(dir, "stats '" + dir + "/out.vtp' --json --hierarchy '" + dir + "/levels'");
  ASSERT_EQ(bad.code, 0) << bad.err;
  EXPECT_NE(bad.out.find("\"subdivision_connectivity\": false"), std::string::npos) << bad.out;
  EXPECT_NE(bad.err.find("stats: no subdivision connectivity: level2.vtp over level1.vtp: the "
                         "finer level has fewer points"), std::string::npos) << bad.err;
}

TEST(Hierarchy, StatsNeedsAFormatThatKeepsThePointOrder)
{
  const std::string dir = temp_dir();
  const std::string in = test::data_path("eight.ply");
  for (const std::string ext : { "ply", "stl" })
  {
    const std::string h = dir + "/h_" + ext, out = dir + "/out." + ext;
    ASSERT_EQ(test::run_srmesh(dir, "remesh '" + in + "' -o '" + out + "' --target-vertices 300 "
      "--connectivity semi-regular --hierarchy '" + h + "'").code, 0);
    const test::CommandRun s = test::run_srmesh(dir, "stats '" + out + "' --json --hierarchy '" + h + "'");
    ASSERT_EQ(s.code, 0) << s.err;
    if (ext == "ply")
    {
      EXPECT_NE(s.out.find("\"subdivision_connectivity\": true"), std::string::npos) << s.err;
    }
    else
    {
      EXPECT_NE(s.out.find("\"subdivision_connectivity\": false"), std::string::npos);
      EXPECT_NE(s.err.find("an STL file does not keep the point order"), std::string::npos) << s.err;
    }
  }
}

TEST(Hierarchy, CliUsageErrors)
{
  const std::string dir = temp_dir();
  const std::string in = test::data_path("eight.ply");
  const test::CommandRun plain = test::run_srmesh(dir, "remesh '" + in + "' -o '" + dir + "/o.vtp' --hierarchy '" + dir + "/h'");
  EXPECT_EQ(plain.code, 2);
  EXPECT_EQ(plain.err, "srmesh: error: --hierarchy needs --connectivity semi-regular\n");
  const test::CommandRun bad = test::run_srmesh(dir, "remesh '" + in + "' -o '" + dir + "/o.vtp' --connectivity loose");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err,
    "srmesh: error: --connectivity must be 'free' or 'semi-regular', got 'loose'\n");
}
