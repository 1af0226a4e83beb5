#include "remesh/remesh.h"

#include "mesh/refine.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "remesh/output_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>
#include <utility>

#include <sys/resource.h>

namespace srmesh
{

namespace
{
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The process's peak resident memory so far, MB (Linux reports ru_maxrss in kB).
double peak_resident_mb()
{
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? usage.ru_maxrss / 1024.0 : 0.0;
}

// One pass of stages 3-5 (segmentation, patches, fit, stitch, zero-area repair).
struct Pass
{
  int sites = 0; ///< sites requested
  Segmentation segmentation;
  PatchLayout layout;
  std::vector<Submesh> submeshes;
  StitchResult stitch;
  TriMesh mesh;
  std::vector<int> face_segment;
  ZeroAreaRepair zero_area;
  SemiRegularHierarchy hierarchy;
};

// A stage's share of the progress bar: the whole run is mapped onto [0, 1] as clean 0-0.03,
// curvature 0.03-0.06, first pass 0.06-0.7, pinned passes 0.7-1.
struct ProgressSpan
{
  double begin = 0, end = 1;
};

class Remesher
{
public:
  Remesher(const TriMesh& input, const RemeshOptions& options)
    : input_(input)
    , o_(options)
  {
  }

  RemeshResult run();

private:
  void clean_input();
  void check_scale() const;
  void check_settings();
  void compute_curvature_density();
  void sample_surface();
  void first_pass();
  void pin_missed_tips();

  void segment_to_target(Pass& pass, int sites, long target);
  void warn_unreachable(long target, long predicted, int segments);
  void segment(Pass& pass, int sites);
  void fit_and_stitch(Pass& pass);
  Pass run_pass(int sites, long target);

  void note(const std::string& text);
  ProgressCallback stage_progress(const char* stage, double begin, double end) const;
  ProgressCallback pass_progress(const char* stage, double begin, double end) const;
  double hausdorff(const TriMesh& mesh) const;

  const TriMesh& input_;
  const RemeshOptions& o_;
  RemeshResult r_;
  std::vector<double> density_; ///< curvature density per point of the sampled surface
  /// The surface stages 3-5 run on: the cleaned input or its refinement (refined_).
  const TriMesh* surface_ = nullptr;
  TriMesh refined_;
  std::vector<int> pins_;
  /// RemeshOptions::threads, 0 resolved to the hardware threads.
  int threads() const
  {
    return o_.threads > 0 ? o_.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  int seed_ = 1;
  /// The zero-area repair may move a boundary apex off its edge (repair_zero_area): only on
  /// the last seed, since it changes the surface a little where the other repairs do not.
  bool move_boundary_apexes_ = o_.max_seed_retries == 0;
  bool reach_warned_ = false;
  long target_ = 0; ///< 0 with exact sites
  double diag_ = 0;
  Pass kept_;
  ProgressSpan pass_span_{ 0.06, 0.7 };
  mutable double progress_high_ = 0;
};

void Remesher::note(const std::string& text)
{
  r_.notes.push_back(text);
  if (o_.log)
  {
    o_.log(text);
  }
}

ProgressCallback Remesher::stage_progress(const char* stage, double begin, double end) const
{
  if (!o_.progress)
  {
    return {};
  }
  const RemeshProgress& p = o_.progress;
  double* high = &progress_high_;
  const std::string name = stage;
  // Calibration rounds, retries and pinned passes revisit a span: the bar never goes back.
  return [&p, high, name, begin, end](double f) {
    *high = std::max(*high, begin + (end - begin) * f);
    return p(name, *high);
  };
}

// Stage progress inside the current pass span: segmentation and patches take the first half,
// fit and stitch the second.
ProgressCallback Remesher::pass_progress(const char* stage, double begin, double end) const
{
  const double b = pass_span_.begin + (pass_span_.end - pass_span_.begin) * begin;
  const double e = pass_span_.begin + (pass_span_.end - pass_span_.begin) * end;
  return stage_progress(stage, b, e);
}

namespace
{
constexpr std::size_t kMaxComponents = 1000;
}

void Remesher::clean_input()
{
  const auto t = Clock::now();
  CleanOptions co = o_.clean;
  co.progress = stage_progress("clean", 0.0, 0.03);
  r_.clean = clean_mesh(input_, co);
  r_.seconds.clean += since(t);
  r_.peak_mb.clean = peak_resident_mb();
  if (o_.cleaned)
  {
    o_.cleaned(r_.clean);
  }
  // Bounded work: the segmentation, patches, fit and stitching each cost more than linearly
  // in the number of components (measured on tiny closed icosahedra: 500 in 8 s, 1000 in 13 s,
  // 5000 over 100 s; 100000 would take hours), so more are refused up front.
  const std::size_t components = r_.clean.component_sizes.size();
  if (components > kMaxComponents)
  {
    throw InvalidInput("the cleaned mesh has " + std::to_string(components) +
      " components: at most " + std::to_string(kMaxComponents) +
      " are remeshed (drop small ones first: srmesh clean --min-component-faces N)");
  }
  diag_ = bounding_box_diagonal(r_.clean.mesh.points);
  check_scale();
}

// The output check refuses triangles of zero area at the scale of the bounding box
// (zero_area_triangles). When most of the cleaned input's triangles are that small already, the
// box is set by a few stray vertices far from the rest, and no remeshing can give a valid
// output: said at once, with the vertex farthest from the median point.
void Remesher::check_scale() const
{
  const TriMesh& m = r_.clean.mesh;
  const long zero = zero_area_triangles(m);
  if (m.faces.empty() || 2 * static_cast<std::size_t>(zero) <= m.faces.size())
  {
    return;
  }
  Vec3 median;
  for (int k = 0; k < 3; ++k)
  {
    std::vector<double> c(m.points.size());
    for (std::size_t v = 0; v < m.points.size(); ++v)
    {
      c[v] = m.points[v][k];
    }
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    median[k] = c[c.size() / 2];
  }
  std::size_t far = 0;
  for (std::size_t v = 1; v < m.points.size(); ++v)
  {
    if ((m.points[v] - median).norm() > (m.points[far] - median).norm())
    {
      far = v;
    }
  }
  std::ostringstream msg;
  msg << zero << " of the " << m.faces.size() << " triangles of the cleaned input have zero area "
      << "at the scale of its bounding box (diagonal " << diag_ << "), so no remeshed surface "
      << "would be valid: a few vertices lie far from the rest (the farthest from the median "
      << "point: (" << m.points[far].x() << ", " << m.points[far].y() << ", " << m.points[far].z()
      << ")); remove them first";
  throw InvalidInput(msg.str());
}

void Remesher::check_settings()
{
  const long used = r_.clean.mesh.num_vertices();
  const int levels = o_.fit.levels;
  const bool exact = o_.sites > 0;
  target_ = o_.target_vertices > 0 ? o_.target_vertices
                                   : std::max(4L, std::lround(o_.default_target_fraction * used));
  if (!exact && o_.target_vertices > 0 && target_ > 4L * used * (1L << (2 * levels)))
  {
    throw InvalidParameter("the vertex target " + std::to_string(target_) + " is far above what " +
      std::to_string(levels) + " level(s) can give from " + std::to_string(used) +
      " input vertices");
  }
  // About 3 * 4^L output vertices per site (sites are capped at the input's vertex count),
  // twice as many triangles; checked before anything large is allocated.
  const double expected = exact
    ? 3.0 * std::pow(4.0, levels) * double(std::min<long>(o_.sites, used))
    : double(target_);
  if (2.0 * expected > o_.max_output_triangles)
  {
    throw InvalidParameter("the output would have about " +
      std::to_string(static_cast<long long>(expected)) + " vertices and " +
      std::to_string(static_cast<long long>(2 * expected)) + " triangles (over the limit of " +
      std::to_string(static_cast<long long>(o_.max_output_triangles)) +
      " triangles, several GB): lower the levels, the sites or the vertex target");
  }
  if (exact)
  {
    target_ = 0;
  }
  if (o_.connectivity == Connectivity::SemiRegular && o_.stitch.mode == StitchMode::PaperStrips)
  {
    throw InvalidParameter("semi-regular connectivity needs the merged stitching, not the "
      "paper's strips");
  }
  if (o_.threads < 0 || o_.threads > 1024)
  {
    throw InvalidParameter("threads must be in [0, 1024], got " + std::to_string(o_.threads));
  }
}

void Remesher::compute_curvature_density()
{
  const auto t = Clock::now();
  CurvatureOptions co = o_.curvature;
  co.progress = stage_progress("curvature", 0.03, 0.06);
  CurvatureResult c = compute_curvature(r_.clean.mesh, co);
  density_ = c.density;
  if (o_.keep_stages)
  {
    r_.stages.curvature = std::move(c);
  }
  r_.seconds.curvature += since(t);
  r_.peak_mb.curvature = peak_resident_mb();
}

// The longest edge stages 3-5 may see: sampling_edge_ratio times the edge of equilateral
// triangles covering the input's area with the target's vertex count (two triangles a vertex).
// Skipped with exact sites and paper strips (the paper's method as it is).
void Remesher::sample_surface()
{
  surface_ = &r_.clean.mesh;
  r_.sampled_points = surface_->num_vertices();
  if (target_ <= 0 || o_.sampling_edge_ratio <= 0 || o_.stitch.mode == StitchMode::PaperStrips)
  {
    return;
  }
  const auto t = Clock::now();
  double area = 0.0;
  const TriMesh& m = r_.clean.mesh;
  for (const Face& f : m.faces)
  {
    area += 0.5 * (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).norm();
  }
  RefineOptions ro;
  ro.max_edge = o_.sampling_edge_ratio * std::sqrt(2.0 * area / (std::sqrt(3.0) * target_));
  // About 7 samples per output vertex are wanted at the default ratio; the budget bounds
  // sliver inputs, whose curved slivers cannot be flipped away.
  ro.max_points = m.num_vertices() + 40L * target_;
  if (!(ro.max_edge > 0.0))
  {
    return;
  }
  RefinedMesh refined = refine_without_moving(r_.clean.mesh, ro);
  if (refined.splits == 0)
  {
    return;
  }
  density_ = interpolate_to_refined(refined, density_);
  refined_ = std::move(refined.mesh);
  surface_ = &refined_;
  r_.sampled_points = refined_.num_vertices();
  r_.seconds.sampling += since(t);
  r_.peak_mb.sampling = peak_resident_mb();
}

void Remesher::segment(Pass& pass, int sites)
{
  SegmentationOptions so = o_.segmentation;
  so.sites = sites;
  so.seed = static_cast<std::uint64_t>(seed_);
  so.pinned_sites = pins_;
  so.curvature_density = density_;
  so.crease_angle = o_.stitch.features.enabled ? o_.stitch.features.angle : 0.0;
  so.progress = pass_progress("segmentation", 0.0, 0.4);
  auto t = Clock::now();
  pass.segmentation = segment_mesh(*surface_, so);
  r_.seconds.segmentation += since(t);
  r_.peak_mb.segmentation = peak_resident_mb();
  ++r_.segmentations;

  PatchOptions po = o_.patches;
  po.progress = pass_progress("patches", 0.4, 0.5);
  t = Clock::now();
  pass.layout = build_patches(*surface_, pass.segmentation, po);
  r_.seconds.patches += since(t);
  r_.peak_mb.patches = peak_resident_mb();
  pass.sites = sites;
}

// Segmentation and patch layout with `sites` sites (capped at the input's vertex count) and,
// when target > 0, corrections of the site count towards the target from the layout's
// predicted vertex count; a round within the tolerance stops. The segmentation may add sites
// (disk invariant), so the count is not proportional: the closest round is kept. Once a
// calibration has found the target out of reach (warn_unreachable), later passes (seed retries,
// pinned passes) segment once: fewer sites than the disk rule's floor give the same count.
void Remesher::segment_to_target(Pass& pass, int sites, long target)
{
  const long used = surface_->num_vertices();
  const int levels = o_.fit.levels;
  const bool strips = o_.stitch.mode == StitchMode::PaperStrips;
  Pass best;
  bool have_best = false;
  double best_err = 0.0;
  long best_predicted = 0;
  const int rounds = target > 0 && !reach_warned_ ? o_.calibration_rounds : 1;
  for (int round = 0; round < rounds; ++round)
  {
    sites = static_cast<int>(std::max(1L, std::min<long>(sites, used)));
    Pass current;
    segment(current, sites);
    if (target <= 0)
    {
      pass = std::move(current);
      return;
    }
    long predicted = 0;
    if (strips)
    {
      std::vector<int> sides;
      for (const Patch& p : current.layout.patches)
      {
        sides.push_back(static_cast<int>(p.sides.size()));
      }
      predicted = predicted_unshared_vertices(sides, levels);
    }
    else
    {
      predicted = predicted_refined_vertices(control_mesh(current.layout), levels);
    }
    const double ratio = double(target) / double(std::max(1L, predicted));
    // Falling short of the target costs more than overshooting it: too few segments on a
    // shape with thin parts cut them off.
    const double err = std::abs(std::log(ratio)) * (ratio > 1.0 ? 1.5 : 1.0);
    const int next = static_cast<int>(std::lround(sites * ratio));
    if (!have_best || err < best_err)
    {
      best = std::move(current);
      have_best = true;
      best_err = err;
      best_predicted = predicted;
    }
    if (std::abs(ratio - 1.0) <= o_.calibration_tolerance || next == sites || next < 1)
    {
      break;
    }
    sites = next;
  }
  if (!reach_warned_ && best_predicted > 1.15 * double(target))
  {
    warn_unreachable(target, best_predicted, static_cast<int>(best.segmentation.sites.size()));
  }
  pass = std::move(best);
}

// Said as soon as the calibration knows it, before the fit: every segment must be a disk
// meeting two neighbours, so components, handles, holes and thin parts set a floor on the
// segment count and so on the vertex count.
void Remesher::warn_unreachable(long target, long predicted, int segments)
{
  reach_warned_ = true;
  const Topology topo(r_.clean.mesh);
  std::vector<int> component;
  const int components = topo.face_components(component);
  note("warning: the vertex target " + std::to_string(target) + " cannot be reached on this "
    "surface (" + std::to_string(components) + " component(s), Euler characteristic " +
    std::to_string(topo.euler_characteristic()) + ", " +
    std::to_string(topo.boundary_loops().size()) + " boundary loop(s)): making every segment "
    "a disk meeting two neighbours takes " + std::to_string(segments) + " segments, about " +
    std::to_string(predicted) + " vertices, the smallest count reachable with these levels");
}

void Remesher::fit_and_stitch(Pass& pass)
{
  FitOptions fo = o_.fit;
  fo.threads = threads();
  fo.progress = pass_progress("fitting", 0.5, 0.8);
  auto t = Clock::now();
  pass.submeshes = fit_submeshes(*surface_, pass.segmentation, pass.layout, fo);
  r_.seconds.fit += since(t);
  r_.peak_mb.fit = peak_resident_mb();

  const bool semi_regular = o_.connectivity == Connectivity::SemiRegular;
  StitchOptions so = o_.stitch;
  so.keep_connectivity = so.keep_connectivity || semi_regular;
  so.threads = threads();
  so.snap.threads = threads();
  so.normal_fit.threads = threads();
  so.keep_pass_meshes = so.keep_pass_meshes || o_.keep_stages;
  so.count_folded = so.count_folded || o_.keep_stages;
  so.progress = pass_progress("stitching", 0.8, 1.0);
  t = Clock::now();
  pass.stitch = stitch_submeshes(r_.clean.mesh, pass.layout, pass.submeshes, so);
  r_.seconds.stitch += since(t);
  r_.peak_mb.stitch = peak_resident_mb();
  ++r_.full_runs;

  if (o_.keep_stages)
  {
    pass.mesh = pass.stitch.mesh;
    pass.face_segment = pass.stitch.face_segment;
  }
  else
  {
    // Only the result and the counts are needed from here on.
    pass.mesh = std::move(pass.stitch.mesh);
    pass.face_segment = std::move(pass.stitch.face_segment);
    pass.stitch.mesh = TriMesh();
    pass.stitch.face_segment.clear();
    pass.submeshes = std::vector<Submesh>();
  }
  if (semi_regular)
  {
    pass.hierarchy = build_hierarchy(pass.mesh, pass.stitch.base, pass.layout, o_.fit.levels);
    pass.stitch.base.clear();
    pass.mesh = pass.hierarchy.levels.back();
    pass.face_segment = pass.hierarchy.face_segment;
  }
  else
  {
    pass.zero_area = repair_zero_area(pass.mesh, &pass.face_segment, move_boundary_apexes_);
  }
  check_output_mesh(pass.mesh, "the remeshed surface");
}

// Stages 3-5 with `sites` sites, corrected towards `target` when > 0.
Pass Remesher::run_pass(int sites, long target)
{
  Pass pass;
  segment_to_target(pass, sites, target);
  fit_and_stitch(pass);
  return pass;
}

// The first pass; a seed whose later stages fail is replaced by the next one.
void Remesher::first_pass()
{
  const int initial = o_.sites > 0 ? static_cast<int>(std::min<long>(o_.sites, 2147483647L))
                                   : initial_sites_for_target(target_, o_.fit.levels);
  for (int retries = 0;; ++retries)
  {
    try
    {
      kept_ = run_pass(initial, target_);
      break;
    }
    catch (const Aborted&)
    {
      throw;
    }
    catch (const InvalidParameter&)
    {
      throw;
    }
    catch (const Error& e)
    {
      if (retries + 1 > o_.max_seed_retries)
      {
        throw ProcessingError(e.what());
      }
      seed_ = static_cast<int>(o_.segmentation.seed) + retries + 1;
      move_boundary_apexes_ = retries + 1 == o_.max_seed_retries;
      note(std::string("warning: ") + e.what() + "; segmenting again with seed " +
        std::to_string(seed_));
    }
  }
  const ZeroAreaRepair& z = kept_.zero_area;
  if (z.flipped + z.removed + z.nudged > 0)
  {
    note("repaired " + std::to_string(z.flipped + z.removed + z.nudged) +
      " zero-area triangles (" + std::to_string(z.flipped) + " edge flips, " +
      std::to_string(z.removed) + " boundary caps removed, " + std::to_string(z.nudged) +
      " boundary apexes moved off their edge)");
  }
}

// Two-sided Hausdorff distance to the cleaned input (fraction of the diagonal), on a moderate
// sample of both surfaces: a pinned layout can reach a tip and still cut a crease elsewhere.
double Remesher::hausdorff(const TriMesh& mesh) const
{
  DistanceOptions d;
  d.samples = static_cast<int>(std::clamp<std::size_t>(
    2 * std::max(mesh.faces.size(), r_.clean.mesh.faces.size()), 20000, 200000));
  d.threads = threads();
  return compute_distance(mesh, r_.clean.mesh, d).hausdorff / diag_;
}

// Thin tips and fingers inside one large segment are cut off by its patch (a fitted surface of
// a few control points cannot reach them). Pinning a site at each such tip puts a patch centre
// on it. Each round thins the input vertices still missed by more than the threshold (no two
// closer than two output edges), pins them with the earlier pins and runs stages 3-5 again. A
// round is kept when it lowers the two-sided Hausdorff distance by a tenth, costs at most 0.01
// of Qavg (0.03 when the distance was over 1.5%: a limb cut off) and keeps the vertex count
// within 10% of the target (or no farther from it than the first pass).
void Remesher::pin_missed_tips()
{
  const TriMesh& input = r_.clean.mesh;
  std::vector<int> best_pins;
  double best = -1.0, best_qavg = 0.0;
  const long made = kept_.mesh.num_vertices();
  const double tolerance = target_ <= 0 ? 0.0
    : std::max(0.10 * double(target_), 1.02 * std::abs(double(made) - double(target_)));
  const int segments = static_cast<int>(kept_.segmentation.sites.size());
  const int first_sites = kept_.sites;
  const double span = (1.0 - 0.7) / std::max(1, o_.pin_rounds);
  for (int round = 0; round < o_.pin_rounds; ++round)
  {
    const TriMesh& current = kept_.mesh;
    double edge = 0.0;
    for (const Face& f : current.faces)
    {
      edge += (current.points[f[0]] - current.points[f[1]]).norm();
    }
    edge /= std::max<std::size_t>(1, current.faces.size());
    const MissedPoints missed = missed_points(input, current, o_.pin_threshold * diag_,
      2.0 * edge, std::max(4, segments / 10 - static_cast<int>(pins_.size())), threads());
    if (round == 0)
    {
      r_.missed_before = missed.max_distance / diag_;
      if (!missed.vertices.empty())
      {
        best = hausdorff(current);
        best_qavg = compute_quality(current).q_avg;
      }
      if (best <= o_.pin_worthwhile)
      {
        break;
      }
    }
    std::vector<int> next = pins_;
    for (const int v : missed.vertices)
    {
      bool clear = true;
      for (const int w : pins_)
      {
        clear = clear && (input.points[v] - input.points[w]).norm() >= 2.0 * edge;
      }
      if (clear)
      {
        next.push_back(v);
      }
    }
    if (next.size() == pins_.size())
    {
      break;
    }
    if (r_.full_runs >= o_.max_full_runs)
    {
      break;
    }
    pins_ = next;
    pass_span_ = { 0.7 + round * span, 0.7 + (round + 1) * span };
    Pass pinned;
    try
    {
      pinned = run_pass(first_sites, target_);
    }
    catch (const Aborted&)
    {
      throw;
    }
    catch (const Error&)
    {
      break;
    }
    const long n = pinned.mesh.num_vertices();
    const double after = hausdorff(pinned.mesh);
    const double qavg = compute_quality(pinned.mesh).q_avg;
    const double qavg_cost = best > 0.015 ? 0.03 : 0.01;
    if (after < 0.9 * best && qavg >= best_qavg - qavg_cost &&
      (target_ <= 0 || std::abs(double(n) - double(target_)) <= tolerance))
    {
      best = after;
      best_qavg = qavg;
      best_pins = pins_;
      kept_ = std::move(pinned);
    }
    else
    {
      break; // more pins on top of a pass that did not help will not either
    }
  }
  r_.pinned = static_cast<int>(best_pins.size());
  if (!pins_.empty())
  {
    std::ostringstream missed;
    missed << 100.0 * r_.missed_before;
    note("the first result missed the input by up to " + missed.str() + "% of the diagonal; " +
      (r_.pinned ? std::to_string(r_.pinned) + " sites pinned at missed tips (Hausdorff " +
            std::to_string(100.0 * best) + "%)"
                 : std::string("pinning sites at missed tips did not help")));
  }
}

RemeshResult Remesher::run()
{
  const auto start = Clock::now();
  seed_ = static_cast<int>(o_.segmentation.seed);
  clean_input();
  check_settings();
  compute_curvature_density();
  sample_surface();
  first_pass();
  if (o_.pin_threshold > 0 && o_.stitch.mode != StitchMode::PaperStrips)
  {
    pin_missed_tips();
  }
  r_.sites = kept_.sites;
  r_.segments = static_cast<int>(kept_.segmentation.sites.size());
  r_.target = target_;
  r_.seed = seed_;
  r_.zero_area = kept_.zero_area;
  r_.mesh = std::move(kept_.mesh);
  r_.face_segment = std::move(kept_.face_segment);
  r_.hierarchy = std::move(kept_.hierarchy);
  const long made = r_.mesh.num_vertices();
  if (target_ > 0 && !reach_warned_ && std::abs(double(made - target_)) > 0.15 * double(target_))
  {
    // Every segment must be a disk meeting two neighbours: components, handles, holes and thin
    // parts set a floor on the segment count, and so on the vertex count.
    note("warning: " + std::to_string(made) + " vertices, " +
      std::to_string(std::lround(100.0 * (made - target_) / target_)) + "% off the target " +
      std::to_string(target_) + ": " + std::to_string(r_.segments) +
      " segments were needed to make every segment a disk meeting two neighbours "
      "(components, handles, holes and thin parts set a floor)");
  }
  if (o_.keep_stages)
  {
    r_.stages.sampled = *surface_;
    r_.stages.segmentation = std::move(kept_.segmentation);
    r_.stages.layout = std::move(kept_.layout);
    r_.stages.submeshes = std::move(kept_.submeshes);
  }
  r_.stitch = std::move(kept_.stitch);
  if (o_.progress && !o_.progress("done", 1.0))
  {
    throw Aborted();
  }
  r_.seconds.total = since(start);
  return std::move(r_);
}
} // namespace

RemeshResult remesh(const TriMesh& input, const RemeshOptions& options)
{
  Remesher remesher(input, options);
  return remesher.run();
}

} // namespace srmesh
