// The whole remesher (srmesh::remesh: clean -> curvature -> segmentation -> patches -> fit ->
// stitch) on small real meshes: topology kept, vertex count on target, quality floors,
// determinism, the paper's strips measured against mid-curve merging, and image regression of
// the final meshes (needs X: ctest runs under xvfb-run -a).
#include "cli.h"
#include "vtkSRMeshConvertInternal.h"
#include "remesh_pipeline.h"
#include "render.h"
#include "quality/quality.h"
#include "test_meshes.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "remesh/output_check.h"
#include "remesh/remesh.h"

#include "vtkSRMeshConvertInternal.h"
#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"
#include "vtkSRMeshQuality.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTesting.h>

#include <gtest/gtest.h>

#include <sstream>
#include <sys/stat.h>

using namespace srmesh;

namespace
{
struct RemeshRun
{
  cli::RemeshRun pipeline;
  vtkSmartPointer<vtkSRMeshQuality> quality;
  TriMesh input, output;
};

RemeshRun remesh(const std::string& name, long target, const RemeshOptions& base = {})
{
  RemeshRun r;
  auto in = cli::read_mesh(test::data_path(name));
  RemeshOptions s = base;
  s.target_vertices = target;
  r.pipeline = cli::run_remesh(in, s, false, false);
  r.quality = vtkSmartPointer<vtkSRMeshQuality>::New();
  r.quality->SetInputData(r.pipeline.result());
  r.quality->SetReferenceData(in);
  cli::run(r.quality);
  r.input = r.pipeline.core.clean.mesh;
  r.output = r.pipeline.core.mesh;
  return r;
}

// Manifold, oriented, the input's Euler characteristic and boundary loops, no unused vertex.
void expect_same_topology(const RemeshRun& r)
{
  const Topology in(r.input), out(r.output);
  EXPECT_TRUE(out.is_manifold());
  EXPECT_TRUE(out.is_consistently_oriented(r.output));
  EXPECT_EQ(out.euler_characteristic(), in.euler_characteristic());
  EXPECT_EQ(out.boundary_loops().size(), in.boundary_loops().size());
  for (int v = 0; v < r.output.num_vertices(); ++v)
  {
    ASSERT_TRUE(out.is_used(v)) << "unused vertex " << v;
  }
  EXPECT_EQ(r.quality->GetDegenerateTriangles(), 0);
}

void expect_near_target(const RemeshRun& r, long target)
{
  const long v = r.pipeline.result()->GetNumberOfPoints();
  EXPECT_NEAR(double(v), double(target), 0.15 * target);
}
} // namespace

TEST(Remesh, KittenGenusOneAtThirtyPercent)
{
  const RemeshRun r = remesh("kitten.ply", 1500);
  expect_same_topology(r);
  expect_near_target(r, 1500);
  EXPECT_GE(r.quality->GetQavg(), 0.85);
  EXPECT_GE(r.quality->GetThetaMin(), 10.0);
  EXPECT_LE(r.quality->GetPctThetaLt30(), 2.0);
  EXPECT_GE(r.quality->GetRegularVertexPct(), 85.0) << "semi-regular: most vertices regular";
  EXPECT_LE(r.quality->GetHausdorffPctDiag(), 1.5);
}

TEST(Remesh, PeakMemoryAfterEachStageOnlyGrows)
{
  const RemeshRun r = remesh("kitten.ply", 1500);
  const RemeshMemory& m = r.pipeline.core.peak_mb;
  EXPECT_EQ(m.sampling, 0.0) << "the kitten is fine enough for 1500 vertices: no resampling";
  const std::vector<double> ran = { m.clean, m.curvature, m.segmentation, m.patches, m.fit,
    m.stitch };
  EXPECT_GT(ran.front(), 1.0) << "a process holding VTK and a mesh uses more than 1 MB";
  for (std::size_t i = 1; i < ran.size(); ++i)
  {
    EXPECT_GE(ran[i], ran[i - 1]) << "stage " << i;
  }
}

TEST(Remesh, GenusTwo)
{
  const RemeshRun r = remesh("eight.ply", 300);
  expect_same_topology(r);
  expect_near_target(r, 300);
  EXPECT_EQ(Topology(r.output).euler_characteristic(), -2);
  EXPECT_GE(r.quality->GetQavg(), 0.75) << "a coarse double torus (315 input vertices)";
}

TEST(Remesh, OpenMeshKeepsItsBoundary)
{
  const RemeshRun r = remesh("camelhead.ply", 3400);
  expect_same_topology(r);
  expect_near_target(r, 3400);
  EXPECT_EQ(Topology(r.output).boundary_loops().size(), 1u);
  EXPECT_GE(r.quality->GetQavg(), 0.83);
}

TEST(Remesh, ManyHolesAndGenusNineCad)
{
  const RemeshRun e = remesh("elephant_with_holes.ply", 840);
  expect_same_topology(e);
  const RemeshRun c = remesh("couplingdown.ply", 550);
  expect_same_topology(c);
  EXPECT_EQ(Topology(c.output).euler_characteristic(), 2 - 2 * 9);
}

TEST(Remesh, SameSeedSameMeshOtherSeedOtherMesh)
{
  const RemeshRun a = remesh("bunny_lowres.ply", 550);
  const RemeshRun b = remesh("bunny_lowres.ply", 550);
  ASSERT_EQ(a.output.points.size(), b.output.points.size());
  ASSERT_EQ(a.output.faces, b.output.faces);
  for (std::size_t i = 0; i < a.output.points.size(); ++i)
  {
    ASSERT_EQ(a.output.points[i], b.output.points[i]) << "vertex " << i;
  }
  RemeshOptions other;
  other.segmentation.seed = 7;
  const RemeshRun c = remesh("bunny_lowres.ply", 550, other);
  EXPECT_NE(a.output.faces, c.output.faces);
}

// The output does not depend on the number of threads (RemeshOptions::threads), on a mesh
// whose feature-preserving finish is kept (fandisk) and in both connectivities.
TEST(Remesh, EveryThreadCountGivesTheSameMesh)
{
  const TriMesh in = bridge::to_trimesh(cli::read_mesh(test::data_path("fandisk.obj")));
  for (const Connectivity c : { Connectivity::Free, Connectivity::SemiRegular })
  {
    RemeshOptions o;
    o.target_vertices = 1942; // 30%: the feature finish is kept there
    o.connectivity = c;
    o.threads = 1;
    const RemeshResult one = srmesh::remesh(in, o);
    EXPECT_TRUE(c == Connectivity::SemiRegular || one.stitch.features_used) << "the feature finish";
    for (const int threads : { 2, 3 })
    {
      o.threads = threads;
      const RemeshResult many = srmesh::remesh(in, o);
      EXPECT_EQ(many.mesh.faces, one.mesh.faces) << threads << " threads";
      EXPECT_EQ(many.mesh.points, one.mesh.points) << threads << " threads";
    }
  }
  RemeshOptions bad;
  bad.threads = -1;
  EXPECT_THROW(srmesh::remesh(in, bad), InvalidParameter);
}

TEST(Remesh, TheNormalFitMovesVerticesOffTheInputAndLowersTheChordError)
{
  // At 300 vertices the kitten's chords cut under its curved parts. Without the fit most
  // vertices lie on the input (projected by the finish's passes); with it, most sit off the
  // input, and the mean distance from the input's vertices to the result falls (measured by a
  // third).
  const TriMesh in = bridge::to_trimesh(cli::read_mesh(test::data_path("kitten.ply")));
  RemeshOptions o;
  o.target_vertices = 300;
  o.pin_threshold = 0.0;
  o.stitch.normal_fit.rounds = 0;
  const RemeshResult off = srmesh::remesh(in, o);
  o.stitch.normal_fit.rounds = 2;
  const RemeshResult on = srmesh::remesh(in, o);
  const double diag = bounding_box_diagonal(in.points);
  // The share of the vertices off the input (farther than 1e-9 of the diagonal).
  const auto off_input = [&](const TriMesh& m) {
    const ClosestPointQuery q(in);
    int n = 0;
    for (const Vec3& p : m.points)
    {
      n += std::sqrt(q.closest(p).distance2) > 1e-9 * diag;
    }
    return double(n) / m.num_vertices();
  };
  const auto mean_miss = [&](const TriMesh& m) {
    const ClosestPointQuery q(m);
    double sum = 0;
    for (const Vec3& p : in.points)
    {
      sum += std::sqrt(q.closest(p).distance2);
    }
    return sum / in.points.size() / diag;
  };
  EXPECT_LT(off_input(off.mesh), 0.3); // measured 0.19: the partial snaps and repairs' shifts
  EXPECT_GT(off_input(on.mesh), 0.6);  // measured 0.85
  EXPECT_LT(mean_miss(on.mesh), 0.8 * mean_miss(off.mesh));
}

TEST(Remesh, TwoLevelsFourTimesTheTriangles)
{
  RemeshOptions s;
  s.sites = 40;
  s.fit.levels = 1;
  s.pin_threshold = 0.0; // the same layout at both levels (pinning depends on the result)
  s.stitch.features.enabled = false; // the feature band splits and collapses edges
  s.stitch.bad_regions.band.iterations = 0; // and so does the remeshing of bad regions
  const TriMesh in = bridge::to_trimesh(cli::read_mesh(test::data_path("kitten.ply")));
  const RemeshResult one = srmesh::remesh(in, s);
  s.fit.levels = 2;
  const RemeshResult two = srmesh::remesh(in, s);
  // Same segmentation and layout; every patch triangle is split in four once more. The
  // stitcher's error-driven edge splits (two faces each) come on top.
  EXPECT_EQ(two.mesh.num_faces() - 2 * two.stitch.far_edge_splits,
    4 * (one.mesh.num_faces() - 2 * one.stitch.far_edge_splits));
  EXPECT_EQ(one.full_runs, 1);
}

TEST(Remesh, PaperStripsAreValidAndOnTarget)
{
  // The paper's stitching: submesh boundaries kept apart, strips zipped by the Q/R rule and
  // corner holes closed by corner faces. Valid, on target (the calibration counts the
  // unshared boundary vertices), and after relaxation well shaped (README, "Stitching").
  RemeshOptions paper;
  paper.stitch.mode = StitchMode::PaperStrips;
  const RemeshRun p = remesh("kitten.ply", 1500, paper);
  expect_same_topology(p);
  expect_near_target(p, 1500);
  EXPECT_GT(p.pipeline.result()->GetFieldData()->GetArray("StripFaces")->GetTuple1(0), 0);
  EXPECT_GE(p.quality->GetQavg(), 0.85);
}

TEST(Remesh, EveryStageImprovesWhatItIsFor)
{
  // The band remeshing after the snap is off in all three: it relaxes the band on the input
  // again and has a guard of its own against missed points, which is not what is measured here.
  RemeshOptions raw;
  raw.stitch.relax.iterations = 0;
  raw.stitch.snap.threshold = 0;
  raw.stitch.flip = false;
  raw.stitch.bad_regions.band.iterations = 0;
  const RemeshRun bare = remesh("kitten.ply", 1500, raw);
  RemeshOptions relaxed = raw;
  relaxed.stitch.relax.iterations = 10;
  relaxed.stitch.flip = true;
  const RemeshRun rel = remesh("kitten.ply", 1500, relaxed);
  RemeshOptions snapped;
  snapped.stitch.bad_regions.band.iterations = 0;
  const RemeshRun full = remesh("kitten.ply", 1500, snapped);
  EXPECT_GT(rel.quality->GetQavg(), bare.quality->GetQavg()) << "relaxation improves shapes";
  EXPECT_GT(rel.quality->GetThetaMin(), bare.quality->GetThetaMin());
  EXPECT_LT(full.quality->GetHausdorffPctDiag(), rel.quality->GetHausdorffPctDiag())
    << "snapping lowers the Hausdorff distance";
}

// The second pass pins sites where the first result missed the input (Max Planck's nose and
// ears at 30%): it is kept only when the two-sided Hausdorff distance drops.
TEST(Remesh, PinnedSitesAtMissedTipsLowerTheHausdorffDistance)
{
  // The dinosaur at 30%: the first layout cuts fingers and the tail tip (4.5% of the diagonal).
  // Creases off in both runs (they change the first layout; this test is about pinning).
  // Resampling off too: the dinosaur's few long edges are split at this target, which gives
  // a first layout that misses less (3.5%) and that pinning does not improve. So is the
  // remeshing of the bad regions, with which the first pass already misses only 2.3%.
  RemeshOptions one_pass;
  one_pass.pin_threshold = 0.0;
  one_pass.stitch.features.enabled = false;
  one_pass.sampling_edge_ratio = 0.0;
  one_pass.stitch.bad_regions.band.iterations = 0;
  RemeshOptions two_pass = one_pass;
  two_pass.pin_threshold = RemeshOptions().pin_threshold;
  const RemeshRun a = remesh("dino.ply", 1175, one_pass);
  const RemeshRun b = remesh("dino.ply", 1175, two_pass);
  EXPECT_EQ(a.pipeline.core.pinned, 0);
  EXPECT_GT(b.pipeline.core.pinned, 0);
  EXPECT_GT(b.pipeline.core.missed_before, 0.02);
  EXPECT_LE(b.pipeline.core.full_runs, 3);
  expect_same_topology(b);
  expect_near_target(b, 1175);
  // Measured: 4.5 -> 2.3 % of the diagonal before the sliver guard of the last vertex moves,
  // 4.5 -> 3.3 % after it (the second layout changes with the first pass's vertex count),
  // 4.0 -> 3.3 % since non-disk segments are cut across their handle (a better first layout).
  EXPECT_LT(b.quality->GetHausdorffPctDiag(), 0.85 * a.quality->GetHausdorffPctDiag());
}

TEST(Remesh, BoundaryEdgesDoNotCutAcrossRoundHoles)
{
  // The CAD part's four round holes at 30%: boundary edges that cut across a hole rim (a
  // chord, or a triangle over a chord whose apex sits on the rim) left 3.5% of the diagonal
  // between the output and the input; split on the rim / dropped, 1.45% (measured).
  const RemeshRun r = remesh("mech_holes_shark.ply", 1574);
  expect_same_topology(r);
  expect_near_target(r, 1574);
  EXPECT_LT(r.quality->GetHausdorffPctDiag(), 2.0);
  EXPECT_GT(r.quality->GetQavg(), 0.84);
}

TEST(Remesh, ImpossibleTargetIsAUsageError)
{
  auto in = cli::read_mesh(test::data_path("pinion.ply"));
  RemeshOptions s;
  s.target_vertices = 100000000;
  try
  {
    cli::run_remesh(in, s, false, false);
    FAIL();
  }
  catch (const cli::Failure& f)
  {
    EXPECT_EQ(f.code, cli::kUsage);
    EXPECT_NE(std::string(f.what()).find("is far above what 1 level(s) can give"), std::string::npos)
      << f.what();
  }
}

TEST(Remesh, ZeroAreaRepairDropsAFlatEarWithItsTip)
{
  // A unit square of two triangles and a flat ear over its bottom edge: tip (-1, 0, 0), point
  // 0 (so the points must be renumbered), apex (0, 0, 0) on the ear's boundary edge (as the
  // dragon's shredded boundary left it). The ear and its tip go; Euler characteristic (1) and
  // the one boundary loop stay.
  TriMesh in;
  in.points = { Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) };
  in.faces = { { 1, 2, 3 }, { 1, 3, 4 }, { 2, 1, 0 } };
  std::vector<int> data = { 10, 11, 12 };
  TriMesh m = in;
  const ZeroAreaRepair r = repair_zero_area(m, &data);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(r.removed, 1);
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(data, (std::vector<int>{ 10, 11 })) << "face data follow the faces";
  const Topology topo(m);
  EXPECT_EQ(topo.euler_characteristic(), 1);
  EXPECT_EQ(topo.boundary_loops().size(), 1u);
  for (int v = 0; v < 4; ++v)
  {
    EXPECT_TRUE(topo.is_used(v));
    EXPECT_GE(m.points[v].x(), 0.0) << "the tip is gone";
  }
  EXPECT_NO_THROW(check_output_mesh(m, "repaired"));
  EXPECT_THROW(check_output_mesh(in, "the ear"), ProcessingError);
  // A mesh with nothing to repair stays as it is.
  const TriMesh before = m;
  const ZeroAreaRepair again = repair_zero_area(m);
  EXPECT_EQ(again.flipped + again.removed, 0);
  EXPECT_EQ(m.faces, before.faces);
}

TEST(Remesh, ZeroAreaRepairMovesABoundaryApexOffItsEdge)
{
  // A sliver (a, b, v) over the boundary edge a-b, its apex v = (1, 0, 0) on it and on the
  // boundary too (the faces (a, v, c) and (v, b, d) above leave the edges v-c and d-v open):
  // removing the sliver would pinch v, so v moves off the edge, up (+y, the side of its other
  // faces), by at most a quarter of the edge (2): the shortest distance tried that gives its
  // three faces a smallest angle of 20 degrees (or the best any gives); the connectivity stays.
  TriMesh m;
  m.points = { Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(1.5, 1, 0) };
  m.faces = { { 0, 1, 2 }, { 0, 2, 3 }, { 2, 1, 4 } };
  const std::vector<Face> faces = m.faces;
  EXPECT_THROW(check_output_mesh(m, "the sliver"), ProcessingError);
  TriMesh kept = m;
  EXPECT_EQ(repair_zero_area(kept).nudged, 0) << "only when asked";
  EXPECT_EQ(kept.points, m.points);
  const ZeroAreaRepair r = repair_zero_area(m, nullptr, true);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(r.removed, 0);
  EXPECT_EQ(r.nudged, 1);
  EXPECT_EQ(m.faces, faces);
  EXPECT_GT(m.points[2].y(), 0.0);
  EXPECT_LE((m.points[2] - Vec3(1, 0, 0)).norm(), 0.5 + 1e-12);
  EXPECT_GT(triangle_min_angle(m.points[0], m.points[1], m.points[2]), 10.0) << "the sliver became a real triangle";
  EXPECT_NO_THROW(check_output_mesh(m, "nudged"));
  const Topology topo(m);
  EXPECT_EQ(topo.boundary_loops().size(), 1u);
}

TEST(Remesh, ZeroAreaRepairFlipsAnInteriorSliver)
{
  // Two triangles over the diagonal of a square whose fifth point lies on it: the zero-area
  // triangle (0, 4, 2) inside is repaired by flipping its longest edge, the surface unchanged.
  TriMesh m;
  m.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0) };
  m.faces = { { 0, 1, 2 }, { 0, 2, 4 }, { 0, 4, 3 }, { 4, 2, 3 } };
  const ZeroAreaRepair r = repair_zero_area(m);
  EXPECT_EQ(r.flipped, 1);
  EXPECT_EQ(r.removed, 0);
  EXPECT_NO_THROW(check_output_mesh(m, "flipped"));
}

TEST(Remesh, OutputCheckNamesWhatIsWrong)
{
  TriMesh m;
  m.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  m.faces = { { 0, 1, 1 } };
  try
  {
    check_output_mesh(m, "the mesh");
    FAIL();
  }
  catch (const ProcessingError& e)
  {
    EXPECT_STREQ(e.what(),
      "the mesh has 1 triangles with a repeated corner (a bug: please report it with the input)");
  }
  m.faces = { { 0, 1, 2 }, { 0, 1, 2 }, { 0, 1, 2 } };
  try
  {
    check_output_mesh(m, "the mesh");
    FAIL();
  }
  catch (const ProcessingError& e)
  {
    EXPECT_STREQ(e.what(), "the mesh is not a valid mesh (3 non-manifold edges, 3 non-manifold "
                           "vertices, 0 degenerate triangles); nothing was written");
  }
}

namespace
{
std::string temp_dir()
{
  const std::string build = SRMESH_BUILD_DIR;
  ::mkdir((build + "/Testing").c_str(), 0755);
  ::mkdir((build + "/Testing/Temporary").c_str(), 0755);
  return build + "/Testing/Temporary";
}

void expect_render_matches(vtkPolyData* mesh, const std::string& name)
{
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run the tests under xvfb-run -a";
  cli::RenderOptions o;
  o.edges = true;
  o.width = 500;
  o.height = 500;
  const std::string png = temp_dir() + "/" + name + "_candidate.png";
  cli::render_to_png(mesh, o, png);
  auto testing = vtkSmartPointer<vtkTesting>::New();
  testing->AddArgument("-T");
  testing->AddArgument(temp_dir().c_str());
  testing->AddArgument("-V");
  testing->AddArgument(test::data_path("baselines/" + name + ".png").c_str());
  std::ostringstream log;
  EXPECT_EQ(testing->RegressionTest(png, 10.0, log), vtkTesting::PASSED) << log.str();
}
} // namespace

TEST(RemeshImage, Kitten)
{
  const RemeshRun r = remesh("kitten.ply", 1500);
  expect_render_matches(r.pipeline.result(), "remesh_kitten");
}

TEST(RemeshImage, RockerArm)
{
  const RemeshRun r = remesh("rocker_arm.obj", 3000);
  expect_render_matches(r.pipeline.result(), "remesh_rocker_arm");
}

// A stray vertex far from the rest makes most triangles zero-area at the scale of the box, which
// the output check would refuse for every seed: the remesher says so before segmenting.
TEST(Remesh, AFarStrayVertexIsRefusedAtOnceWithItsPosition)
{
  TriMesh torus = test::torus(32, 16, 1.0, 0.35);
  torus.points[0] = Vec3(1e9, 0, 0);
  try
  {
    srmesh::remesh(torus);
    FAIL() << "no error";
  }
  catch (const InvalidInput& e)
  {
    EXPECT_STREQ(e.what(),
      "1018 of the 1024 triangles of the cleaned input have zero area at the scale of its "
      "bounding box (diagonal 1e+09), so no remeshed surface would be valid: a few vertices lie "
      "far from the rest (the farthest from the median point: (1e+09, 0, 0)); remove them first");
  }
}

// Once the calibration has found the target out of reach, a pinned pass segments once at the
// kept site count: fewer sites cannot go below the disk rule's floor.
TEST(Remesh, PassesAfterAnUnreachableTargetSegmentOnce)
{
  // The torus's floor is about 98 vertices (measured); at a target of 48 the calibration tries
  // its three rounds.
  RemeshOptions o;
  o.target_vertices = 48;
  o.pin_threshold = 1e-6; // every input vertex off the result is missed: a pinned pass runs
  o.pin_worthwhile = 0.0;
  const RemeshResult r = srmesh::remesh(test::torus(32, 16, 1.0, 0.35), o);
  ASSERT_GE(r.full_runs, 2);
  const RemeshResult first = [&] {
    RemeshOptions one = o;
    one.pin_threshold = 0.0;
    return srmesh::remesh(test::torus(32, 16, 1.0, 0.35), one);
  }();
  EXPECT_GE(first.segmentations, 2) << "the calibration tries more than one round";
  EXPECT_EQ(r.segmentations, first.segmentations + r.full_runs - 1);
}

// A torus cannot be cut into fewer than a few disk segments: a target of 8 vertices is refused
// by a note as soon as the calibration knows it, before the fit, with the count it reaches.
TEST(Remesh, UnreachableTargetIsSaidBeforeTheFit)
{
  RemeshOptions o;
  o.target_vertices = 8;
  o.pin_threshold = 0.0;
  std::string stage;
  std::vector<std::string> notes_at_stage;
  o.progress = [&stage](const std::string& s, double) {
    stage = s;
    return true;
  };
  o.log = [&](const std::string& note) { notes_at_stage.push_back(stage + ": " + note); };
  const RemeshResult r = srmesh::remesh(test::torus(32, 16, 1.0, 0.35), o);
  ASSERT_FALSE(notes_at_stage.empty());
  const std::string& first = notes_at_stage.front();
  EXPECT_NE(first.find("warning: the vertex target 8 cannot be reached on this surface (1 "
                       "component(s), Euler characteristic 0, 0 boundary loop(s))"),
    std::string::npos)
    << first;
  EXPECT_EQ(first.find("fitting"), std::string::npos) << first;
  // The count it reaches is the layout's prediction (V + E per Loop level), which the stitch
  // changes by a few vertices.
  const std::size_t at = first.find("segments, about ");
  ASSERT_NE(at, std::string::npos) << first;
  const long reach = std::stol(first.substr(at + 16));
  EXPECT_NEAR(double(reach), double(r.mesh.num_vertices()), 0.1 * r.mesh.num_vertices());
  for (const std::string& n : notes_at_stage)
  {
    EXPECT_EQ(n.find("% off the target"), std::string::npos) << "said twice: " << n;
  }
}
