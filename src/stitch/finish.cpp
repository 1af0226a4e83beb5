#include "stitch/finish.h"

#include "mesh/closest_point.h"
#include "mesh/topology.h"
#include "quality/quality.h"
#include "stitch/feature_relax.h"
#include "stitch/invariants.h"
#include "stitch/mesh_geometry.h"
#include "stitch/projection.h"
#include "stitch/unfold.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace srmesh
{

namespace
{

#ifdef NDEBUG
constexpr bool kDebugBuild = false;
#else
constexpr bool kDebugBuild = true;
#endif

// Records every pass of a finish in `r.passes` and, when asked (or in a Debug build), checks
// the invariants of `r.mesh` after it against those it had when the log was made; when asked,
// counts the triangles folded against the input.
class PassLog
{
public:
  PassLog(FinishResult& r, const FinishOptions& options, const SurfaceProjector& projector)
    : r_(r)
    , projector_(projector)
    , check_(options.check_invariants || kDebugBuild)
    , fold_(options.count_folded || options.check_invariants)
    , keep_(options.keep_pass_meshes)
    , same_faces_(check_ && options.keep_connectivity)
  {
    if (check_)
    {
      expected_ = measure_invariants(r_.mesh);
    }
    if (same_faces_)
    {
      faces_ = r_.mesh.faces;
    }
  }
  // Pass `name` changed `count` elements; returns `count`.
  int operator()(const char* name, int count)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    r_.passes.push_back(
      { name, count, fold_ ? count_folded_against(r_.mesh, projector_) : -1, seconds });
    if (keep_)
    {
      r_.pass_meshes.push_back(r_.mesh);
    }
    if (check_)
    {
      check_invariants(r_.mesh, expected_, name);
      ++r_.invariant_checks;
    }
    if (same_faces_ && r_.mesh.faces != faces_)
    {
      throw ProcessingError(std::string("stitching pass ") + name +
        " changed the connectivity it must keep (keep_connectivity)");
    }
    start_ = std::chrono::steady_clock::now();
    return count;
  }

private:
  FinishResult& r_;
  const SurfaceProjector& projector_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool check_;
  bool fold_;
  bool keep_;
  bool same_faces_; ///< with keep_connectivity, every pass must leave `faces_` as they are
  MeshInvariants expected_;
  std::vector<Face> faces_;
};

// The face data a pass that adds or drops faces can keep up to date (none when it is stale).
std::vector<int>* face_data(FinishResult& r)
{
  return r.face_segment.size() == r.mesh.faces.size() ? &r.face_segment : nullptr;
}

RelaxOptions half_sweeps(RelaxOptions relax)
{
  relax.iterations = std::max(1, relax.iterations / 2);
  return relax;
}

// The repair's fixed vertices, one entry per vertex (vertices added by splits may move).
std::vector<char> per_vertex(std::vector<char> flags, const TriMesh& mesh)
{
  if (!flags.empty())
  {
    flags.resize(mesh.points.size(), 0);
  }
  return flags;
}

// The second snap: the repaired rings leave room, so the points still missed by more than the
// partial threshold are snapped once more (a partially snapped vertex may go farther), then the
// repair runs around the new snaps with every snapped vertex held but free to shift a little in
// its tangent plane.
void second_snap(FinishResult& r, const SurfaceProjector& projector,
  const FinishOptions& o, RepairOptions repair, PassLog& pass)
{
  SnapOptions second = o.snap;
  second.threshold = std::max(second.threshold, second.partial_threshold);
  second.max_snaps = std::max(o.second_snap_min, r.mesh.num_vertices() / o.second_snap_vertices);
  const SnapResult again = snap_to_missed_points(r.mesh, projector.surface_query(), second);
  pass("second_snap", again.snapped);
  if (again.snapped <= 0)
  {
    return;
  }
  r.snap.snapped += again.snapped;
  r.snap.partial += again.partial;
  r.snap.max_distance_after = again.max_distance_after;
  for (std::size_t v = 0; v < again.moved.size() && v < repair.fixed.size(); ++v)
  {
    repair.fixed[v] = repair.fixed[v] || again.moved[v];
  }
  if (repair.fixed.empty())
  {
    repair.fixed = again.moved;
  }
  repair.fixed_radius = o.second_repair_fixed_radius;
  const RepairResult r2 = repair_bad_triangles(r.mesh, projector, repair);
  pass("repair_after_second_snap", r2.moves + r2.flips);
  r.repair.moves += r2.moves;
  r.repair.flips += r2.flips;
  r.repair.bad_after = r2.bad_after;
  r.repair.min_angle_after = r2.min_angle_after;
}

// The passes that end both finishes: the unfolding (`fixed` vertices stay), the passes on the
// boundary and the zero-area safety net.
void finish_boundary(FinishResult& r, const SurfaceProjector& projector, const FinishOptions& o,
  PassLog& pass, const std::vector<char>* fixed = nullptr)
{
  NormalFitOptions last_fit = o.normal_fit;
  if (o.keep_connectivity)
  {
    last_fit.min_angle = std::max(last_fit.min_angle, o.keep_connectivity_fit_angle);
  }
  r.normal_fit_moves +=
    pass("fit_along_normals", fit_along_normals(r.mesh, projector, fixed, last_fit).moves);
  const UnfoldResult unfold = unfold_against_input(r.mesh, projector, fixed, o.unfold);
  r.unfold_moves = pass("unfold_against_input", unfold.moves);
  if (!o.keep_connectivity)
  {
    if (o.flip)
    {
      r.fold_flips =
        pass("flip_folded_edges", flip_folded_edges(r.mesh, projector, fixed, o.fold_flips));
    }
    r.boundary_apexes = pass("absorb_boundary_apexes",
      absorb_boundary_apexes(r.mesh, projector, o.boundary_apexes, face_data(r)));
    r.boundary_splits += pass("split_far_boundary_edges",
      split_far_boundary_edges(r.mesh, projector, o.hole_chords, face_data(r)));
  }
  r.unprojected_fixes =
    pass("fix_degenerate_triangles", fix_degenerate_triangles(r.mesh, &projector));
}

int count_constrained(const FeatureConstraints& fc)
{
  return static_cast<int>(std::count_if(fc.kind.begin(), fc.kind.end(),
    [](char k) { return k != FeatureConstraints::Smooth; }));
}

// Snapping may move any vertex: a constrained one goes back, and so does a smooth one snapped
// onto an input point so close to a feature line that one of its triangles gets a smallest
// angle under `undo_angle`. Returns the snapped vertices kept.
std::vector<char> undo_snaps_at_features(TriMesh& mesh, const std::vector<Vec3>& before_snap,
  const FeatureConstraints& fc, double undo_angle, SnapResult& snap)
{
  std::vector<char> fixed = snap.moved;
  if (snap.snapped <= 0)
  {
    return fixed;
  }
  const Topology topo(mesh);
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (!fixed.empty() && fixed[v] && fc.kind[v] != FeatureConstraints::Smooth)
    {
      mesh.points[v] = before_snap[v];
      fixed[v] = 0;
      --snap.snapped;
    }
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
  {
    if (fixed.empty() || !fixed[v])
    {
      continue;
    }
    bool undo = false;
    for (const int* f = topo.vertex_faces_begin(v); !undo && f != topo.vertex_faces_end(v); ++f)
    {
      undo = face_min_angle(mesh, mesh.faces[*f]) < undo_angle;
    }
    if (undo)
    {
      mesh.points[v] = before_snap[v];
      fixed[v] = 0;
      --snap.snapped;
    }
  }
  return fixed;
}

// Without flips the last-resort rounds of the repair aim higher (RepairOptions::floor_angle).
constexpr double keep_floor_angle = 20.0;

// With keep_connectivity no flip can undo a fold a snap makes: such snaps are refused.
SnapOptions snap_options(const FinishOptions& o)
{
  SnapOptions snap = o.snap;
  snap.refuse_folds = snap.refuse_folds || o.keep_connectivity;
  return snap;
}

// Per vertex of `mesh`: on a feature line or a corner (fc.kind not Smooth).
std::vector<char> constrained_vertices(const TriMesh& mesh, const FeatureConstraints& fc)
{
  std::vector<char> held(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices() && v < static_cast<int>(fc.kind.size()); ++v)
  {
    held[v] = fc.kind[v] != FeatureConstraints::Smooth;
  }
  return held;
}

// The local repair with the feature and snapped vertices held and no flips (a flip could cut
// a feature chain), and no last-resort rounds (they would free the held vertices).
RepairOptions feature_repair(RepairOptions repair, const TriMesh& mesh,
  const FeatureConstraints& fc, const std::vector<char>& snapped)
{
  repair.fixed = constrained_vertices(mesh, fc);
  for (std::size_t v = 0; v < snapped.size() && v < repair.fixed.size(); ++v)
  {
    repair.fixed[v] = repair.fixed[v] || snapped[v];
  }
  repair.flips = false;
  repair.floor_angle = 0.0;
  return repair;
}

} // namespace

void finish_plain(FinishResult& r, const SurfaceProjector& projector,
  const FinishOptions& o)
{
  TriMesh& mesh = r.mesh;
  PassLog pass(r, o, projector);
  const bool edit = o.flip && !o.keep_connectivity;
  RelaxOptions relax = o.relax;
  if (o.progress)
  {
    relax.progress = [&](double f) { return o.progress(0.3 + 0.5 * f); };
  }
  r.relax_rejected_moves =
    pass("relax_on_surface", relax_on_surface(mesh, projector, relax).moves_rejected);
  if (edit && relax.iterations > 0)
  {
    r.flips = pass("flip_bad_edges", flip_bad_edges(mesh, o.flips));
    if (r.flips > 0)
    {
      relax = half_sweeps(relax);
      if (o.progress)
      {
        relax.progress = [&](double f) { return o.progress(0.8 + 0.2 * f); };
      }
      r.relax_rejected_moves +=
        pass("relax_on_surface", relax_on_surface(mesh, projector, relax).moves_rejected);
    }
  }
  // The chord error first: fewer points are missed by more than the snap's threshold.
  r.normal_fit_moves +=
    pass("fit_along_normals", fit_along_normals(mesh, projector, nullptr, o.normal_fit).moves);
  r.snap = snap_to_missed_points(mesh, projector.surface_query(), snap_options(o));
  pass("snap_to_missed_points", r.snap.snapped);
  if (r.snap.snapped > 0 && o.relax.iterations > 0)
  {
    // Re-shape the triangles around the snapped vertices, which stay where they are.
    RelaxOptions around = half_sweeps(o.relax);
    around.fixed = r.snap.moved;
    r.relax_rejected_moves +=
      pass("relax_around_snaps", relax_on_surface(mesh, projector, around).moves_rejected);
  }
  if (o.flip && o.keep_connectivity)
  {
    // The vertex moves of the repairs alone.
    pass("optimize_bad_triangles", optimize_bad_triangles(mesh, projector, o.optimize));
    RepairOptions repair = o.repair;
    repair.flips = false;
    repair.floor_angle = std::max(repair.floor_angle, keep_floor_angle);
    repair.fixed = per_vertex(r.snap.moved, mesh);
    r.repair = repair_bad_triangles(mesh, projector, repair);
    pass("repair_bad_triangles", r.repair.moves);
  }
  if (edit)
  {
    FlipOptions last = o.flips;
    last.max_min_angle = std::min(last.max_min_angle, o.last_flip_angle);
    r.flips += pass("flip_worst_edges", flip_bad_edges(mesh, last));
    pass("optimize_bad_triangles", optimize_bad_triangles(mesh, projector, o.optimize));
    const FarEdgeResult far = flip_far_edges(mesh, projector, o.far_edges, &r.face_segment);
    r.far_edge_flips = far.flips;
    r.far_edge_splits = far.splits;
    pass("flip_far_edges", far.flips + far.splits);
    r.boundary_splits = pass("split_far_boundary_edges",
      split_far_boundary_edges(mesh, projector, o.hole_chords, face_data(r)));
    const FeatureBandResult band =
      remesh_bad_regions(mesh, projector, o.bad_regions, &r.snap.moved, face_data(r));
    r.band_splits = band.splits;
    r.band_collapses = band.collapses;
    r.band_flips = band.flips;
    pass("remesh_bad_regions", band.splits + band.collapses + band.flips);
    RepairOptions repair = o.repair;
    repair.fixed = per_vertex(r.snap.moved, mesh);
    r.repair = repair_bad_triangles(mesh, projector, repair);
    pass("repair_bad_triangles", r.repair.moves + r.repair.flips);
    if (o.second_snap && o.snap.threshold > 0)
    {
      second_snap(r, projector, o, repair, pass);
    }
  }
  finish_boundary(r, projector, o, pass);
}

bool finish_with_features(FinishResult& r, const TriMesh& input, const SurfaceProjector& projector,
  const FinishOptions& o)
{
  const FeatureOptions& fo = o.features;
  if (!fo.enabled || o.relax.iterations <= 0)
  {
    return false;
  }
  const FeatureLines lines = detect_features(input, fo.angle, fo.corner_angle);
  if (lines.chains.empty())
  {
    return false;
  }
  const FeatureProjector fp(projector.surface_query(), lines);
  TriMesh work = r.mesh;
  FeatureConstraints fc = constrain_to_features(work, fp, fo.chains);
  r.feature_chains = fc.chains_found;
  r.feature_chains_skipped = fc.chains_skipped;
  if (!fc.any())
  {
    return false;
  }
  r.mesh = std::move(work);
  TriMesh& mesh = r.mesh;
  PassLog pass(r, o, projector);
  // With keep_connectivity only the vertex moves run: no apex absorption, band remeshing or
  // flips (constrain_to_features only moves vertices onto lines along existing edge paths).
  const bool keep = o.keep_connectivity;
  const bool edit = o.flip && !keep;
  pass("constrain_to_features", fc.chains_found);
  r.feature_vertices = count_constrained(fc);
  RelaxOptions relax;
  relax.iterations = o.relax.iterations;
  relax.step = o.relax.step;
  const RelaxOptions half = half_sweeps(relax);
  r.relax_rejected_moves +=
    pass("relax_with_features", relax_with_features(mesh, projector, fp, fc, relax));
  if (!keep && pass("absorb_flat_apexes", absorb_flat_apexes(mesh, fp, fc, fo.flat_apexes)) > 0)
  {
    r.relax_rejected_moves +=
      pass("relax_with_features", relax_with_features(mesh, projector, fp, fc, half));
  }
  if (!keep && fo.band.iterations > 0)
  {
    const FeatureBandResult band =
      remesh_feature_band(mesh, projector, fp, fc, fo.band, face_data(r));
    r.band_splits = band.splits;
    r.band_collapses = band.collapses;
    r.band_flips = band.flips;
    pass("remesh_feature_band", band.splits + band.collapses + band.flips);
    r.feature_vertices = count_constrained(fc);
  }
  if (edit)
  {
    FlipOptions flips = o.flips;
    flips.max_min_angle = std::max(o.flips.max_min_angle, fo.flip_angle);
    r.flips = pass("flip_with_features", flip_with_features(mesh, fc, flips));
    if (r.flips > 0)
    {
      r.relax_rejected_moves +=
        pass("relax_with_features", relax_with_features(mesh, projector, fp, fc, half));
    }
  }
  {
    const std::vector<char> held = constrained_vertices(mesh, fc);
    r.normal_fit_moves +=
      pass("fit_along_normals", fit_along_normals(mesh, projector, &held, o.normal_fit).moves);
  }
  const std::vector<Vec3> before_snap = mesh.points;
  r.snap = snap_to_missed_points(mesh, projector.surface_query(), snap_options(o));
  RelaxOptions around = half;
  around.fixed = undo_snaps_at_features(mesh, before_snap, fc, fo.snap_undo_angle, r.snap);
  pass("snap_to_missed_points", r.snap.snapped);
  if (r.snap.snapped > 0)
  {
    r.relax_rejected_moves +=
      pass("relax_around_snaps", relax_with_features(mesh, projector, fp, fc, around));
  }
  if (o.flip)
  {
    if (edit)
    {
      FlipOptions last = o.flips;
      last.max_min_angle = std::min(o.flips.max_min_angle, o.last_flip_angle);
      r.flips += pass("flip_worst_with_features", flip_with_features(mesh, fc, last));
      pass("absorb_flat_apexes", absorb_flat_apexes(mesh, fp, fc, fo.flat_apexes));
      const FeatureBandResult band =
        remesh_bad_regions(mesh, projector, fp, fc, o.bad_regions, &around.fixed, face_data(r));
      r.band_splits += band.splits;
      r.band_collapses += band.collapses;
      r.band_flips += band.flips;
      pass("remesh_bad_regions", band.splits + band.collapses + band.flips);
      r.feature_vertices = count_constrained(fc);
    }
    pass("optimize_with_features", optimize_with_features(mesh, projector, fp, fc, fo.optimize));
    r.repair =
      repair_bad_triangles(mesh, projector, feature_repair(o.repair, mesh, fc, around.fixed));
    pass("repair_bad_triangles", r.repair.moves + r.repair.flips);
  }
  const std::vector<char> constrained = constrained_vertices(mesh, fc);
  finish_boundary(r, projector, o, pass, &constrained);
  return true;
}

FinishScore score_finish(const TriMesh& input, const TriMesh& mesh, const FinishTargets& targets)
{
  FinishScore s;
  double q_sum = 0;
  int under_30 = 0;
  s.min_angle = 180.0;
  for (const Face& f : mesh.faces)
  {
    const Vec3 &a = mesh.points[f[0]], &b = mesh.points[f[1]], &c = mesh.points[f[2]];
    q_sum += triangle_quality(a, b, c);
    const double m = triangle_min_angle(a, b, c);
    s.min_angle = std::min(s.min_angle, m);
    under_30 += m < targets.bad_angle;
  }
  const double nf = std::max<std::size_t>(1, mesh.faces.size());
  s.mean_quality = q_sum / nf;
  s.pct_under_30 = 100.0 * under_30 / nf;
  const ClosestPointQuery q(mesh);
  double d2 = 0;
  for (const Vec3& p : input.points)
  {
    d2 = std::max(d2, q.closest(p).distance2);
  }
  const double diag = bounding_box_diagonal(input.points);
  s.max_distance_pct = diag > 0 ? 100.0 * std::sqrt(d2) / diag : 0.0;
  const Topology topo(mesh);
  int used = 0, regular = 0;
  for (int v = 0; v < topo.num_vertices(); ++v)
  {
    if (topo.is_used(v))
    {
      ++used;
      regular += topo.valence(v) == (topo.is_boundary_vertex(v) ? 4 : 6);
    }
  }
  s.regular_pct = used > 0 ? 100.0 * regular / used : 0.0;
  s.failures = (s.mean_quality < targets.mean_quality) + (s.min_angle < targets.min_angle) +
    (s.pct_under_30 > targets.max_bad_pct) + (s.max_distance_pct > targets.max_distance_pct) +
    (s.regular_pct < targets.min_regular_pct);
  return s;
}

bool prefer_features(const FinishScore& feat, const FinishScore& plain, const FinishChoice& choice)
{
  if (feat.failures != plain.failures)
  {
    return feat.failures < plain.failures;
  }
  if (feat.max_distance_pct < choice.distance_win * plain.max_distance_pct)
  {
    return true;
  }
  if (feat.max_distance_pct > choice.distance_loss * plain.max_distance_pct)
  {
    return false;
  }
  return feat.mean_quality >= plain.mean_quality;
}

} // namespace srmesh
