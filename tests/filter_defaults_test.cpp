// Every filter's defaults are the core's option structs (one place for each default).
#include "clean/clean.h"
#include "fit/subdivision_fit.h"
#include "patch/patch_builder.h"
#include "remesh/remesh.h"
#include "segment/segmentation.h"
#include "stitch/stitch.h"

#include "vtkSRClean.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRRemesher.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkNew.h>

#include <gtest/gtest.h>

using namespace srmesh;

TEST(FilterDefaults, CleanIsCleanOptions)
{
  const CleanOptions d;
  vtkNew<vtkSRClean> f;
  EXPECT_EQ(f->GetWeldTolerance(), d.weld_tolerance);
  EXPECT_EQ(f->GetAreaTolerance(), d.area_tolerance);
  EXPECT_EQ(f->GetMinimumComponentFaces(), d.min_component_faces);
  EXPECT_EQ(f->GetOrient(), d.orient);
}

TEST(FilterDefaults, SegmentationIsSegmentationOptions)
{
  const SegmentationOptions d;
  vtkNew<vtkSRSegmentation> f;
  EXPECT_EQ(f->GetLloydIterations(), d.lloyd_iterations);
  EXPECT_EQ(static_cast<std::uint64_t>(f->GetSeed()), d.seed);
  EXPECT_EQ(f->GetDensityMode(), vtkSRSegmentation::DENSITY_ADAPTED);
  EXPECT_EQ(f->GetDensityFloor(), d.density_floor);
  EXPECT_EQ(f->GetDensityExponent(), d.density_exponent);
  EXPECT_EQ(f->GetDensityClamp(), d.density_clamp);
  EXPECT_EQ(f->GetMaxSplitRounds(), d.max_split_rounds);
  EXPECT_EQ(f->GetCreaseAngle(), d.crease_angle);
}

TEST(FilterDefaults, PatchBuilderIsPatchOptions)
{
  const PatchOptions d;
  vtkNew<vtkSRPatchBuilder> f;
  EXPECT_EQ(f->GetTargetCorners(), d.target_corners);
  EXPECT_EQ(f->GetMergeRatio(), d.merge_ratio);
  EXPECT_EQ(f->GetPreferDeficientNeighbors(), d.prefer_deficient_neighbors);
}

TEST(FilterDefaults, SubdivisionFitIsFitOptions)
{
  const FitOptions d;
  vtkNew<vtkSRSubdivisionFit> f;
  EXPECT_EQ(f->GetLevels(), d.levels);
  EXPECT_EQ(f->GetMaxIterations(), d.max_iterations);
  EXPECT_EQ(f->GetTolerance(), d.tolerance);
  EXPECT_EQ(f->GetTangentWeight(), d.tangent_weight);
  EXPECT_EQ(f->GetFairness(), d.fairness);
  EXPECT_EQ(f->GetNumberOfThreads(), d.threads);
}

TEST(FilterDefaults, StitcherIsStitchOptions)
{
  const StitchOptions d;
  vtkNew<vtkSRStitcher> f;
  EXPECT_EQ(f->GetStitchMode(), vtkSRStitcher::MERGE_MID_CURVE);
  EXPECT_EQ(f->GetProjectOntoSurface() != 0, d.project);
  EXPECT_EQ(f->GetRelaxationIterations(), d.relax.iterations);
  EXPECT_EQ(f->GetRelaxationStep(), d.relax.step);
  EXPECT_EQ(f->GetSnapThreshold(), d.snap.threshold);
  EXPECT_EQ(f->GetNormalFitRounds(), d.normal_fit.rounds);
  EXPECT_EQ(f->GetBadRegionRounds(), d.bad_regions.band.iterations);
  EXPECT_EQ(f->GetSnapMinAngle(), d.snap.min_angle);
  EXPECT_EQ(f->GetRepairBadTriangles() != 0, d.flip);
  EXPECT_EQ(f->GetPreserveFeatures() != 0, d.features.enabled);
  EXPECT_EQ(f->GetFeatureAngle(), d.features.angle);
  EXPECT_EQ(f->GetCheckInvariants() != 0, d.check_invariants);
}

TEST(FilterDefaults, RemesherIsRemeshOptions)
{
  const RemeshOptions d;
  vtkNew<vtkSRRemesher> f;
  EXPECT_EQ(f->GetTargetVertices(), d.target_vertices);
  EXPECT_EQ(f->GetNumberOfSites(), d.sites);
  EXPECT_EQ(f->GetLevels(), d.fit.levels);
  EXPECT_EQ(f->GetLloydIterations(), d.segmentation.lloyd_iterations);
  EXPECT_EQ(f->GetRelaxationIterations(), d.stitch.relax.iterations);
  EXPECT_EQ(f->GetSnapThreshold(), d.stitch.snap.threshold);
  EXPECT_EQ(f->GetNormalFitRounds(), d.stitch.normal_fit.rounds);
  EXPECT_EQ(f->GetBadRegionRounds(), d.stitch.bad_regions.band.iterations);
  EXPECT_EQ(f->GetPinThreshold(), d.pin_threshold);
  EXPECT_EQ(f->GetSamplingEdgeRatio(), d.sampling_edge_ratio);
  EXPECT_EQ(f->GetNumberOfThreads(), d.threads);
  EXPECT_EQ(f->GetFeatureAngle(), d.stitch.features.angle);
  EXPECT_EQ(f->GetPreserveFeatures() != 0, d.stitch.features.enabled);
  EXPECT_EQ(f->GetRepairBadTriangles() != 0, d.stitch.flip);
}
