// Image regression tests of the renderer (apps/render.h) through vtkTesting, against the
// baselines in testing_data/baselines/. A missing baseline makes vtkTesting write the candidate
// image to build/Testing/Temporary/ and the test fail: look at it, then copy it into
// testing_data/baselines/ and commit it. Needs X: ctest runs under xvfb-run -a.
#include "cli.h"
#include "vtkSRMeshConvertInternal.h"
#include "render.h"
#include "test_meshes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTesting.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <sys/stat.h>

namespace
{
vtkSmartPointer<vtkPolyData> polydata(const srmesh::TriMesh& m)
{
  return srmesh::bridge::to_polydata(m);
}

std::string temp_dir()
{
  const std::string build = SRMESH_BUILD_DIR;
  ::mkdir((build + "/Testing").c_str(), 0755);
  ::mkdir((build + "/Testing/Temporary").c_str(), 0755);
  return build + "/Testing/Temporary";
}

// Renders `mesh`, compares the PNG with testing_data/baselines/<name>.png.
void expect_matches_baseline(vtkPolyData* mesh, const srmesh::cli::RenderOptions& options,
  const std::string& name)
{
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run the tests under xvfb-run -a";
  const std::string png = temp_dir() + "/" + name + "_candidate.png";
  srmesh::cli::render_to_png(mesh, options, png);
  auto testing = vtkSmartPointer<vtkTesting>::New();
  testing->AddArgument("-T");
  testing->AddArgument(temp_dir().c_str());
  testing->AddArgument("-V");
  testing->AddArgument((srmesh::test::data_path("baselines/" + name + ".png")).c_str());
  std::ostringstream log;
  const int result = testing->RegressionTest(png, 10.0, log);
  EXPECT_EQ(result, vtkTesting::PASSED) << log.str();
}
} // namespace

TEST(Render, TorusColouredByHeightWithEdges)
{
  auto mesh = polydata(srmesh::test::torus(48, 24, 2.0, 0.6));
  auto height = vtkSmartPointer<vtkDoubleArray>::New();
  height->SetName("Height");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    height->InsertNextValue(p[2] + 0.3 * p[0]);
  }
  mesh->GetPointData()->AddArray(height);
  srmesh::cli::RenderOptions options;
  options.array = "Height";
  options.edges = true;
  options.width = 400;
  options.height = 300;
  expect_matches_baseline(mesh, options, "render_torus_height_edges");
}

TEST(Render, IcospherePlain)
{
  auto mesh = polydata(srmesh::test::icosphere(2, 1.0));
  srmesh::cli::RenderOptions options;
  options.width = 300;
  options.height = 300;
  expect_matches_baseline(mesh, options, "render_icosphere_plain");
}

TEST(Render, GridCellArray)
{
  // A cell array on a flat grid seen obliquely: colours per triangle, full range.
  auto mesh = polydata(srmesh::test::grid(6, 4, 3.0, 2.0, true));
  auto id = vtkSmartPointer<vtkDoubleArray>::New();
  id->SetName("CellId");
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i)
  {
    id->InsertNextValue(static_cast<double>(i));
  }
  mesh->GetCellData()->AddArray(id);
  srmesh::cli::RenderOptions options;
  options.array = "CellId";
  options.edges = true;
  options.width = 320;
  options.height = 240;
  expect_matches_baseline(mesh, options, "render_grid_cells");
}

TEST(Render, MissingArrayIsAnInputError)
{
  auto mesh = polydata(srmesh::test::icosahedron());
  srmesh::cli::RenderOptions options;
  options.array = "Nope";
  try
  {
    srmesh::cli::render_to_png(mesh, options, temp_dir() + "/never.png");
    FAIL() << "no exception";
  }
  catch (const srmesh::cli::Failure& f)
  {
    EXPECT_EQ(f.code, srmesh::cli::kInput);
    EXPECT_STREQ(f.what(), "the mesh has no numeric point or cell array 'Nope'");
  }
}
