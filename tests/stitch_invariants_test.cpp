// The stitcher over the submeshes of real meshes (the VTK filters chained as the remesher
// chains them) with the invariant check on: every finish pass is checked and the output does
// not change.
#include "cli.h"
#include "test_meshes.h"

#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

using namespace srmesh;

namespace
{
struct Copy
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<vtkIdType>> polys;
};

Copy copy_of(vtkPolyData* m)
{
  Copy c;
  for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    m->GetPoints()->GetPoint(i, p.data());
    c.points.push_back(p);
  }
  auto it = vtk::TakeSmartPointer(m->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    c.polys.emplace_back(ids, ids + n);
  }
  return c;
}
} // namespace

TEST(StitchInvariants, HoldAfterEveryPassOnRealMeshes)
{
  // The site counts the remesher calibrates for these meshes at their default targets.
  const std::pair<const char*, int> meshes[] = { { "fandisk.obj", 162 }, { "kitten.ply", 125 } };
  for (const auto& [name, sites] : meshes)
  {
    SCOPED_TRACE(name);
    auto clean = vtkSmartPointer<vtkSRClean>::New();
    clean->SetInputData(cli::read_mesh(test::data_path(name)));
    auto curvature = vtkSmartPointer<vtkSRCurvature>::New();
    curvature->SetInputConnection(clean->GetOutputPort());
    auto segmentation = vtkSmartPointer<vtkSRSegmentation>::New();
    segmentation->SetInputConnection(curvature->GetOutputPort());
    segmentation->SetNumberOfSites(sites);
    segmentation->SetCreaseAngle(45.0);
    auto patches = vtkSmartPointer<vtkSRPatchBuilder>::New();
    patches->SetInputConnection(segmentation->GetOutputPort());
    auto fit = vtkSmartPointer<vtkSRSubdivisionFit>::New();
    fit->SetInputConnection(0, patches->GetOutputPort());
    fit->SetInputConnection(1, segmentation->GetOutputPort());
    auto stitcher = vtkSmartPointer<vtkSRStitcher>::New();
    stitcher->SetInputConnection(0, fit->GetOutputPort());
    stitcher->SetInputConnection(1, patches->GetOutputPort());
    stitcher->SetInputConnection(2, segmentation->GetOutputPort());
    cli::run(stitcher);
    const Copy before = copy_of(stitcher->GetOutput());
    EXPECT_EQ(stitcher->GetOutput()->GetFieldData()->GetArray("InvariantChecks"), nullptr);

    stitcher->CheckInvariantsOn();
    stitcher->ReportPassesOn();
    cli::run(stitcher);
    vtkPolyData* out = stitcher->GetOutput();
    const Copy after = copy_of(out);
    EXPECT_EQ(after.points, before.points);
    EXPECT_EQ(after.polys, before.polys);
    auto* names =
      vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("StitchPassNames"));
    vtkDataArray* counts = out->GetFieldData()->GetArray("StitchPassCounts");
    vtkDataArray* checks = out->GetFieldData()->GetArray("InvariantChecks");
    ASSERT_NE(names, nullptr);
    ASSERT_NE(counts, nullptr);
    ASSERT_NE(checks, nullptr);
    EXPECT_EQ(counts->GetNumberOfTuples(), names->GetNumberOfValues());
    vtkDataArray* folded = out->GetFieldData()->GetArray("StitchPassFolded");
    ASSERT_NE(folded, nullptr);
    ASSERT_EQ(folded->GetNumberOfTuples(), names->GetNumberOfValues());
    for (vtkIdType i = 0; i < folded->GetNumberOfTuples(); ++i)
    {
      EXPECT_GE(folded->GetTuple1(i), 0.0) << names->GetValue(i); // measured after every pass
      EXPECT_LE(folded->GetTuple1(i), out->GetNumberOfCells());
    }
    EXPECT_GE(names->GetNumberOfValues(), 10);
    // merge_submeshes, project_onto_input and prefer_features are not finish passes.
    EXPECT_EQ(checks->GetTuple1(0), names->GetNumberOfValues() - 3);
    EXPECT_EQ(names->GetValue(0), "merge_submeshes");
    EXPECT_EQ(names->GetValue(1), "project_onto_input");
    EXPECT_EQ(names->GetValue(names->GetNumberOfValues() - 1), "prefer_features");
  }
}
