// Reading hostile input (issue 17): srmesh's own legacy .vtk, PLY, OBJ and STL readers against
// VTK's readers, exact readings of small procedural files (PLY byte orders, types and element
// orders, OBJ index forms, STL point merging), and the exact "srmesh: error:" line and exit
// code 3 for every input that used to crash, hang or be read wrongly (non-regular files, truncated and random .vtk, PLY without x/y/z, OBJ, VTK
// and VTP indices out of range, huge polygons, coordinates outside the supported range).
#include "cli.h"
#include "test_files.h"
#include "test_meshes.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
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
  return srmesh::test::test_directory("readers_test");
}

using srmesh::test::slurp;
using srmesh::test::write_file;

// `srmesh stats FILE`, with a timeout: a reader that blocks is a failure, not a hung test.
srmesh::test::CommandRun stats(const std::string& file)
{
  return srmesh::test::run_srmesh(temp_dir(), "stats '" + file + "'", "timeout 60");
}

// Expects exit 3 and exactly the line "srmesh: error: " + message.
void expect_input_error(const std::string& file, const std::string& message)
{
  const srmesh::test::CommandRun r = stats(file);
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

namespace
{
// The points (x y z each) and the triangles (3 indices each) read_mesh gives.
struct Reading
{
  std::vector<double> points;
  std::vector<vtkIdType> triangles;
};
Reading reading(const std::string& file)
{
  vtkSmartPointer<vtkPolyData> mesh = srmesh::cli::read_mesh(file);
  Reading r;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    r.points.insert(r.points.end(), p, p + 3);
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    EXPECT_EQ(n, 3);
    r.triangles.insert(r.triangles.end(), ids, ids + n);
  }
  return r;
}

// Bytes of `v` in big-endian order.
template <typename T>
std::string big_endian(T v)
{
  std::string b(sizeof v, '\0');
  std::memcpy(&b[0], &v, sizeof v);
  return std::string(b.rbegin(), b.rend());
}
template <typename T>
std::string little_endian(T v)
{
  std::string b(sizeof v, '\0');
  std::memcpy(&b[0], &v, sizeof v);
  return b;
}

const std::string kPlyVertex =
  "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
const std::vector<double> kUnitTriangle = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
} // namespace

// Every PLY, OBJ (but spot_uv.obj: see ObjTextureIndicesDoNotSplitTheMesh) and STL of
// testing_data read point for point and triangle for triangle as vtkPLYReader, vtkOBJReader and
// vtkSTLReader (+ vtkTriangleFilter) read it; the STLs are testing_data's PLYs written by
// vtkSTLWriter, ASCII and binary. SRMESH_TESTING_DATA=/work/shared/meshes runs it there.
TEST(Readers, PlyObjStlReadWhatVtkRead)
{
  const char* env = std::getenv("SRMESH_TESTING_DATA");
  const std::string data = env ? env : srmesh::test::data_path("");
  DIR* dir = ::opendir(data.c_str());
  ASSERT_TRUE(dir);
  int compared = 0;
  const auto vtk_reading = [](vtkAbstractPolyDataReader* reader, const std::string& file) {
    reader->SetFileName(file.c_str());
    reader->Update();
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputData(reader->GetOutput());
    tri->PassLinesOff();
    tri->PassVertsOff();
    tri->Update();
    return vtkSmartPointer<vtkPolyData>(tri->GetOutput());
  };
  while (const dirent* e = ::readdir(dir))
  {
    const std::string name = e->d_name;
    const std::string ext = name.size() > 4 ? name.substr(name.size() - 4) : "";
    const std::string file = data + "/" + name;
    if (ext == ".obj" && name != "spot_uv.obj")
    {
      expect_same_mesh(srmesh::cli::read_mesh(file),
        vtk_reading(vtkSmartPointer<vtkOBJReader>::New(), file), file);
      ++compared;
    }
    if (ext != ".ply")
    {
      continue;
    }
    expect_same_mesh(srmesh::cli::read_mesh(file),
      vtk_reading(vtkSmartPointer<vtkPLYReader>::New(), file), file);
    ++compared;
    for (bool binary : { false, true })
    {
      const std::string stl = temp_dir() + "/" + name + (binary ? ".bin" : ".ascii") + ".stl";
      auto writer = vtkSmartPointer<vtkSTLWriter>::New();
      writer->SetInputData(srmesh::cli::read_mesh(file));
      writer->SetFileName(stl.c_str());
      binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
      ASSERT_EQ(writer->Write(), 1);
      expect_same_mesh(srmesh::cli::read_mesh(stl),
        vtk_reading(vtkSmartPointer<vtkSTLReader>::New(), stl), stl);
      ++compared;
    }
  }
  ::closedir(dir);
  EXPECT_GE(compared, 12);
}

TEST(Readers, PlyBinaryBigEndian)
{
  const std::string file = temp_dir() + "/be.ply";
  std::string body;
  for (double c : kUnitTriangle)
  {
    body += big_endian(static_cast<float>(c));
  }
  body += big_endian<std::uint8_t>(3) + big_endian<std::int32_t>(2) + big_endian<std::int32_t>(0) +
    big_endian<std::int32_t>(1);
  write_file(file, "ply\nformat binary_big_endian 1.0\n" + kPlyVertex +
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + body);
  const Reading r = reading(file);
  EXPECT_EQ(r.points, kUnitTriangle);
  EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 2, 0, 1 }));
}

// Double coordinates are kept: 0.1 and 1 + 2^-40 are not floats (vtkPLYReader gave
// 0.100000001490116 and 1).
TEST(Readers, PlyDoubleCoordinatesAreKept)
{
  const double a = 0.1, b = 1 + std::ldexp(1.0, -40);
  ASSERT_NE(double(float(a)), a);
  ASSERT_NE(double(float(b)), b);
  const std::vector<double> expected = { 0, 0, 0, a, 0, 0, 0, b, 0 };
  const std::string head = "element vertex 3\nproperty double x\nproperty float64 y\n"
                           "property double z\nelement face 1\n"
                           "property list uint8 int32 vertex_indices\nend_header\n";
  const std::string dir = temp_dir();
  write_file(dir + "/a.ply", "ply\nformat ascii 1.0\n" + head +
      "0 0 0\n0.1 0 0\n0 1.0000000000009095 0\n3 0 1 2\n");
  std::string body;
  for (double c : expected)
  {
    body += little_endian(c);
  }
  write_file(dir + "/b.ply", "ply\nformat binary_little_endian 1.0\n" + head + body +
      little_endian<std::uint8_t>(3) + little_endian<std::int32_t>(0) +
      little_endian<std::int32_t>(1) + little_endian<std::int32_t>(2));
  for (const char* f : { "/a.ply", "/b.ply" })
  {
    const Reading r = reading(dir + f);
    EXPECT_EQ(r.points, expected) << f;
    EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 0, 1, 2 })) << f;
  }
}

// Elements in any order, other elements and properties skipped: a material element before the
// vertices, the faces before the vertices, a list and a double among the vertex properties,
// the face list named vertex_index.
TEST(Readers, PlyElementsInAnyOrder)
{
  const std::string dir = temp_dir();
  write_file(dir + "/a.ply", "ply\nformat ascii 1.0\ncomment x\nelement material 2\n"
                             "property uchar red\nproperty list uchar float weights\n"
                             "element face 2\nproperty list uchar uint vertex_index\n"
                             "property int flags\n"
                             "element vertex 4\nproperty double w\nproperty float x\n"
                             "property list int short ids\nproperty float y\n"
                             "property float z\nend_header\n"
                             "255 2 0.5 0.25\n0 0\n"
                             "3 0 1 2 7\n3 0 2 3 7\n"
                             "9 0 1 5 0 0\n9 1 2 6 7 0 0\n9 1 0 1 0\n9 0 0 1 0\n");
  const Reading r = reading(dir + "/a.ply");
  EXPECT_EQ(r.points, (std::vector<double>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }));
  EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 0, 1, 2, 0, 2, 3 }));
  // Binary, faces first (vtkPLYReader crashed on this one).
  std::string body = little_endian<std::uint8_t>(3);
  for (std::int32_t i : { 0, 1, 2 })
  {
    body += little_endian(i);
  }
  for (double c : kUnitTriangle)
  {
    body += little_endian(static_cast<float>(c));
  }
  write_file(dir + "/b.ply", "ply\nformat binary_little_endian 1.0\nelement face 1\n"
                             "property list uchar int vertex_indices\n" + kPlyVertex +
      "end_header\n" + body);
  const Reading b = reading(dir + "/b.ply");
  EXPECT_EQ(b.points, kUnitTriangle);
  EXPECT_EQ(b.triangles, (std::vector<vtkIdType>{ 0, 1, 2 }));
}

// List count and index types: int counts with uchar indices, ushort counts with uint indices,
// little- and big-endian; a quad becomes two triangles.
TEST(Readers, PlyListTypes)
{
  const std::string dir = temp_dir();
  const std::vector<double> square = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  int n = 0;
  for (bool big : { false, true })
  {
    for (const char* types : { "int uchar", "ushort uint", "char short" })
    {
      std::string body;
      for (double c : square)
      {
        body += big ? big_endian(static_cast<float>(c)) : little_endian(static_cast<float>(c));
      }
      const std::string t = types;
      const auto put = [&](const std::string& type, int v) {
        if (type == "int") return big ? big_endian<std::int32_t>(v) : little_endian<std::int32_t>(v);
        if (type == "uint") return big ? big_endian<std::uint32_t>(v) : little_endian<std::uint32_t>(v);
        if (type == "ushort") return big ? big_endian<std::uint16_t>(v) : little_endian<std::uint16_t>(v);
        if (type == "short") return big ? big_endian<std::int16_t>(v) : little_endian<std::int16_t>(v);
        return std::string(1, static_cast<char>(v)); // char, uchar
      };
      const std::string count = t.substr(0, t.find(' ')), index = t.substr(t.find(' ') + 1);
      body += put(count, 4);
      for (int i : { 0, 1, 2, 3 })
      {
        body += put(index, i);
      }
      const std::string file = dir + "/l" + std::to_string(n++) + ".ply";
      write_file(file, std::string("ply\nformat ") +
          (big ? "binary_big_endian" : "binary_little_endian") +
          " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list " + types + " vertex_indices\nend_header\n" + body);
      const Reading r = reading(file);
      EXPECT_EQ(r.points, square) << types;
      EXPECT_EQ(r.triangles.size(), 6u) << types;
    }
  }
}

TEST(Readers, BrokenPly)
{
  const std::string dir = temp_dir();
  const std::string head = "ply\nformat binary_little_endian 1.0\n" + kPlyVertex +
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  for (double c : kUnitTriangle)
  {
    body += little_endian(static_cast<float>(c));
  }
  write_file(dir + "/t.ply", head + body.substr(0, 20));
  expect_input_error(dir + "/t.ply", "cannot read '" + dir + "/t.ply': the PLY element 'vertex' "
      "declares 3 items, more than the 20 bytes left can hold");
  write_file(dir + "/i.ply", head + body + little_endian<std::uint8_t>(3) +
      little_endian<std::int32_t>(0) + little_endian<std::int32_t>(1) + little_endian<std::int32_t>(3));
  expect_input_error(dir + "/i.ply", "cannot read '" + dir + "/i.ply': face 0 refers to vertex 3 of 3");
  write_file(dir + "/l.ply", head + body + little_endian<std::uint8_t>(200) + "abc");
  expect_input_error(dir + "/l.ply", "cannot read '" + dir +
      "/l.ply': the file ends early (PLY element 'face' 0 of 1)");
  write_file(dir + "/c.ply", "ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n0 0 0\n");
  expect_input_error(dir + "/c.ply", "cannot read '" + dir + "/c.ply': the PLY element 'vertex' "
      "declares 100000000 items, more than the 6 bytes left can hold");
  write_file(dir + "/f.ply", "ply\nformat ascii 1.0\n" + kPlyVertex + "end_header\n0 0 0\n1 0 0\n0 1 0 2\n");
  expect_input_error(dir + "/f.ply", "cannot read '" + dir +
      "/f.ply': PLY element 'vertex' 2 has more values on its line than properties");
  write_file(dir + "/n.ply", "ply\nformat ascii 1.0\n" + kPlyVertex + "end_header\n0 0 0\n1 0 0x\n0 1 0\n");
  expect_input_error(dir + "/n.ply", "cannot read '" + dir + "/n.ply': bad PLY number '0x' (a float)");
  write_file(dir + "/h.ply", "ply\nformat ascii 1.0\n" + kPlyVertex);
  expect_input_error(dir + "/h.ply", "cannot read '" + dir + "/h.ply': the PLY header has no end_header");
}

// Negative (relative) indices, every corner form (also mixed in one face), a comment after a
// face, a line continued by '\', lines and points (checked, then dropped).
TEST(Readers, ObjIndexForms)
{
  const std::string file = temp_dir() + "/forms.obj";
  write_file(file, "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
                   "f 1/1/1 2/2/1 3//1 # a comment\n"
                   "v 0 1 0\n"
                   "f -4/-2 -2/1 \\\n -1//-1\n"
                   "l 1 2 -1\np -1\n");
  const Reading r = reading(file);
  EXPECT_EQ(r.points, (std::vector<double>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }));
  EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 0, 1, 2, 0, 2, 3 }));
  const std::string dir = temp_dir();
  write_file(dir + "/r.obj", "v 0 0 0\nv 1 0 0\nvn 0 0 1\nf -1 -2 1//-2\nv 0 1 0\n");
  expect_input_error(dir + "/r.obj", "cannot read '" + dir + "/r.obj': line 4: 1//-2 refers to normal -2 of 1");
  write_file(dir + "/v.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error(dir + "/v.obj", "cannot read '" + dir + "/v.obj': line 1: a vertex needs 3 coordinates");
  write_file(dir + "/f.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
  expect_input_error(dir + "/f.obj", "cannot read '" + dir + "/f.obj': line 3: a face needs at least 3 corners");
  write_file(dir + "/x.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n");
  expect_input_error(dir + "/x.obj", "cannot read '" + dir +
      "/x.obj': line 3: bad coordinate '1e39' (not a float number)");
}

// OBJ coordinates are rounded to float as vtkOBJReader rounds them, except on a mesh far from
// the origin (a coordinate above 100 times its diagonal), whose doubles are kept: a triangle of
// size 0.1 at 1e7 (float step 1) would collapse to a point.
TEST(Readers, ObjFarFromTheOriginKeepsDoubles)
{
  const std::string near = temp_dir() + "/near.obj";
  write_file(near, "v 0.1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(reading(near).points[0], static_cast<double>(0.1f));
  const std::string far = temp_dir() + "/far.obj";
  write_file(far, "v 10000000.1 10000000 0\nv 10000000 10000000.1 0\nv 10000000 10000000 0.1\n"
                  "f 1 2 3\n");
  const Reading r = reading(far);
  ASSERT_EQ(r.points.size(), 9u);
  EXPECT_EQ(r.points[0], 10000000.1);
  EXPECT_EQ(r.points[4], 10000000.1);
  EXPECT_EQ(r.points[8], 0.1);
}

// OFF numbers are whole words: stream extraction read "12.-06506 0 0" as x = 12, y = -6506,
// z = 0 (a fuzzed file remeshed that way, exit 0).
TEST(Readers, OffNumbersAreWholeWords)
{
  const std::string dir = temp_dir();
  write_file(dir + "/x.off", "OFF\n3 1 0\n0 0 0\n12.-06506 0 0\n0 1 0\n3 0 1 2\n");
  expect_input_error(dir + "/x.off", "'" + dir + "/x.off' line 4: bad vertex");
  write_file(dir + "/f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2x\n");
  expect_input_error(dir + "/f.off", "'" + dir + "/f.off' line 6: face has fewer indices than it declares");
  write_file(dir + "/ok.off", "OFF\n3 1 0\n0 0 0\n1e0 0 0 # a comment\n0 +1 0\n3 0 1 2\n");
  EXPECT_EQ(reading(dir + "/ok.off").points, (std::vector<double>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }));
}

// Texture indices other than the vertex ones do not change the mesh (vtkOBJReader gave every
// face its own points then: spot_uv.obj was 5856 separate triangles).
TEST(Readers, ObjTextureIndicesDoNotSplitTheMesh)
{
  const std::string file = temp_dir() + "/uv.obj";
  write_file(file, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nf 1/2 2/1 3/2\nf 1/1 3/1 4/2\n");
  const Reading r = reading(file);
  EXPECT_EQ(r.points.size(), 12u);
  EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 0, 1, 2, 0, 2, 3 }));
}

// STL points are merged as vtkSTLReader merges them: equal coordinates (0 and -0 too) are one
// point, numbered in the order of first use; a triangle with two corners merged is dropped.
TEST(Readers, StlPointsAreMerged)
{
  const std::string dir = temp_dir();
  const float t[4][9] = { { 0, 0, 0, 1, 0, 0, 1, 1, 0 }, { -0.0f, 0, 0, 1, 1, 0, 0, 1, 0 },
    { 1, 0, 0, 1, 0, 0, 1, 1, 0 }, { 0, 1, 0, 0, 0, 0, 0, 0, 2 } };
  std::string ascii = "solid s\n", binary = std::string(80, ' ') + little_endian<std::uint32_t>(4);
  for (const auto& tri : t)
  {
    ascii += "facet normal 0 0 1\n outer loop\n";
    binary += little_endian(0.0f) + little_endian(0.0f) + little_endian(1.0f);
    for (int k = 0; k < 9; k += 3)
    {
      std::ostringstream v;
      v << "  vertex " << tri[k] << ' ' << tri[k + 1] << ' ' << tri[k + 2] << '\n';
      ascii += v.str();
      binary += little_endian(tri[k]) + little_endian(tri[k + 1]) + little_endian(tri[k + 2]);
    }
    ascii += " endloop\nendfacet\n";
    binary += std::string(2, '\0');
  }
  write_file(dir + "/a.stl", ascii + "endsolid s\n");
  write_file(dir + "/b.stl", binary);
  for (const char* f : { "/a.stl", "/b.stl" })
  {
    const Reading r = reading(dir + f);
    EXPECT_EQ(r.points, (std::vector<double>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 2 })) << f;
    EXPECT_EQ(r.triangles, (std::vector<vtkIdType>{ 0, 1, 2, 0, 2, 3, 3, 0, 4 })) << f;
  }
  // A binary header that starts with "solid", and bytes after the triangles: still binary.
  write_file(dir + "/d.stl", "solid by some exporter" + binary.substr(22) + std::string(7, 'x'));
  EXPECT_EQ(reading(dir + "/d.stl").triangles, (std::vector<vtkIdType>{ 0, 1, 2, 0, 2, 3, 3, 0, 4 }));
  write_file(dir + "/c.stl", binary.substr(0, 80) + little_endian<std::uint32_t>(5) + binary.substr(84));
  expect_input_error(dir + "/c.stl", "cannot read '" + dir +
      "/c.stl': the binary STL header declares 5 triangles, the file holds at most 4");
  write_file(dir + "/s.stl", "solid s\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0\n"
                             "  vertex 0 1 0\n endloop\nendfacet\n");
  expect_input_error(dir + "/s.stl", "cannot read '" + dir +
      "/s.stl': line 6: bad coordinate 'vertex'");
  write_file(dir + "/e.stl", "solid s\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n");
  expect_input_error(dir + "/e.stl", "cannot read '" + dir +
      "/e.stl': the file ends early (in facet 0)");
}
