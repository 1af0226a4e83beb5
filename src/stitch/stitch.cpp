#include "stitch/stitch.h"

#include "mesh/threads.h"
#include "mesh/topology.h"
#include "stitch/invariants.h"
#include "stitch/projection.h"

#include <chrono>
#include <exception>
#include <iterator>
#include <thread>

namespace srmesh
{

namespace
{

// The merged mesh must have the input's topology: manifold, same Euler characteristic and
// number of boundary loops.
void check_merged_topology(const TriMesh& out, const TriMesh& input)
{
  const Topology topo(out);
  const Topology in_topo(input);
  if (!topo.is_manifold())
  {
    throw ProcessingError("stitched mesh is not manifold (" +
      std::to_string(topo.num_nonmanifold_edges()) + " non-manifold edges, " +
      std::to_string(topo.num_nonmanifold_vertices()) + " non-manifold vertices)");
  }
  if (topo.euler_characteristic() != in_topo.euler_characteristic() ||
    topo.boundary_loops().size() != in_topo.boundary_loops().size())
  {
    throw ProcessingError("stitched mesh has Euler characteristic " +
      std::to_string(topo.euler_characteristic()) + " and " +
      std::to_string(topo.boundary_loops().size()) + " boundary loops, the input " +
      std::to_string(in_topo.euler_characteristic()) + " and " +
      std::to_string(in_topo.boundary_loops().size()));
  }
}

// Every vertex onto the input surface, boundary vertices onto the input boundary. Returns the
// number of vertices moved.
int project_onto_input(TriMesh& out, const SurfaceProjector& projector)
{
  const Topology topo(out);
  for (int v = 0; v < out.num_vertices(); ++v)
  {
    if (topo.is_boundary_vertex(v) && projector.has_boundary())
    {
      out.points[v] = projector.onto_boundary(out.points[v]);
    }
    else
    {
      out.points[v] = projector.onto_surface(out.points[v]).point;
    }
  }
  return out.num_vertices();
}

} // namespace

StitchResult stitch_submeshes(const TriMesh& input, const PatchLayout& layout,
  const std::vector<Submesh>& submeshes, const StitchOptions& options)
{
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  validate_mesh(input);
  Clock::time_point start = Clock::now();
  MergeResult merged = merge_submeshes(layout, submeshes, options.mode);
  const double merge_seconds = since(start);
  report_progress(options.progress, 0.2);
  check_merged_topology(merged.mesh, input);
  StitchResult result;
  result.mesh = std::move(merged.mesh);
  result.face_segment = std::move(merged.face_segment);
  result.merged_vertices = merged.merged_vertices;
  result.strip_faces = merged.strip_faces;
  result.corner_faces = merged.corner_faces;
  if (options.keep_connectivity)
  {
    result.base = std::move(merged.base);
  }
  const SurfaceProjector projector(input);
  const bool count_folded = options.count_folded || options.check_invariants;
  const auto folded = [&]() {
    return count_folded ? count_folded_against(result.mesh, projector) : -1;
  };
  std::vector<PassReport> steps{ { "merge_submeshes",
    merged.merged_vertices + merged.strip_faces + merged.corner_faces, folded(), merge_seconds } };
  std::vector<TriMesh> step_meshes;
  if (options.keep_pass_meshes)
  {
    step_meshes.push_back(result.mesh);
  }

  if (options.project)
  {
    start = Clock::now();
    const int moved = project_onto_input(result.mesh, projector);
    const double project_seconds = since(start);
    steps.push_back({ "project_onto_input", moved, folded(), project_seconds });
    if (options.keep_pass_meshes)
    {
      step_meshes.push_back(result.mesh);
    }
  }
  report_progress(options.progress, 0.3);

  FinishOptions finish = options;
  if (finish.keep_connectivity)
  {
    finish.relax.iterations *= finish.keep_connectivity_relax_factor;
  }
  // Both finishes run, the feature-preserving one on a second thread (both only read the input
  // and the projector, and each is deterministic, so the result does not depend on timing).
  FinishResult featured;
  featured.mesh = result.mesh;
  featured.face_segment = result.face_segment;
  bool have_featured = false;
  // ThreadGroup: what the second thread throws (out of memory) is rethrown by join(), and the
  // destructor joins it when finish_plain throws.
  ThreadGroup feature_finish;
  const auto features = [&]() {
    have_featured = options.project && finish_with_features(featured, input, projector, finish);
  };
  if (options.threads >= 2)
  {
    feature_finish.run(features);
  }
  finish_plain(result, projector, finish);
  if (options.threads < 2)
  {
    features();
  }
  feature_finish.join();

  start = Clock::now();
  const bool use_features = have_featured &&
    prefer_features(score_finish(input, featured.mesh, options.choice.targets),
      score_finish(input, result.mesh, options.choice.targets), options.choice);
  if (use_features)
  {
    static_cast<FinishResult&>(result) = std::move(featured);
    result.features_used = true;
  }
  else
  {
    result.feature_chains = featured.feature_chains;
    result.feature_chains_skipped = featured.feature_chains_skipped;
  }
  steps.insert(steps.end(), result.passes.begin(), result.passes.end());
  const double choice_seconds = since(start);
  steps.push_back({ "prefer_features", use_features ? 1 : 0, folded(), choice_seconds });
  result.passes = std::move(steps);
  if (options.keep_pass_meshes)
  {
    step_meshes.insert(step_meshes.end(), std::make_move_iterator(result.pass_meshes.begin()),
      std::make_move_iterator(result.pass_meshes.end()));
    step_meshes.push_back(result.mesh);
    result.pass_meshes = std::move(step_meshes);
  }
  report_progress(options.progress, 1.0);
  return result;
}

} // namespace srmesh
