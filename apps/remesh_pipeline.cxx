#include "remesh_pipeline.h"

#include "clean_report.h"
#include "cli.h"
#include "mesh_convert.h"
#include "progress.h"

#include "quality/quality.h"
#include "remesh/remesh.h"

#include "vtkSRClean.h"
#include "vtkSRCurvature.h"
#include "vtkSRPatchBuilder.h"
#include "vtkSRSegmentation.h"
#include "vtkSRStitcher.h"
#include "vtkSRSubdivisionFit.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>

namespace srmesh
{
namespace cli
{
namespace
{
// Fan triangles (= sides) of every patch, from the patch builder's SegmentId cell array.
std::vector<int> sides_per_patch(vtkPolyData* patches)
{
  std::vector<int> sides;
  vtkDataArray* seg = patches->GetCellData()->GetArray("SegmentId");
  if (!seg)
  {
    throw processing_error("the patch layout has no SegmentId cell array");
  }
  const vtkIdType first_poly = patches->GetNumberOfVerts() + patches->GetNumberOfLines();
  for (vtkIdType c = 0; c < patches->GetNumberOfPolys(); ++c)
  {
    const int s = static_cast<int>(seg->GetTuple1(first_poly + c));
    if (s >= 0)
    {
      if (s >= static_cast<int>(sides.size()))
      {
        sides.resize(s + 1, 0);
      }
      ++sides[s];
    }
  }
  return sides;
}

using clock = std::chrono::steady_clock;
double since(clock::time_point t)
{
  return std::chrono::duration<double>(clock::now() - t).count();
}

void timed_run(vtkAlgorithm* a, const char* label, bool bars, double& seconds,
  ExitCode code = kProcessing)
{
  const auto t = clock::now();
  ProgressBar bar(a, label, bars);
  run(a, code);
  seconds += since(t);
}

} // namespace

// The stitcher can leave a few triangles of zero area (2A <= 1e-12 diag^2, the definition of
// `srmesh stats`): a vertex lying exactly on the opposite edge, mostly along the boundary of
// holes (the elephant). They are repaired without changing the surface: an interior one by
// flipping its longest edge (the other corner lies on it), a boundary one by removing it (its
// corner becomes a boundary vertex; only if that keeps the vertex a single fan), a flat ear
// by removing it with its tip (renumbering the points). Cell data
// follow the faces (a flipped pair keeps the data of the two faces it replaces).
vtkSmartPointer<vtkPolyData> repair_zero_area(vtkPolyData* in, int& flipped, int& removed)
{
  flipped = removed = 0;
  using Tri = std::array<vtkIdType, 3>;
  std::vector<Tri> faces;
  std::vector<vtkIdType> cell_of;
  {
    auto it = vtk::TakeSmartPointer(in->GetPolys()->NewIterator());
    vtkIdType cell = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n != 3 || in->GetNumberOfVerts() + in->GetNumberOfLines() + in->GetNumberOfStrips() > 0)
      {
        return in; // only plain triangle meshes are repaired; the output check reports the rest
      }
      faces.push_back({ ids[0], ids[1], ids[2] });
      cell_of.push_back(cell);
    }
  }
  const auto P = [&](vtkIdType i) {
    double p[3];
    in->GetPoint(i, p);
    return Vec3(p[0], p[1], p[2]);
  };
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (const Tri& t : faces)
  {
    for (vtkIdType v : t)
    {
      const Vec3 p = P(v);
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
  }
  const double diag2 = (hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]);
  const auto zero = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
    return (P(b) - P(a)).cross(P(c) - P(a)).norm() <= 1e-12 * diag2;
  };
  // Usually there is none: then the edge maps below are not built.
  bool any = false;
  for (const Tri& t : faces)
  {
    if (zero(t[0], t[1], t[2]))
    {
      any = true;
      break;
    }
  }
  if (!any)
  {
    return in;
  }
  std::vector<char> alive(faces.size(), 1);
  std::set<vtkIdType> dropped; // ear tips removed with their face
  bool changed = true;
  for (int round = 0; round < 20 && changed; ++round)
  {
    changed = false;
    std::map<std::pair<vtkIdType, vtkIdType>, int> edge; // directed edge -> face
    std::map<vtkIdType, int> uses;                         // point -> faces using it
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (alive[f])
      {
        for (int k = 0; k < 3; ++k)
        {
          edge[{ faces[f][k], faces[f][(k + 1) % 3] }] = static_cast<int>(f);
          ++uses[faces[f][k]];
        }
      }
    }
    std::set<vtkIdType> boundary;
    for (const auto& e : edge)
    {
      if (!edge.count({ e.first.second, e.first.first }))
      {
        boundary.insert(e.first.first);
        boundary.insert(e.first.second);
      }
    }
    const auto has_edge = [&](vtkIdType a, vtkIdType b) {
      return edge.count({ a, b }) || edge.count({ b, a });
    };
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (!alive[f] || !zero(faces[f][0], faces[f][1], faces[f][2]))
      {
        continue;
      }
      int k = 0;
      double longest = -1;
      for (int j = 0; j < 3; ++j)
      {
        const double l = (P(faces[f][(j + 1) % 3]) - P(faces[f][j])).squaredNorm();
        if (l > longest)
        {
          longest = l;
          k = j;
        }
      }
      const vtkIdType a = faces[f][k], b = faces[f][(k + 1) % 3], v = faces[f][(k + 2) % 3];
      const auto opp = edge.find({ b, a });
      if (opp == edge.end())
      {
        if (!boundary.count(v) && edge.count({ v, b }) && edge.count({ a, v }))
        {
          alive[f] = 0;
          ++removed;
          changed = true;
          break; // the edge map is stale: next round
        }
        // A flat ear: an end of the boundary edge has no other face (a spike of the boundary
        // folded back over the apex, dragon_vrip_res3). Dropping the face and its tip keeps the
        // Euler characteristic and the boundary loops, if the other two corners stay used.
        const vtkIdType tip = uses[a] == 1 ? a : (uses[b] == 1 ? b : -1);
        const int single = (uses[a] == 1) + (uses[b] == 1) + (uses[v] == 1);
        if (tip >= 0 && single == 1)
        {
          alive[f] = 0;
          dropped.insert(tip);
          ++removed;
          changed = true;
          break;
        }
        continue;
      }
      const int g = opp->second;
      vtkIdType w = -1;
      for (vtkIdType x : faces[g])
      {
        w = (x != a && x != b) ? x : w;
      }
      if (w < 0 || w == v || has_edge(v, w) || zero(a, w, v) || zero(w, b, v))
      {
        continue;
      }
      faces[f] = { a, w, v };
      faces[g] = { w, b, v };
      ++flipped;
      changed = true;
      break;
    }
  }
  if (flipped + removed == 0)
  {
    return in;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (dropped.empty())
  {
    out->SetPoints(in->GetPoints());
    out->GetPointData()->ShallowCopy(in->GetPointData());
  }
  else
  {
    // Renumber the points without the dropped tips (no unused vertex in the output).
    std::vector<vtkIdType> map(in->GetNumberOfPoints(), -1);
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataType(in->GetPoints()->GetDataType());
    out->GetPointData()->CopyAllocate(in->GetPointData(), in->GetNumberOfPoints());
    for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
    {
      if (!dropped.count(i))
      {
        map[i] = points->InsertNextPoint(in->GetPoint(i));
        out->GetPointData()->CopyData(in->GetPointData(), i, map[i]);
      }
    }
    out->SetPoints(points);
    for (Tri& t : faces)
    {
      for (vtkIdType& x : t)
      {
        x = map[x];
      }
    }
  }
  out->GetFieldData()->ShallowCopy(in->GetFieldData());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  out->GetCellData()->CopyAllocate(in->GetCellData(), static_cast<vtkIdType>(faces.size()));
  vtkIdType next = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (alive[f])
    {
      polys->InsertNextCell(3, faces[f].data());
      out->GetCellData()->CopyData(in->GetCellData(), cell_of[f], next++);
    }
  }
  out->SetPolys(polys);
  return out;
}

namespace
{
// Segmentation and patch layout with `sites` sites (capped at `used`), and, when target > 0,
// up to two corrections of the site count towards the target from the layout's predicted
// vertex count (exact: V' = V + E per Loop level); a run within 4% stops. The segmentation may
// add sites (disk invariant), so the count is not proportional: when the last correction is
// not the closest, the closest site count runs again. Returns the site count of the layout
// the pipeline now holds.
int segment_to_target(RemeshPipeline& p, const RemeshSettings& s, int sites, long target, long used)
{
  int best_sites = -1, last = -1;
  double best_err = 0.0;
  for (int round = 0; round < (target > 0 ? 3 : 1); ++round)
  {
    sites = static_cast<int>(std::max(1L, std::min<long>(sites, used)));
    p.segmentation->SetNumberOfSites(sites);
    p.segmentation->Modified(); // other settings (pins) may have changed since the last run
    timed_run(p.segmentation, "segmentation", s.progress_bars, p.stage_seconds[2]);
    timed_run(p.patches, "patches", s.progress_bars, p.stage_seconds[3]);
    last = sites;
    if (target <= 0)
    {
      return sites;
    }
    const long predicted = s.paper_strips
      ? predicted_unshared_vertices(sides_per_patch(p.patches->GetOutput()), s.levels)
      : predicted_refined_vertices(to_trimesh(p.patches->GetOutput()), s.levels);
    const double ratio = double(target) / double(std::max(1L, predicted));
    // Falling short of the target costs more than overshooting it: too few segments on a
    // shape with thin parts cut them off (dino at 10%: 4 sites and 23% Hausdorff).
    const double err = std::abs(std::log(ratio)) * (ratio > 1.0 ? 1.5 : 1.0);
    if (best_sites < 0 || err < best_err)
    {
      best_sites = sites;
      best_err = err;
    }
    const int next = static_cast<int>(std::lround(sites * ratio));
    if (std::abs(ratio - 1.0) <= 0.04 || next == sites || next < 1)
    {
      break;
    }
    sites = next;
  }
  if (best_sites != last)
  {
    p.segmentation->SetNumberOfSites(best_sites);
    timed_run(p.segmentation, "segmentation", s.progress_bars, p.stage_seconds[2]);
    timed_run(p.patches, "patches", s.progress_bars, p.stage_seconds[3]);
  }
  return best_sites;
}

// The stages after the curvature with `sites` sites (corrected towards `target` when > 0),
// the zero-area repair (reported on stderr when `report`) and the check of the result.
// Returns the number of sites used.
int run_after_curvature(RemeshPipeline& p, const RemeshSettings& s, int sites, long target,
  bool report = false)
{
  sites = segment_to_target(p, s, sites, target, p.clean->GetOutput()->GetNumberOfPoints());
  timed_run(p.fit, "fitting", s.progress_bars, p.stage_seconds[4]);
  timed_run(p.stitcher, "stitching", s.progress_bars, p.stage_seconds[5]);
  int flipped = 0, removed = 0;
  p.final_mesh = repair_zero_area(p.stitcher->GetOutput(), flipped, removed);
  if ((flipped || removed) && report)
  {
    std::cerr << "remesh: repaired " << flipped + removed << " zero-area triangles (" << flipped
              << " edge flips, " << removed << " boundary caps removed)\n";
  }
  check_output_mesh(p.final_mesh, "the remeshed surface");
  return sites;
}

// Thin tips and fingers that fall inside one large segment are cut off by its patch (the fitted
// surface of a few control points cannot reach them, and snapping one vertex there would make
// a needle). Pinning a site at each such tip puts a patch centre on it. Up to two rounds: the
// input vertices still missed by more than the threshold are thinned (no two closer than two
// output edges), pinned (with the earlier pins), and the stages after the curvature run again
// with the site count corrected towards the target. A round is kept when it lowers the
// two-sided Hausdorff distance by a tenth, costs at most 0.01 of Qavg, and its vertex count is
// within 10% of the target (or no farther from it than the first pass); otherwise the best
// result's settings run again so every stage's output belongs to the kept result.
// Segments of the segmentation the pipeline holds (the sites asked for plus those the disk
// invariant added).
int segments_made(const RemeshPipeline& p)
{
  vtkDataArray* site_ids = p.segmentation->GetOutput()->GetFieldData()->GetArray("SiteVertexId");
  return site_ids ? static_cast<int>(site_ids->GetNumberOfTuples()) : p.sites;
}

void pin_missed_tips(RemeshPipeline& p, const RemeshSettings& s, long target)
{
  const TriMesh input = to_trimesh(p.clean->GetOutput());
  const double diag = bounding_box_diagonal(input.points);
  std::vector<int> pins, best_pins;
  int best_sites = p.sites;
  double best = -1.0, best_qavg = 0.0;
  vtkSmartPointer<vtkPolyData> kept;
  // A pinned pass is tried when the first result's two-sided Hausdorff distance is above 1.2%
  // of the diagonal, and kept when it lowers that distance by a tenth or more while the mean
  // triangle quality drops by at most 0.01, or 0.03 when the distance was over 1.5% (pins pull
  // patch centres off their centroids).
  constexpr double kPinWorthwhile = 0.012;
  bool last_is_best = true;
  // Vertex-count tolerance of a pinned result: 10% of the target, or the first pass's own
  // deviation when the target was out of reach (thin parts need more segments than asked).
  const double tolerance = target <= 0 ? 0.0 : std::max(0.10 * double(target),
    1.02 * std::abs(double(p.final_mesh->GetNumberOfPoints()) - double(target)));
  // Results are compared by the two-sided Hausdorff distance (a pinned layout can reach a tip
  // and still cut a concave crease elsewhere), on a moderate sample of both surfaces.
  auto hausdorff = [&](const TriMesh& mesh)
  {
    DistanceOptions o;
    o.samples = static_cast<int>(std::clamp<std::size_t>(
      2 * std::max(mesh.faces.size(), input.faces.size()), 20000, 200000));
    o.threads = 2;
    return compute_distance(mesh, input, o).hausdorff / diag;
  };
  const int segments = segments_made(p);
  for (int round = 0; round < 2; ++round)
  {
    const TriMesh current = to_trimesh(p.final_mesh);
    double edge = 0.0;
    for (const Face& f : current.faces)
    {
      edge += (current.points[f[0]] - current.points[f[1]]).norm();
    }
    edge /= std::max<std::size_t>(1, current.faces.size());
    const MissedPoints missed = missed_points(input, current, s.pin_threshold * diag, 2.0 * edge,
      std::max(4, segments / 10 - static_cast<int>(pins.size())));
    if (round == 0)
    {
      p.missed_before = missed.max_distance / diag;
      if (!missed.vertices.empty())
      {
        best = hausdorff(current);
        best_qavg = compute_quality(current).q_avg;
      }
      if (best <= kPinWorthwhile)
      {
        break;
      }
    }
    std::vector<int> next = pins;
    for (const int v : missed.vertices)
    {
      bool clear = true;
      for (const int w : pins)
      {
        clear = clear && (input.points[v] - input.points[w]).norm() >= 2.0 * edge;
      }
      if (clear)
      {
        next.push_back(v);
      }
    }
    if (next.size() == pins.size())
    {
      break;
    }
    pins = next;
    auto ids = vtkSmartPointer<vtkIdList>::New();
    for (const int v : pins)
    {
      ids->InsertNextId(v);
    }
    p.segmentation->SetPinnedSites(ids);
    if (last_is_best)
    {
      // A copy: the stitcher refills the same output object when it runs again.
      kept = vtkSmartPointer<vtkPolyData>::New();
      kept->DeepCopy(p.final_mesh);
    }
    last_is_best = false;
    try
    {
      const int sites = run_after_curvature(p, s, p.sites, target);
      const long n = p.final_mesh->GetNumberOfPoints();
      const TriMesh result = to_trimesh(p.final_mesh);
      const double after = hausdorff(result);
      const double qavg = compute_quality(result).q_avg;
      // Far off (over 1.5%: a limb cut off) a little more quality may go.
      const double qavg_cost = best > 0.015 ? 0.03 : 0.01;
      if (after < 0.9 * best && qavg >= best_qavg - qavg_cost &&
        (target <= 0 || std::abs(double(n) - double(target)) <= tolerance))
      {
        best = after;
        best_qavg = qavg;
        best_pins = pins;
        best_sites = sites;
        last_is_best = true;
      }
      else
      {
        break; // more pins on top of a pass that did not help will not either
      }
    }
    catch (const Failure&)
    {
      break;
    }
  }
  if (!last_is_best && !s.keep_stages)
  {
    p.final_mesh = kept;
  }
  else if (!last_is_best)
  {
    auto ids = vtkSmartPointer<vtkIdList>::New();
    for (const int v : best_pins)
    {
      ids->InsertNextId(v);
    }
    p.segmentation->SetPinnedSites(ids);
    run_after_curvature(p, s, best_sites, 0);
  }
  p.sites = best_sites;
  p.pinned = static_cast<int>(best_pins.size());
  if (s.report && !pins.empty())
  {
    std::cerr << "remesh: the first result missed the input by up to " << 100.0 * p.missed_before
              << "% of the diagonal; "
              << (p.pinned ? std::to_string(p.pinned) + " sites pinned at missed tips (Hausdorff " +
                    std::to_string(100.0 * best) + "%)"
                           : std::string("pinning sites at missed tips did not help"))
              << "\n";
  }
}
} // namespace

vtkPolyData* RemeshPipeline::result() const
{
  return final_mesh ? final_mesh.Get() : stitcher->GetOutput();
}

RemeshPipeline run_remesh(vtkPolyData* input, const RemeshSettings& s)
{
  RemeshPipeline p;
  const auto t_start = clock::now();
  p.clean = vtkSmartPointer<vtkSRClean>::New();
  p.clean->SetInputData(input);
  // Nothing usable left after cleaning is an input error.
  timed_run(p.clean, "clean", false, p.stage_seconds[0], kInput);
  if (s.report)
  {
    print_clean_report(p.clean, std::cerr);
  }
  const long used = p.clean->GetOutput()->GetNumberOfPoints();
  const bool has_sites = s.sites > 0;
  const long target = s.target_vertices > 0 ? s.target_vertices : std::max(4L, std::lround(0.3 * used));
  if (s.target_vertices > 0 && target > 4L * used * (1L << (2 * s.levels)))
  {
    throw usage_error("--target-vertices " + std::to_string(target) + " is far above what " +
      std::to_string(s.levels) + " level(s) can give from " + std::to_string(used) +
      " input vertices");
  }
  // Memory guard, before anything is allocated: about 3 * 4^L output vertices per site (sites
  // are capped at the input's vertex count), twice as many triangles. The fit stage refuses more
  // than 20 million triangles (FitOptions::max_triangles), but only after the segmentation ran;
  // here the limit is 10 million triangles (about 5 million vertices, a few GB), checked before
  // anything is allocated.
  const double expected = has_sites
    ? 3.0 * std::pow(4.0, s.levels) * double(std::min<long>(s.sites, used))
    : double(target);
  if (2.0 * expected > 1e7)
  {
    throw usage_error("the output would have about " +
      std::to_string(static_cast<long long>(expected)) + " vertices and " +
      std::to_string(static_cast<long long>(2 * expected)) +
      " triangles (over the limit of 10 million triangles, several GB): lower --levels, "
      "--sites or --target-vertices");
  }

  p.curvature = vtkSmartPointer<vtkSRCurvature>::New();
  p.curvature->SetInputConnection(p.clean->GetOutputPort());
  p.segmentation = vtkSmartPointer<vtkSRSegmentation>::New();
  p.segmentation->SetInputConnection(p.curvature->GetOutputPort());
  p.segmentation->SetLloydIterations(s.lloyd_iterations);
  p.segmentation->SetSeed(s.seed);
  if (s.density_floor >= 0)
  {
    p.segmentation->SetDensityFloor(s.density_floor);
  }
  if (s.density_exponent > 0)
  {
    p.segmentation->SetDensityExponent(s.density_exponent);
  }
  if (s.density_clamp > 0)
  {
    p.segmentation->SetDensityClamp(s.density_clamp);
  }
  p.patches = vtkSmartPointer<vtkSRPatchBuilder>::New();
  p.patches->SetInputConnection(p.segmentation->GetOutputPort());
  p.fit = vtkSmartPointer<vtkSRSubdivisionFit>::New();
  p.fit->SetInputConnection(0, p.patches->GetOutputPort());
  p.fit->SetInputConnection(1, p.segmentation->GetOutputPort());
  p.fit->SetLevels(s.levels);
  p.stitcher = vtkSmartPointer<vtkSRStitcher>::New();
  p.stitcher->SetInputConnection(0, p.fit->GetOutputPort());
  p.stitcher->SetInputConnection(1, p.patches->GetOutputPort());
  p.stitcher->SetInputConnection(2, p.segmentation->GetOutputPort());
  p.stitcher->SetStitchMode(s.paper_strips ? vtkSRStitcher::PAPER_STRIPS : vtkSRStitcher::MERGE_MID_CURVE);
  p.stitcher->SetRelaxationIterations(s.relax_iterations);
  p.stitcher->SetSnapThreshold(s.snap_threshold);
  p.stitcher->SetRepairBadTriangles(s.repair);
  // Creases the stitcher reproduces are not curvature for the segmentation to adapt to.
  p.segmentation->SetCreaseAngle(s.features ? s.feature_angle : 0.0);
  p.stitcher->SetPreserveFeatures(s.features);
  p.stitcher->SetFeatureAngle(s.feature_angle);

  timed_run(p.curvature, "curvature", s.progress_bars, p.stage_seconds[1]);
  // Sites: exactly `sites`, or calibrated to the target: segment with the first guess,
  // predict the output size from the patch layout (exact: V' = V + E per Loop level), correct
  // once. A segmentation the patch builder cannot turn into a valid layout is drawn again from
  // the next seed (at most three times), with a warning.
  // A segmentation that fails later (no valid patch layout, a fit or stitch failure, or an
  // output that is not a valid mesh) is drawn again from the next seed, at most three times,
  // with a warning; then the last error is reported.
  int retries = 0;
  for (;;)
  {
  try
  {
  p.sites = run_after_curvature(p, s,
    has_sites ? static_cast<int>(s.sites) : initial_sites_for_target(target, s.levels),
    has_sites ? 0 : target, s.report);
  break;
  }
  catch (const Failure& f)
  {
    if (f.code != kProcessing || ++retries > 3)
    {
      throw;
    }
    if (s.report)
    {
      std::cerr << "remesh: warning: " << f.what() << "; segmenting again with seed "
                << s.seed + retries << "\n";
    }
    p.segmentation->SetSeed(s.seed + retries);
    p.final_mesh = nullptr;
  }
  }
  if (s.pin_threshold > 0 && !s.paper_strips)
  {
    pin_missed_tips(p, s, has_sites ? 0 : target);
  }
  p.target = has_sites ? 0 : target;
  p.segments = segments_made(p);
  const long made = p.final_mesh->GetNumberOfPoints();
  if (s.report && p.target > 0 && std::abs(double(made - target)) > 0.15 * double(target))
  {
    // Every segment must be a disk meeting two neighbours: components, handles, holes and thin
    // parts set a floor on the segment count, and so on the vertex count.
    std::cerr << "remesh: warning: " << made << " vertices, " << std::lround(100.0 * (made - target) / target)
              << "% off the target " << target << ": " << p.segments
              << " segments were needed to make every segment a disk meeting two neighbours "
                 "(components, handles, holes and thin parts set a floor)\n";
  }
  p.seconds = since(t_start);
  return p;
}

void write_stages(const RemeshPipeline& p, const std::string& dir)
{
  if (::mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
  {
    throw processing_error("cannot create '" + dir + "': " + std::strerror(errno));
  }
  write_mesh(p.clean->GetOutput(), dir + "/clean.vtp");
  write_mesh(p.curvature->GetOutput(), dir + "/curvature.vtp");
  write_mesh(p.segmentation->GetOutput(), dir + "/segments.vtp");
  write_mesh(p.patches->GetOutput(), dir + "/patches.vtp");
  write_mesh(p.fit->GetOutput(), dir + "/submeshes.vtp");
  write_mesh(p.result(), dir + "/remeshed.vtp");
}

} // namespace cli
} // namespace srmesh
