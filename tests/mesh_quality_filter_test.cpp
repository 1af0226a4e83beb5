// vtkSRMeshQuality: cell arrays, statistics getters and field data, the optional reference
// port, triangulation of polygons, and the error path.
#include "quality/quality.h"
#include "test_meshes.h"
#include "vtkSRMeshQuality.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTestErrorObserver.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
vtkSmartPointer<vtkSphereSource> sphere()
{
  auto s = vtkSmartPointer<vtkSphereSource>::New();
  s->SetRadius(1.0);
  s->SetThetaResolution(32);
  s->SetPhiResolution(16);
  return s;
}

double field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}
} // namespace

TEST(MeshQualityFilter, ArraysAndStatisticsOnASphere)
{
  auto s = sphere();
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->SetInputConnection(s->GetOutputPort());
  f->Update();
  vtkPolyData* out = f->GetOutput();
  const vtkIdType n = out->GetNumberOfCells();
  ASSERT_EQ(n, 2 * 32 * 13 + 2 * 32); // 14 rings of 32 (phi resolution 16 counts the poles)
  vtkDataArray* q = out->GetCellData()->GetArray("Quality");
  vtkDataArray* a = out->GetCellData()->GetArray("MinAngle");
  ASSERT_NE(q, nullptr);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(q->GetNumberOfTuples(), n);
  EXPECT_EQ(a->GetNumberOfTuples(), n);
  EXPECT_EQ(out->GetCellData()->GetScalars(), q);
  double qmin = 1, qsum = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    qmin = std::min(qmin, q->GetTuple1(i));
    qsum += q->GetTuple1(i);
    EXPECT_GT(q->GetTuple1(i), 0.0);
    EXPECT_LE(q->GetTuple1(i), 1.0 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(f->GetQmin(), qmin);
  EXPECT_NEAR(f->GetQavg(), qsum / n, 1e-12);
  EXPECT_EQ(f->GetNumberOfTriangles(), n);
  EXPECT_EQ(f->GetNumberOfUsedVertices(), 32 * 14 + 2);
  EXPECT_EQ(f->GetEuler(), 2);
  EXPECT_EQ(f->GetBoundaryLoops(), 0);
  EXPECT_EQ(f->GetNonmanifoldEdges(), 0);
  EXPECT_EQ(f->GetDegenerateTriangles(), 0);
  EXPECT_FALSE(f->GetHasDistance());
  // Field data mirrors the getters under the JSON key names.
  EXPECT_DOUBLE_EQ(field(out, "Qmin"), f->GetQmin());
  EXPECT_DOUBLE_EQ(field(out, "Qavg"), f->GetQavg());
  EXPECT_DOUBLE_EQ(field(out, "theta_min"), f->GetThetaMin());
  EXPECT_DOUBLE_EQ(field(out, "theta_min_avg"), f->GetThetaMinAvg());
  EXPECT_DOUBLE_EQ(field(out, "pct_theta_lt_30"), f->GetPctThetaLt30());
  EXPECT_DOUBLE_EQ(field(out, "regular_vertex_pct"), f->GetRegularVertexPct());
  EXPECT_EQ(field(out, "irregular_vertices"), f->GetIrregularVertices());
  EXPECT_EQ(field(out, "euler"), 2);
  EXPECT_EQ(out->GetFieldData()->GetArray("hausdorff_pct_diag"), nullptr);
  EXPECT_EQ(out->GetCellData()->GetArray("Folded"), nullptr);
}

TEST(MeshQualityFilter, ReferencePortGivesTheTranslation)
{
  auto s = sphere();
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->Translate(0.0, 0.0, 0.02); // along the axis through the poles, which are vertices
  auto moved = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  moved->SetTransform(t);
  moved->SetInputConnection(s->GetOutputPort());
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->SetInputConnection(moved->GetOutputPort());
  f->SetReferenceConnection(s->GetOutputPort());
  f->Update();
  ASSERT_TRUE(f->GetHasDistance());
  const double diag = f->GetReferenceDiagonal();
  EXPECT_NEAR(diag, 2.0 * std::sqrt(3.0), 0.05); // sphere source bounds are almost the cube
  EXPECT_NEAR(f->GetHausdorff(), 0.02, 1e-6);    // float points
  EXPECT_NEAR(f->GetHausdorffPctDiag(), 100 * f->GetHausdorff() / diag, 1e-9);
  EXPECT_GT(f->GetRms(), 0.0);
  EXPECT_LT(f->GetRms(), 0.02);
  EXPECT_DOUBLE_EQ(field(f->GetOutput(), "hausdorff_pct_diag"), f->GetHausdorffPctDiag());
  EXPECT_DOUBLE_EQ(field(f->GetOutput(), "rms_pct_diag"), f->GetRmsPctDiag());
  // A translate by a small fraction of the radius folds nothing; Folded is one 0/1 per cell.
  EXPECT_EQ(f->GetFoldedTriangles(), 0);
  EXPECT_EQ(f->GetFoldedTrianglesPct(), 0.0);
  EXPECT_EQ(field(f->GetOutput(), "folded_triangles"), 0);
  vtkDataArray* folded = f->GetOutput()->GetCellData()->GetArray("Folded");
  ASSERT_NE(folded, nullptr);
  EXPECT_EQ(folded->GetNumberOfTuples(), f->GetOutput()->GetNumberOfCells());
  EXPECT_EQ(folded->GetRange()[1], 0.0);

  // Against itself: zero.
  f->SetInputConnection(s->GetOutputPort());
  f->Update();
  EXPECT_LT(f->GetHausdorff(), 1e-12);
}

TEST(MeshQualityFilter, TurnedOverPlaneIsFolded)
{
  // A 4 x 4 plane (32 triangles) against its mirror image through z = 0 with the normals not
  // flipped back: the reflection turns every triangle over.
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  plane->SetResolution(4, 4);
  auto mirror = vtkSmartPointer<vtkTransform>::New();
  mirror->Scale(-1.0, 1.0, 1.0);
  auto mirrored = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  mirrored->SetTransform(mirror);
  mirrored->SetInputConnection(plane->GetOutputPort());
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->SetInputConnection(mirrored->GetOutputPort());
  f->SetReferenceConnection(plane->GetOutputPort());
  f->Update();
  EXPECT_EQ(f->GetNumberOfTriangles(), 32);
  EXPECT_EQ(f->GetFoldedTriangles(), 32);
  EXPECT_DOUBLE_EQ(f->GetFoldedTrianglesPct(), 100.0);
  EXPECT_DOUBLE_EQ(field(f->GetOutput(), "folded_triangles_pct"), 100.0);
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("Folded")->GetRange()[0], 1.0);
}

TEST(MeshQualityFilter, QuadsAreTriangulated)
{
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  plane->SetResolution(5, 4); // 20 quads
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->SetInputConnection(plane->GetOutputPort());
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPolys(), 40);
  EXPECT_EQ(f->GetOutput()->GetCellData()->GetArray("Quality")->GetNumberOfTuples(), 40);
  EXPECT_EQ(f->GetNumberOfTriangles(), 40);
  EXPECT_EQ(f->GetBoundaryLoops(), 1);
  EXPECT_EQ(f->GetEuler(), 1);
}

TEST(MeshQualityFilter, EmptyInputReportsAnError)
{
  auto observer = vtkSmartPointer<vtkTest::ErrorObserver>::New();
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->AddObserver(vtkCommand::ErrorEvent, observer);
  f->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  f->Update();
  ASSERT_TRUE(observer->GetError());
  EXPECT_NE(observer->GetErrorMessage().find("the mesh is empty (0 points, 0 triangles)"),
    std::string::npos)
    << observer->GetErrorMessage();
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
}

TEST(MeshQualityFilter, EmptyReferenceReportsAnError)
{
  auto observer = vtkSmartPointer<vtkTest::ErrorObserver>::New();
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->AddObserver(vtkCommand::ErrorEvent, observer);
  f->SetInputConnection(sphere()->GetOutputPort());
  f->SetReferenceData(vtkSmartPointer<vtkPolyData>::New());
  f->Update();
  ASSERT_TRUE(observer->GetError());
  EXPECT_NE(observer->GetErrorMessage().find("reference: the mesh is empty"), std::string::npos)
    << observer->GetErrorMessage();
  EXPECT_FALSE(f->GetHasDistance());
}

// 1e8 samples per surface would be about 5 GB: refused before anything is allocated.
TEST(MeshQualityFilter, TooManySamplesReportAnError)
{
  auto observer = vtkSmartPointer<vtkTest::ErrorObserver>::New();
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  f->AddObserver(vtkCommand::ErrorEvent, observer);
  f->SetInputConnection(sphere()->GetOutputPort());
  f->SetReferenceConnection(sphere()->GetOutputPort());
  f->SetNumberOfSamples(100000000);
  f->Update();
  ASSERT_TRUE(observer->GetError());
  EXPECT_NE(observer->GetErrorMessage().find(
              "the number of distance samples must be in [0, 10000000], got 100000000"),
    std::string::npos)
    << observer->GetErrorMessage();
  EXPECT_FALSE(f->GetHasDistance());
}

TEST(MeshQualityFilter, ProgressAndAbort)
{
  auto f = vtkSmartPointer<vtkSRMeshQuality>::New();
  auto s = sphere();
  s->SetThetaResolution(200);
  s->SetPhiResolution(200);
  f->SetInputConnection(s->GetOutputPort());
  f->SetReferenceConnection(s->GetOutputPort());
  f->SetNumberOfSamples(200000);
  // Count progress events, and abort at the first one past 30%.
  struct State
  {
    int events = 0;
    bool abort = false;
  } state;
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetClientData(&state);
  cb->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    auto* st = static_cast<State*>(client);
    ++st->events;
    if (st->abort && *static_cast<double*>(call) > 0.3)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  f->AddObserver(vtkCommand::ProgressEvent, cb);
  f->Update();
  EXPECT_GT(state.events, 3);
  EXPECT_TRUE(f->GetHasDistance());

  auto observer = vtkSmartPointer<vtkTest::ErrorObserver>::New();
  f->AddObserver(vtkCommand::ErrorEvent, observer);
  state.abort = true;
  f->Modified();
  f->Update();
  ASSERT_TRUE(observer->GetError());
  EXPECT_NE(observer->GetErrorMessage().find("aborted by the user"), std::string::npos);
  EXPECT_FALSE(f->GetHasDistance());
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0); // no partial output
}
