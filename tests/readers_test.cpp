// Reading hostile input (issue 17): srmesh's own legacy .vtk reader against vtkPolyDataReader,
// and the exact "srmesh: error:" line and exit code 3 for every input that used to crash, hang
// or be read wrongly (non-regular files, truncated and random .vtk, PLY without x/y/z, OBJ, VTK
// and VTP indices out of range, huge polygons, coordinates outside the supported range).
#include "cli.h"
#include "test_meshes.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>

namespace
{
const std::string kBinary = SRMESH_BINARY;

std::string temp_dir()
{
  const std::string base = std::string(SRMESH_BUILD_DIR) + "/Testing/Temporary";
  ::mkdir((std::string(SRMESH_BUILD_DIR) + "/Testing").c_str(), 0755);
  ::mkdir(base.c_str(), 0755);
  ::mkdir((base + "/readers_test").c_str(), 0755);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = base + "/readers_test/" + (info ? info->name() : "common");
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

struct CliRun
{
  int code;
  std::string err;
};

// `srmesh stats FILE`, with a timeout: a reader that blocks is a failure, not a hung test.
CliRun stats(const std::string& file)
{
  const std::string err = temp_dir() + "/stderr.txt";
  const std::string cmd =
    "timeout 60 '" + kBinary + "' stats '" + file + "' >/dev/null 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  return { WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err) };
}

// Expects exit 3 and exactly the line "srmesh: error: " + message.
void expect_input_error(const std::string& file, const std::string& message)
{
  const CliRun r = stats(file);
  EXPECT_EQ(r.code, 3) << file;
  EXPECT_EQ(r.err, "srmesh: error: " + message + "\n");
}

std::string off_sphere(double scale, const std::string& extra_points = "",
  const std::string& extra_faces = "", int extra_point_count = 0, int extra_face_count = 0)
{
  const srmesh::TriMesh s = srmesh::test::icosphere(2);
  std::ostringstream o;
  o.precision(17);
  o << "OFF\n"
    << s.points.size() + extra_point_count << ' ' << s.faces.size() + extra_face_count << " 0\n";
  for (const auto& p : s.points)
  {
    o << p.x() * scale << ' ' << p.y() * scale << ' ' << p.z() * scale << '\n';
  }
  o << extra_points;
  for (const auto& f : s.faces)
  {
    o << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  }
  o << extra_faces;
  return o.str();
}

// Points and cells (as triangles, the way read_mesh gives them) of two readings, equal exactly.
void expect_same_mesh(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << what << " point " << i;
  }
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys()) << what;
  auto ia = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto ib = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell())
  {
    vtkIdType na, nb;
    const vtkIdType *pa, *pb;
    ia->GetCurrentCell(na, pa);
    ib->GetCurrentCell(nb, pb);
    ASSERT_EQ(na, nb) << what;
    for (vtkIdType k = 0; k < na; ++k)
    {
      ASSERT_EQ(pa[k], pb[k]) << what << " cell " << ia->GetCurrentCellId();
    }
  }
}
} // namespace

TEST(Readers, NonRegularFilesAreRefusedWithoutBlocking)
{
  const std::string fifo = temp_dir() + "/fifo.obj";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  expect_input_error(fifo, "cannot read '" + fifo + "': not a regular file (a FIFO)");
  expect_input_error("/dev/zero.ply", "cannot read '/dev/zero.ply': No such file or directory");
  const std::string dev = temp_dir() + "/zero.stl";
  ::unlink(dev.c_str());
  ASSERT_EQ(::symlink("/dev/zero", dev.c_str()), 0);
  expect_input_error(dev, "cannot read '" + dev + "': not a regular file (a character device)");
}

// srmesh's legacy reader gives what vtkPolyDataReader (+ vtkTriangleFilter) gave, point for
// point and triangle for triangle, on every testing_data mesh written by vtkPolyDataWriter as
// ASCII and BINARY, versions 4.2 (cell counts) and 5.1 (offsets): the same mesh afterwards.
// SRMESH_TESTING_DATA=/work/shared/meshes runs it on the shared meshes.
TEST(Readers, LegacyVtkReadsWhatVtkRead)
{
  const char* env = std::getenv("SRMESH_TESTING_DATA");
  const std::string data = env ? env : srmesh::test::data_path("");
  DIR* dir = ::opendir(data.c_str());
  ASSERT_TRUE(dir);
  int compared = 0;
  while (const dirent* e = ::readdir(dir))
  {
    const std::string name = e->d_name;
    const std::string ext = name.size() > 4 ? name.substr(name.size() - 4) : "";
    if (ext != ".ply" && ext != ".obj")
    {
      continue;
    }
    vtkSmartPointer<vtkPolyData> source = srmesh::cli::read_mesh(data + "/" + name);
    for (int version : { 42, 51 })
    {
      for (bool binary : { false, true })
      {
        const std::string file = temp_dir() + "/" + name + "." + std::to_string(version) +
          (binary ? ".bin" : ".ascii") + ".vtk";
        auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
        writer->SetInputData(source);
        writer->SetFileName(file.c_str());
        writer->SetFileVersion(version);
        if (binary)
        {
          writer->SetFileTypeToBinary();
        }
        ASSERT_EQ(writer->Write(), 1);
        auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
        reader->SetFileName(file.c_str());
        reader->Update();
        auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
        tri->SetInputData(reader->GetOutput());
        tri->PassLinesOff();
        tri->PassVertsOff();
        tri->Update();
        expect_same_mesh(srmesh::cli::read_mesh(file), tri->GetOutput(), file);
        ++compared;
      }
    }
  }
  ::closedir(dir);
  EXPECT_GE(compared, 4);
}

TEST(Readers, LegacyVtkStripsAndPolygons)
{
  // Version 4.2 cells: a quad and a strip of 4 points (2 triangles each), a vertex and a line
  // (dropped).
  const std::string file = temp_dir() + "/cells.vtk";
  write_file(file, "# vtk DataFile Version 4.2\ncells\nASCII\nDATASET POLYDATA\n"
                   "POINTS 5 double\n0 0 0 1 0 0 1 1 0 0 1 0 2 1 0\n"
                   "VERTICES 1 2\n1 4\nLINES 1 3\n2 0 4\n"
                   "POLYGONS 1 5\n4 0 1 2 3\nTRIANGLE_STRIPS 1 5\n4 1 4 2 3\n"
                   "POINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n");
  vtkSmartPointer<vtkPolyData> mesh = srmesh::cli::read_mesh(file);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 5);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 4);
  EXPECT_EQ(mesh->GetNumberOfLines(), 0);
}

TEST(Readers, BrokenLegacyVtk)
{
  const std::string dir = temp_dir();
  const std::string head = "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n";
  write_file(dir + "/t.vtk", head + "POINTS 3 float\n0 0 0 1 0          \n");
  expect_input_error(dir + "/t.vtk",
    "cannot read '" + dir + "/t.vtk': the file ends early (POINTS value 5 of 9)");
  write_file(dir + "/h.vtk", head + "POINTS 3 float\n0 0 0 1\n");
  expect_input_error(dir + "/h.vtk", "cannot read '" + dir +
      "/h.vtk': the file ends early (POINTS: 9 values do not fit in the 9 bytes left)");
  write_file(dir + "/c.vtk", "# vtk DataFile Version 3.0\nvtk output\nBINARY\nDATASET POLYDATA\n"
                             "POINTS 100000000 float\n\x01\x02garbage");
  expect_input_error(dir + "/c.vtk",
    "cannot read '" + dir + "/c.vtk': bad POINTS count '100000000'");
  write_file(dir + "/k.vtk", head + "PIONTS 3 float\n");
  expect_input_error(dir + "/k.vtk",
    "cannot read '" + dir + "/k.vtk': unexpected 'pionts' in a POLYDATA file");
  write_file(dir + "/i.vtk", "# vtk DataFile Version 4.2\nvtk output\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n");
  expect_input_error(dir + "/i.vtk", "cannot read '" + dir + "/i.vtk': cell 0 refers to point 7 of 3");
  write_file(dir + "/o.vtk", head + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 3 3\n"
                                    "OFFSETS vtktypeint64\n0 5 3\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  expect_input_error(dir + "/o.vtk", "cannot read '" + dir + "/o.vtk': POLYGONS OFFSETS decrease at 2");
  write_file(dir + "/u.vtk", "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  expect_input_error(dir + "/u.vtk",
    "cannot read '" + dir + "/u.vtk': DATASET UNSTRUCTURED_GRID is not POLYDATA");
}

TEST(Readers, PlyVertexWithoutCoordinates)
{
  const std::string file = temp_dir() + "/uv.ply";
  write_file(file, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float u\nproperty float v\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0\n1 0\n0 1\n3 0 1 2\n");
  expect_input_error(file, "cannot read '" + file + "': the PLY vertex element has no property 'x'");
}

TEST(Readers, ObjIndicesAreChecked)
{
  const std::string dir = temp_dir();
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  write_file(dir + "/a.obj", tri + "f 1 2 4 3000000\n");
  expect_input_error(dir + "/a.obj", "cannot read '" + dir + "/a.obj': line 4: 4 refers to point 4 of 3");
  write_file(dir + "/n.obj", tri + "f -1 -2 -4\n");
  expect_input_error(dir + "/n.obj", "cannot read '" + dir + "/n.obj': line 4: -4 refers to point -4 of 3");
  write_file(dir + "/t.obj", tri + "vt 0 0\nf 1/1 2/5 3/1\n");
  expect_input_error(dir + "/t.obj",
    "cannot read '" + dir + "/t.obj': line 5: 2/5 refers to texture coordinate 5 of 1");
  write_file(dir + "/b.obj", tri + "f 1 2 3x\n");
  expect_input_error(dir + "/b.obj", "cannot read '" + dir + "/b.obj': line 4: bad index '3x'");
  // What is accepted: v/vt/vn and v//vn.
  write_file(dir + "/ok.obj", tri + "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n");
  EXPECT_EQ(stats(dir + "/ok.obj").code, 0);
  write_file(dir + "/ok2.obj", tri + "vn 0 0 1\nf 1//1 2//1 3//1\n");
  EXPECT_EQ(stats(dir + "/ok2.obj").code, 0);
}

TEST(Readers, VtpIndicesAreChecked)
{
  const std::string file = temp_dir() + "/i.vtp";
  write_file(file,
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
    "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"3\" "
    "NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"1\">\n"
    "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
    "0 0 0 1 0 0 0 1 0</DataArray></Points>\n<Polys>"
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 9</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>\n"
    "</Piece>\n</PolyData>\n</VTKFile>\n");
  expect_input_error(file, "'" + file + "': cell 0 refers to point 9 of 3");
}

TEST(Readers, HugePolygonsAreRefused)
{
  const std::string dir = temp_dir();
  for (int n : { 1000, 1001 })
  {
    std::ostringstream o;
    for (int i = 0; i < n; ++i)
    {
      const double a = 2 * M_PI * i / n;
      o << "v " << std::cos(a) << ' ' << std::sin(a) << " 0\n";
    }
    o << "f";
    for (int i = 1; i <= n; ++i)
    {
      o << ' ' << i;
    }
    o << '\n';
    const std::string file = dir + "/p" + std::to_string(n) + ".obj";
    write_file(file, o.str());
    if (n == 1000)
    {
      EXPECT_EQ(stats(file).code, 0);
    }
    else
    {
      expect_input_error(file,
        "'" + file + "': cell 0 is a polygon of 1001 points (at most 1000 are triangulated)");
    }
  }
}

TEST(Readers, SupportedCoordinateRange)
{
  const std::string dir = temp_dir();
  write_file(dir + "/big.off", off_sphere(1e60));
  expect_input_error(dir + "/big.off",
    "'" + dir + "/big.off': point 0 has a coordinate of magnitude 8.51e+59 (the supported range is "
    "|x| <= 1e50)");
  write_file(dir + "/small.off", off_sphere(1e-60));
  expect_input_error(dir + "/small.off", "'" + dir + "/small.off': the bounding-box diagonal " +
      "3.46e-60 is below the supported minimum of 1e-50");
  // At the ends of the range the sphere is read and measured like the unit one.
  for (double scale : { 1e-48, 1e48 })
  {
    write_file(dir + "/s.off", off_sphere(scale));
    EXPECT_EQ(stats(dir + "/s.off").code, 0) << scale;
  }
}

// Bounded work: 1001 components (tiny icosahedra, kept by the cleaning) are refused before the
// segmentation; 1000 would be remeshed (about 13 s, not run here).
TEST(Readers, TooManyComponentsAreRefused)
{
  const srmesh::TriMesh ico = srmesh::test::icosphere(0);
  std::ostringstream o;
  const int n = 1001;
  o << "OFF\n" << n * ico.points.size() << ' ' << n * ico.faces.size() << " 0\n";
  for (int c = 0; c < n; ++c)
  {
    for (const auto& p : ico.points)
    {
      o << p.x() + 3 * c << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  }
  for (int c = 0; c < n; ++c)
  {
    const int base = c * static_cast<int>(ico.points.size());
    for (const auto& f : ico.faces)
    {
      o << "3 " << base + f[0] << ' ' << base + f[1] << ' ' << base + f[2] << '\n';
    }
  }
  const std::string dir = temp_dir();
  write_file(dir + "/many.off", o.str());
  const std::string err = dir + "/remesh.txt";
  const int status = std::system(("timeout 60 '" + kBinary + "' remesh '" + dir +
    "/many.off' -o '" + dir + "/out.vtp' --quiet 2>'" + err + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string text = slurp(err);
  EXPECT_NE(text.find("srmesh: error: the cleaned mesh has 1001 components: at most 1000 are "
                      "remeshed (drop small ones first: srmesh clean --min-component-faces N)\n"),
    std::string::npos)
    << text;
}
