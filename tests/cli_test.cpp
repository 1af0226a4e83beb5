// The srmesh program end to end: exit codes, the exact error messages, the JSON keys of
// `srmesh stats`, and `srmesh render` writing a non-blank PNG (needs X: ctest runs under
// xvfb-run -a).
#include "cli.h"
#include "test_files.h"
#include "test_meshes.h"
#include "vtkSRMeshQuality.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSphereSource.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <csignal>
#include <cstdio>
#include <dirent.h>
#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>
#include <sys/stat.h>
#include <sys/wait.h>

extern char** environ;

namespace
{
const std::string kBinary = SRMESH_BINARY;

std::string temp_dir()
{
  return srmesh::test::test_directory("cli_test");
}

using srmesh::test::slurp;
using srmesh::test::write_file;
using CliRun = srmesh::test::CommandRun;

CliRun run_srmesh(const std::string& args, const std::string& env = "")
{
  return srmesh::test::run_srmesh(temp_dir(), args, env);
}

std::string q(const std::string& s)
{
  return "'" + s + "'";
}
} // namespace

TEST(Cli, UnreadableInput)
{
  const std::string missing = temp_dir() + "/does_not_exist.ply";
  const CliRun r = run_srmesh("stats " + q(missing));
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "srmesh: error: cannot read '" + missing + "': No such file or directory\n");
  EXPECT_EQ(r.out, "");

  const std::string garbage = temp_dir() + "/garbage.ply";
  write_file(garbage, "this is not a mesh\n");
  const CliRun g = run_srmesh("stats " + q(garbage));
  EXPECT_EQ(g.code, 3);
  EXPECT_EQ(g.err, "srmesh: error: cannot read '" + garbage + "': not a PLY file (no 'ply' header)\n");

  const std::string unknown = temp_dir() + "/mesh.xyz";
  write_file(unknown, "1 2 3\n");
  const CliRun u = run_srmesh("stats " + q(unknown));
  EXPECT_EQ(u.code, 3);
  EXPECT_EQ(u.err, "srmesh: error: '" + unknown +
      "': unknown mesh format (expected .ply, .obj, .stl, .vtp, .vtk or .off)\n");
}

TEST(Cli, EmptyInput)
{
  const std::string empty = temp_dir() + "/empty.obj";
  write_file(empty, "");
  const CliRun r = run_srmesh("stats " + q(empty));
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "srmesh: error: '" + empty + "' is empty\n");

  // A valid PLY header with no vertices and no faces.
  const std::string nofaces = temp_dir() + "/nofaces.ply";
  write_file(nofaces, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                      "end_header\n");
  const CliRun n = run_srmesh("curvature " + q(nofaces) + " -o " + q(temp_dir() + "/x.vtp"));
  EXPECT_EQ(n.code, 3);
  EXPECT_EQ(n.err, "srmesh: error: '" + nofaces + "' holds no triangles (empty mesh)\n");
}

TEST(Cli, NonFiniteInput)
{
  const std::string nan = temp_dir() + "/nan.ply";
  write_file(nan, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "end_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  const CliRun r = run_srmesh("stats " + q(nan) + " --json");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "srmesh: error: '" + nan + "': point 1 has a non-finite coordinate\n");
  EXPECT_EQ(r.out, "");
  // vtkOBJReader would read "inf" as 0: read_mesh scans OBJ vertex lines itself.
  const std::string inf = temp_dir() + "/inf.obj";
  write_file(inf, "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n");
  const CliRun o = run_srmesh("stats " + q(inf));
  EXPECT_EQ(o.code, 3);
  EXPECT_EQ(o.err, "srmesh: error: '" + inf + "': point 2 has a non-finite coordinate\n");
  // The same through --ref.
  const CliRun f = run_srmesh("stats " + q(srmesh::test::data_path("eight.ply")) + " --ref " + q(nan));
  EXPECT_EQ(f.code, 3);
  EXPECT_EQ(f.err, "srmesh: error: '" + nan + "': point 1 has a non-finite coordinate\n");
}

TEST(Cli, BadUsage)
{
  const CliRun none = run_srmesh("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err, "srmesh: error: no command given\n");
  const CliRun unknown = run_srmesh("frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.err, "srmesh: error: unknown command 'frobnicate' (see srmesh --help)\n");
  const CliRun stats = run_srmesh("stats");
  EXPECT_EQ(stats.code, 2);
  EXPECT_EQ(stats.err, "srmesh: error: expected one input mesh (see srmesh stats --help)\n");
  const std::string mesh = q(srmesh::test::data_path("eight.ply"));
  const CliRun bogus = run_srmesh("stats " + mesh + " --bogus 3");
  EXPECT_EQ(bogus.code, 2);
  EXPECT_EQ(bogus.err, "srmesh: error: unknown option --bogus (see srmesh stats --help)\n");
  const CliRun samples = run_srmesh("stats " + mesh + " --samples -4");
  EXPECT_EQ(samples.code, 2);
  EXPECT_EQ(samples.err, "srmesh: error: --samples must be in [0, 10000000], got -4\n");
  const CliRun no_out = run_srmesh("render " + mesh);
  EXPECT_EQ(no_out.code, 2);
  EXPECT_EQ(no_out.err, "srmesh: error: missing -o OUTPUT (see srmesh render --help)\n");
  const CliRun size = run_srmesh("render " + mesh + " -o x.png --size 640by480");
  EXPECT_EQ(size.code, 2);
  EXPECT_EQ(size.err,
    "srmesh: error: --size must look like WIDTHxHEIGHT (e.g. 800x600), got '640by480'\n");
  const CliRun tiny = run_srmesh("render " + mesh + " -o x.png --size 8x8");
  EXPECT_EQ(tiny.code, 2);
  EXPECT_EQ(tiny.err, "srmesh: error: --size must be within 16x16 .. 8192x8192, got '8x8'\n");
  for (const char* cmd : { "stats", "render", "curvature" })
  {
    const CliRun help = run_srmesh(std::string(cmd) + " --help");
    EXPECT_EQ(help.code, 0) << cmd;
    EXPECT_EQ(help.out.rfind(std::string("usage: srmesh ") + cmd, 0), 0u) << cmd;
  }
}

TEST(Cli, StatsJsonHasExactlyTheKeys)
{
  const std::string mesh = srmesh::test::data_path("eight.ply");
  const CliRun r = run_srmesh("stats " + q(mesh) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> keys;
  const std::regex key("\"([A-Za-z_0-9]+)\":");
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), key); it != std::sregex_iterator();
       ++it)
  {
    keys.push_back((*it)[1]);
  }
  const std::vector<std::string> expected = { "vertices", "triangles", "Qmin", "Qavg", "theta_min",
    "theta_min_avg", "pct_theta_lt_30", "regular_vertex_pct", "irregular_vertices",
    "boundary_loops", "nonmanifold_edges", "euler", "degenerate_triangles" };
  EXPECT_EQ(keys, expected);
  // eight.ply: double torus, closed, 315 vertices, 634 triangles, Euler characteristic -2.
  EXPECT_NE(r.out.find("\"vertices\": 315,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"triangles\": 634,"), std::string::npos);
  EXPECT_NE(r.out.find("\"euler\": -2,"), std::string::npos);
  EXPECT_NE(r.out.find("\"boundary_loops\": 0,"), std::string::npos);

  const CliRun ref = run_srmesh("stats " + q(mesh) + " --ref " + q(mesh) + " --json");
  ASSERT_EQ(ref.code, 0) << ref.err;
  EXPECT_NE(ref.out.find("\"degenerate_triangles\": 0,\n  \"hausdorff_pct_diag\": "),
    std::string::npos) << ref.out;
  EXPECT_NE(ref.out.find("\"rms_pct_diag\": "), std::string::npos);
  std::vector<std::string> ref_keys;
  for (auto it = std::sregex_iterator(ref.out.begin(), ref.out.end(), key);
       it != std::sregex_iterator(); ++it)
  {
    ref_keys.push_back((*it)[1]);
  }
  std::vector<std::string> expected_ref = expected;
  for (const char* k :
    { "hausdorff_pct_diag", "rms_pct_diag", "folded_triangles", "folded_triangles_pct" })
  {
    expected_ref.push_back(k);
  }
  EXPECT_EQ(ref_keys, expected_ref);
  // A closed mesh against itself folds nothing.
  EXPECT_NE(ref.out.find("\"folded_triangles\": 0,\n  \"folded_triangles_pct\": 0\n}"),
    std::string::npos) << ref.out;
}

TEST(Cli, RenderWritesNonBlankPng)
{
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run the tests under xvfb-run -a";
  const std::string dir = temp_dir();
  const std::string vtp = dir + "/bunny_curvature.vtp", png = dir + "/bunny.png";
  std::remove(png.c_str());
  ASSERT_EQ(run_srmesh("curvature " + q(srmesh::test::data_path("bunny_lowres.ply")) + " -o " + q(vtp)).code, 0);
  const CliRun r = run_srmesh("render " + q(vtp) + " -o " + q(png) +
    " --array Curvature_Density --edges --size 320x240 --clip 2");
  ASSERT_EQ(r.code, 0) << r.err;
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  ASSERT_TRUE(reader->CanReadFile(png.c_str()));
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 240);
  long non_white = 0, coloured = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
      non_white += !(p[0] == 255 && p[1] == 255 && p[2] == 255);
      coloured += std::abs(int(p[0]) - int(p[2])) > 60; // red or blue, not grey
    }
  }
  EXPECT_GT(non_white, 320 * 240 / 10) << "the model covers a good part of the image";
  EXPECT_GT(coloured, 320 * 240 / 20) << "the array is colour mapped";

  const CliRun missing = run_srmesh("render " + q(vtp) + " -o " + q(png) + " --array Nope");
  EXPECT_EQ(missing.code, 3);
  // The picture of the run before stays, and the error line says so.
  EXPECT_EQ(missing.err, "srmesh: error: the mesh has no numeric point or cell array 'Nope' (the "
                         "existing '" + png + "' kept as it was)\n");
  EXPECT_TRUE(reader->CanReadFile(png.c_str()));
}

TEST(Cli, RenderWithoutDisplayFailsClearly)
{
  const CliRun r = run_srmesh("render " + q(srmesh::test::data_path("eight.ply")) + " -o " +
      q(temp_dir() + "/never.png"), "env -u DISPLAY");
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.err, "srmesh: error: rendering needs an X display (DISPLAY is not set): run under "
                   "'xvfb-run -a' (Debian's VTK has no OSMesa/EGL)\n");
}

TEST(Cli, FilterErrorsBecomeFailures)
{
  // As in main(): console output silenced, ErrorEvents still delivered to run().
  srmesh::cli::quiet_vtk_output();
  auto filter = vtkSmartPointer<vtkSRMeshQuality>::New();
  filter->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  try
  {
    srmesh::cli::run(filter);
    FAIL() << "no Failure thrown";
  }
  catch (const srmesh::cli::Failure& f)
  {
    // The filter says its input was bad (ErrorCode): an input error, exit 3, in every command.
    EXPECT_EQ(f.code, srmesh::cli::kInput);
    EXPECT_STREQ(f.what(), "the mesh is empty (0 points, 0 triangles)");
  }
}

TEST(Cli, KeepStagesWritesTheKeptPass)
{
  // The cow takes the pinned pass (3 fit/stitch runs): the stage files must still be those of
  // the kept result, and FitError describes that one fit.
  const std::string dir = temp_dir();
  const std::string stages = dir + "/stages";
  ASSERT_EQ(std::system(("rm -rf " + q(stages)).c_str()), 0); // a new directory each run
  const CliRun r = run_srmesh("remesh " + q(srmesh::test::data_path("cow.obj")) + " -o " +
    q(dir + "/cow.vtp") + " --keep-stages " + q(stages) + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : { "clean", "curvature", "segments", "patches", "submeshes", "remeshed" })
  {
    struct stat st;
    EXPECT_EQ(::stat((stages + "/" + name + ".vtp").c_str(), &st), 0) << name;
  }
  vtkSmartPointer<vtkPolyData> subs = srmesh::cli::read_mesh(stages + "/submeshes.vtp");
  vtkDataArray* fit = subs->GetFieldData()->GetArray("FitError");
  ASSERT_NE(fit, nullptr);
  ASSERT_GT(fit->GetNumberOfTuples(), 1);
  for (vtkIdType i = 1; i < fit->GetNumberOfTuples(); ++i)
  {
    EXPECT_LE(fit->GetTuple1(i), fit->GetTuple1(i - 1)) << "iteration " << i;
  }
  EXPECT_LT(fit->GetTuple1(fit->GetNumberOfTuples() - 1), fit->GetTuple1(0));
  // The kept segmentation is the one the remeshed surface was made from.
  vtkSmartPointer<vtkPolyData> segments = srmesh::cli::read_mesh(stages + "/segments.vtp");
  vtkSmartPointer<vtkPolyData> out = srmesh::cli::read_mesh(dir + "/cow.vtp");
  const vtkIdType sites = segments->GetFieldData()->GetArray("SiteVertexId")->GetNumberOfTuples();
  EXPECT_EQ(sites, out->GetFieldData()->GetArray("RemeshSegments")->GetTuple1(0));
  EXPECT_EQ(out->GetNumberOfPoints(), srmesh::cli::read_mesh(stages + "/remeshed.vtp")->GetNumberOfPoints());
  EXPECT_GE(out->GetFieldData()->GetArray("RemeshFullRuns")->GetTuple1(0), 2);
  // The mesh after each stitching pass, in order: the first is the merge, the last the result.
  vtkSmartPointer<vtkPolyData> first = srmesh::cli::read_mesh(stages + "/stitch-passes/01-merge_submeshes.vtp");
  EXPECT_GT(first->GetNumberOfPolys(), 0);
  int passes = 0;
  if (DIR* d = ::opendir((stages + "/stitch-passes").c_str()))
  {
    while (const dirent* e = ::readdir(d))
    {
      passes += std::string(e->d_name).size() > 7 && std::string(e->d_name).find(".vtp") != std::string::npos;
    }
    ::closedir(d);
  }
  EXPECT_GE(passes, 10);
  // passes.tsv: a header, then one line per pass file, each with a measured folded count and
  // a wall time.
  std::istringstream table(slurp(stages + "/stitch-passes/passes.tsv"));
  std::string line;
  std::getline(table, line);
  EXPECT_EQ(line, "pass\tname\tcount\tfolded\tseconds");
  int rows = 0;
  while (std::getline(table, line))
  {
    ++rows;
    std::istringstream fields(line);
    std::string number, name, count, folded;
    double seconds = -1;
    fields >> number >> name >> count >> folded >> seconds;
    EXPECT_FALSE(folded.empty() || folded[0] == '-') << line;
    EXPECT_GE(seconds, 0.0) << line;
  }
  EXPECT_EQ(rows, passes);
}

TEST(Cli, TheInputIsNeverAnOutput)
{
  const std::string dir = temp_dir();
  const std::string in = dir + "/in.ply";
  write_file(in, slurp(srmesh::test::data_path("eight.ply")));
  const std::string before = slurp(in);
  for (const std::string& args : { "remesh " + q(in) + " -o " + q(in),
         "remesh " + q(in) + " --output=" + q(in), "clean " + q(in) + " -o " + q(dir + "/./in.ply") })
  {
    const CliRun r = run_srmesh(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find("it is the input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(in), before) << "the input is untouched: " << args;
  }
}

TEST(Cli, AFailedRunKeepsTheFileThatWasThere)
{
  const std::string dir = temp_dir();
  const std::string out = dir + "/out.vtp";
  write_file(out, "an earlier result\n");
  const CliRun r = run_srmesh("remesh " + q(srmesh::test::data_path("eight.ply")) +
    " --target-vertices 100000000 -o " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(out), "an earlier result\n");
  EXPECT_NE(r.err.find("(the existing '" + out + "' kept as it was)"), std::string::npos) << r.err;
}

TEST(Cli, KeepStagesIsCheckedBeforeTheWorkAndOverwritesNothing)
{
  const std::string dir = temp_dir();
  const std::string mesh = q(srmesh::test::data_path("eight.ply"));
  CliRun r = run_srmesh("remesh " + mesh + " -o " + q(dir + "/a.vtp") + " --keep-stages " +
    q(dir + "/missing/deeper"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--keep-stages: cannot create"), std::string::npos) << r.err;
  const std::string stages = dir + "/stages";
  ASSERT_EQ(std::system(("rm -rf " + q(stages)).c_str()), 0);
  ::mkdir(stages.c_str(), 0755);
  write_file(stages + "/segments.vtp", "mine\n");
  r = run_srmesh("remesh " + mesh + " -o " + q(dir + "/a.vtp") + " --keep-stages " + q(stages));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("already holds segments.vtp"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(stages + "/segments.vtp"), "mine\n");
}

// ---------------------------------------------------------------------------------------------
// Never losing a user's file (issue 17): outputs that are inputs, failed runs, full disks,
// signals, out of memory, exit codes.
namespace
{
// The files in `dir` (and one level below) whose name holds ".tmp-": temporaries left behind.
std::vector<std::string> temporaries_in(const std::string& dir)
{
  std::vector<std::string> found;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (const dirent* e = ::readdir(d))
    {
      const std::string name = e->d_name;
      if (name == "." || name == "..")
      {
        continue;
      }
      if (name.find(".tmp-") != std::string::npos)
      {
        found.push_back(dir + "/" + name);
      }
      else if (e->d_type == DT_DIR)
      {
        for (const std::string& f : temporaries_in(dir + "/" + name))
        {
          found.push_back(f);
        }
      }
    }
    ::closedir(d);
  }
  return found;
}

bool exists(const std::string& path)
{
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}
} // namespace

TEST(Cli, NoOutputPathMayBeAnInput)
{
  const std::string dir = temp_dir();
  const std::string in = dir + "/in.obj";
  write_file(in, slurp(srmesh::test::data_path("cow.obj")));
  const std::string before = slurp(in);
  std::remove((dir + "/link.obj").c_str());
  std::remove((dir + "/hard.obj").c_str());
  ASSERT_EQ(::symlink(in.c_str(), (dir + "/link.obj").c_str()), 0);
  ASSERT_EQ(::link(in.c_str(), (dir + "/hard.obj").c_str()), 0);
  const std::string ply = dir + "/ref.ply";
  write_file(ply, slurp(srmesh::test::data_path("eight.ply")));
  // Every way of naming an output: -o, --output X, --output=X, "./", a symlink, a hard link;
  // every command that writes; stats --ref is an input too.
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "remesh " + q(in) + " -o " + q(in), in },
    { "remesh " + q(in) + " --output " + q(in), in },
    { "remesh " + q(in) + " --output=" + q(in), in },
    { "remesh " + q(in) + " -o " + q(dir + "/./in.obj"), dir + "/./in.obj" },
    { "clean " + q(in) + " -o " + q(dir + "/link.obj"), dir + "/link.obj" },
    { "curvature " + q(in) + " --output=" + q(dir + "/hard.obj"), dir + "/hard.obj" },
    { "segment " + q(in) + " --sites 4 -o " + q(in), in },
    { "stats " + q(in) + " --ref " + q(ply) + " -o " + q(ply), ply },
  };
  for (const auto& c : cases)
  {
    const CliRun r = run_srmesh(c.first);
    EXPECT_EQ(r.code, 2) << c.first;
    const std::string input = c.second == ply ? ply : in;
    EXPECT_EQ(r.err, "srmesh: error: cannot write '" + c.second + "': it is the input '" + input +
        "' (choose another output path)\n") << c.first;
  }
  // A --keep-stages directory holding the input under a stage file's name.
  const std::string stages = dir + "/stages";
  ASSERT_EQ(std::system(("rm -rf " + q(stages)).c_str()), 0);
  ::mkdir(stages.c_str(), 0755);
  write_file(stages + "/segments.vtp", slurp(srmesh::test::data_path("eight.ply")));
  const std::string staged = stages + "/segments.vtp";
  const CliRun k = run_srmesh("remesh " + q(staged) + " -o " + q(dir + "/out.vtp") +
    " --keep-stages " + q(stages));
  EXPECT_EQ(k.code, 2);
  EXPECT_EQ(k.err, "srmesh: error: --keep-stages: cannot write '" + staged + "': it is the input '" +
      staged + "' (choose another directory)\n");
  // compare --out-dir writes METHOD.vtp: the input may not be one of them.
  const std::string qem = dir + "/qem.vtp";
  ASSERT_EQ(run_srmesh("clean " + q(ply) + " -o " + q(qem)).code, 0);
  const CliRun c = run_srmesh("compare " + q(qem) + " --methods qem --out-dir " + q(dir));
  EXPECT_EQ(c.code, 2);
  EXPECT_EQ(c.err, "srmesh: error: cannot write '" + dir + "/qem.vtp': it is the input '" + qem +
      "' (choose another output path)\n");
  EXPECT_EQ(slurp(in), before);
}

TEST(Cli, KeepStagesDirectoryIsCheckedFirstAndRemovedWhenTheRunFails)
{
  const std::string dir = temp_dir();
  const std::string mesh = q(srmesh::test::data_path("eight.ply"));
  const std::string file = dir + "/a_file";
  write_file(file, "x\n");
  CliRun r = run_srmesh("remesh " + mesh + " -o " + q(dir + "/a.vtp") + " --keep-stages " + q(file));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "srmesh: error: --keep-stages: '" + file + "' is not a directory\n");
  r = run_srmesh("remesh " + mesh + " -o " + q(dir + "/a.vtp") + " --keep-stages " +
    q(dir + "/missing/deeper"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "srmesh: error: --keep-stages: cannot create '" + dir +
      "/missing/deeper': No such file or directory\n");
  // The directory is made before the work; a run that fails later removes it again.
  const std::string stages = dir + "/stages";
  ASSERT_EQ(std::system(("rm -rf " + q(stages)).c_str()), 0);
  r = run_srmesh("remesh " + mesh + " -o " + q(dir + "/a.vtp") + " --keep-stages " + q(stages) +
    " --target-vertices 100000000");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(exists(stages)) << "an empty directory of a failed run is removed";
}

TEST(Cli, AFailedRunLeavesEveryExistingOutputAsItWas)
{
  // Run A writes the mesh and its statistics; run B fails on its last write (the mesh is over
  // the file size limit, the statistics are not): both files are still run A's.
  const std::string dir = temp_dir();
  const std::string out = dir + "/out.vtp", stats = dir + "/out.json";
  const std::string args = "remesh " + q(srmesh::test::data_path("eight.ply")) + " -o " + q(out) +
    " --stats " + q(stats) + " --quiet";
  ASSERT_EQ(run_srmesh(args).code, 0);
  const std::string mesh_a = slurp(out), stats_a = slurp(stats);
  ASSERT_GT(mesh_a.size(), 8192u);
  const CliRun b = run_srmesh(args + " --seed 7", "ulimit -f 8;");
  EXPECT_EQ(b.code, 4);
  EXPECT_EQ(b.err.substr(b.err.rfind("srmesh: error:")), "srmesh: error: cannot write '" + out +
      "': File too large (the existing '" + out + "', '" + stats + "' kept as they were)\n");
  EXPECT_EQ(slurp(out), mesh_a);
  EXPECT_EQ(slurp(stats), stats_a);
  EXPECT_EQ(temporaries_in(dir), std::vector<std::string>());
}

TEST(Cli, AFullDiskIsAnErrorInEveryFormat)
{
  // ulimit -f: every write past 4 KB fails (SIGXFSZ is ignored, the write says EFBIG), as on a
  // full disk. No format may end with exit 0 or a truncated file in place of the old one.
  const std::string dir = temp_dir();
  for (const char* ext : { "vtp", "ply", "obj", "stl", "vtk" })
  {
    const std::string out = dir + "/big." + ext;
    write_file(out, "old\n");
    const CliRun r = run_srmesh(
      "clean " + q(srmesh::test::data_path("kitten.ply")) + " -o " + q(out), "ulimit -f 4;");
    EXPECT_EQ(r.code, 4) << ext;
    EXPECT_EQ(r.err.substr(r.err.rfind("srmesh: error:")), "srmesh: error: cannot write '" +
        out + "': File too large (the existing '" + out + "' kept as it was)\n");
    EXPECT_EQ(slurp(out), "old\n") << ext;
    // And the same file written without the limit is a mesh again.
    ASSERT_EQ(run_srmesh("clean " + q(srmesh::test::data_path("kitten.ply")) + " -o " + q(out)).code, 0);
    EXPECT_GT(srmesh::cli::read_mesh(out)->GetNumberOfPolys(), 1000) << ext;
  }
  const std::string json = dir + "/s.json";
  write_file(json, "old\n");
  const CliRun s = run_srmesh("remesh " + q(srmesh::test::data_path("eight.ply")) + " -o " +
    q(dir + "/small.vtp") + " --stats " + q(json) + " --quiet", "ulimit -f 0;");
  EXPECT_EQ(s.code, 4);
  EXPECT_EQ(slurp(json), "old\n");
  EXPECT_EQ(temporaries_in(dir), std::vector<std::string>());
  // Standard output is checked too: the statistics that never arrived are a failure.
  const std::string err = dir + "/stderr.txt";
  const int status = std::system(("'" + kBinary + "' stats " +
    q(srmesh::test::data_path("eight.ply")) + " --json > /dev/full 2>" + q(err)).c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 4);
  EXPECT_EQ(slurp(err), "srmesh: error: cannot write the standard output: No space left on device\n");
}

TEST(Cli, StopSignalsRemoveTheTemporaries)
{
  // SIGINT, SIGTERM, SIGHUP while the run holds its temporaries (the stage files are written,
  // the statistics are being computed): exit 128 + N, one error line, no temporary left, the
  // stage directory it made removed, the old output kept.
  const std::string dir = temp_dir();
  const std::string out = dir + "/k.vtp", stages = dir + "/stages", err = dir + "/err.txt";
  const std::string kitten = srmesh::test::data_path("kitten.ply");
  const std::pair<int, std::string> signals[] = { { SIGINT, "interrupted (SIGINT)" },
    { SIGTERM, "terminated (SIGTERM)" }, { SIGHUP, "hung up (SIGHUP)" } };
  for (const auto& s : signals)
  {
    ASSERT_EQ(std::system(("rm -rf " + q(stages)).c_str()), 0);
    write_file(out, "old\n");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> words = { kBinary, "remesh", kitten, "-o", out, "--keep-stages",
      stages, "--stats", dir + "/k.json", "--quiet" };
    std::vector<char*> argv;
    for (std::string& w : words)
    {
      argv.push_back(&w[0]);
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, kBinary.c_str(), &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    bool sent = false;
    int status = 0;
    for (int i = 0; i < 120000 && !sent; ++i) // up to 2 minutes
    {
      if (::waitpid(pid, &status, WNOHANG) == pid)
      {
        break;
      }
      if (!temporaries_in(stages).empty())
      {
        ::kill(pid, s.first);
        sent = true;
      }
      ::usleep(1000);
    }
    if (sent)
    {
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    }
    ASSERT_TRUE(sent) << "the run ended before its temporaries were seen: " << slurp(err);
    ASSERT_TRUE(WIFEXITED(status)) << s.second;
    EXPECT_EQ(WEXITSTATUS(status), 128 + s.first) << s.second;
    const std::string text = slurp(err);
    EXPECT_EQ(text.substr(text.rfind("srmesh: error:")),
      "srmesh: error: " + s.second + ", no output written\n");
    EXPECT_EQ(temporaries_in(dir), std::vector<std::string>()) << s.second;
    EXPECT_FALSE(exists(stages)) << s.second;
    EXPECT_EQ(slurp(out), "old\n") << s.second;
  }
}

TEST(Cli, OutOfMemoryIsOneLineInWorkerThreadsToo)
{
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ulimit -v and AddressSanitizer's shadow memory do not mix";
#endif
  // stats --ref on 477600 triangles builds both closest-point trees in parallel (a helper thread,
  // and the right half of each tree on a thread of its own): under a virtual memory limit the
  // allocation that fails is often a worker's, which used to end in std::terminate (exit 134).
  const std::string dir = temp_dir();
  const std::string big = dir + "/sphere.ply";
  if (!exists(big))
  {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetThetaResolution(600);
    sphere->SetPhiResolution(400);
    sphere->Update();
    srmesh::cli::write_mesh(sphere->GetOutput(), big);
  }
  for (const char* limit : { "300000", "400000", "500000" })
  {
    const CliRun r = run_srmesh("stats " + q(big) + " --ref " + q(big) + " --json",
      std::string("ulimit -v ") + limit + ";");
    EXPECT_TRUE(r.code == 0 || r.code == 4) << limit << ": exit " << r.code << " " << r.err;
    if (r.code == 4)
    {
      EXPECT_EQ(r.err, "srmesh: error: out of memory\n") << limit;
    }
  }
}

TEST(Cli, ABadInputIsExit3InEveryCommand)
{
  const std::string dir = temp_dir();
  const std::string index = dir + "/index.obj", flat = dir + "/flat.obj", out = dir + "/x.vtp";
  write_file(index, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 8\n");
  write_file(flat, "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n");
  std::remove(out.c_str());
  for (const std::string& command : { "remesh " + q(index) + " -o " + q(out),
         "clean " + q(index) + " -o " + q(out), "curvature " + q(index) + " -o " + q(out),
         "segment " + q(index) + " --sites 2 -o " + q(out), "stats " + q(index) })
  {
    const CliRun r = run_srmesh(command);
    EXPECT_EQ(r.code, 3) << command;
    EXPECT_EQ(r.err, "srmesh: error: cannot read " + q(index) + ": line 4: 8 refers to point 8 of 3\n")
      << command;
  }
  const CliRun ref = run_srmesh("stats " + q(srmesh::test::data_path("eight.ply")) + " --ref " + q(index));
  EXPECT_EQ(ref.code, 3);
  EXPECT_EQ(ref.err, "srmesh: error: cannot read " + q(index) + ": line 4: 8 refers to point 8 of 3\n");
  const std::string nothing = "srmesh: error: nothing left after cleaning: all 2 triangles are "
                              "degenerate or duplicated (0 with a repeated corner, 2 of zero area, "
                              "0 duplicated)\n";
  for (const std::string& command :
    { "remesh " + q(flat) + " -o " + q(out), "clean " + q(flat) + " -o " + q(out) })
  {
    const CliRun r = run_srmesh(command);
    EXPECT_EQ(r.code, 3) << command;
    EXPECT_EQ(r.err.substr(r.err.rfind("srmesh: error:")), nothing) << command;
  }
}

// An input of 16 MB or more makes srmesh start itself again with glibc's huge-page tunable
// (apps/srmesh.cxx): the run must see the same arguments and give the same output as a run
// without the restart.
TEST(Cli, ALargeInputGivesTheSameResultWithTheHugePageRestart)
{
  std::string obj = "# a tetrahedron behind 16 MB of comments\n";
  const std::string comment = "# " + std::string(1000, 'x') + "\n";
  while (obj.size() < 17u * 1024u * 1024u)
  {
    obj += comment;
  }
  obj += "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string big = temp_dir() + "/large.obj";
  write_file(big, obj);
  const CliRun restarted = run_srmesh("stats " + q(big) + " --json");
  const CliRun plain = run_srmesh("stats " + q(big) + " --json", "SRMESH_HUGE_PAGES=0");
  EXPECT_EQ(restarted.code, 0) << restarted.err;
  EXPECT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(restarted.out.find("\"vertices\": 4,"), std::string::npos) << restarted.out;
  EXPECT_EQ(restarted.out, plain.out);
  EXPECT_EQ(restarted.err, plain.err);
  std::remove(big.c_str());
}
