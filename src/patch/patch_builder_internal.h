// Private to src/patch: the patch builder's state and steps, one concept per file.
//   patch_builder.cpp    build_patches: input checks and the builder's driver (run)
//   corners.cpp          the input closed by virtual vertices, type III clusters and corners
//   contours.cpp         segment contours traced into arcs and sides
//   arc_contraction.cpp  short arcs contracted (corner merges that keep the layout valid)
//   median_rule.cpp      corners added by the median rule, defects paired by alternating paths
//   layout.cpp           the PatchLayout assembled and checked; the control mesh
#pragma once

#include "mesh/closest_point.h"
#include "mesh/threads.h"
#include "mesh/topology.h"
#include "patch/patch_builder.h"

#include <exception>
#include <map>
#include <memory>
#include <set>
#include <thread>
#include <utility>
#include <vector>

namespace srmesh
{
namespace patch_internal
{

// A segment's boundary as seen during construction (indices into the builder's arrays).
struct ArcB
{
  int c0 = -1, c1 = -1;
  int left = -1, right = -1; // right: a real segment, or -1 on the mesh boundary
  std::vector<Vec3> pts;     // interior points, c0 side first
  double length = 0.0;
  bool alive = true;
};

struct CornerB
{
  Vec3 position = Vec3::Zero();
  CornerKind kind = CornerKind::Junction;
  bool alive = true;
};

struct SideB
{
  int c0, c1, arc;
  bool reversed;
};

// The closest-point tree of the input, built on a second thread while the builder checks the
// segmentation and traces the contours; get() waits for it. The tree is the same whatever the
// timing, so the layout is too.
class AsyncClosestPointQuery
{
public:
  explicit AsyncClosestPointQuery(const TriMesh& mesh)
  {
    // ThreadGroup: built here when no thread can be started; destroyed (joined) first.
    thread_.run([this, &mesh] {
      try
      {
        query_ = std::make_unique<ClosestPointQuery>(mesh);
      }
      catch (...)
      {
        error_ = std::current_exception();
      }
    });
  }
  AsyncClosestPointQuery(const AsyncClosestPointQuery&) = delete;
  AsyncClosestPointQuery& operator=(const AsyncClosestPointQuery&) = delete;

  const ClosestPointQuery& get()
  {
    thread_.join();
    if (error_)
    {
      std::rethrow_exception(error_);
    }
    return *query_;
  }

private:
  std::unique_ptr<ClosestPointQuery> query_;
  std::exception_ptr error_;
  ThreadGroup thread_; // last: starts after the members it writes exist
};

/// The layout checks of verify_layout against the input's topology (layout.cpp).
void verify_layout(const Topology& topo, const PatchLayout& layout);

/// Builds the layout of a checked segmentation: run() is the list of steps.
class PatchBuilder
{
public:
  PatchBuilder(const TriMesh& mesh, const Topology& topo, const Segmentation& seg,
    const PatchOptions& options, AsyncClosestPointQuery& query);

  PatchLayout run();

private:
  // corners.cpp
  void extend_mesh();
  void close_boundary_loops(const std::vector<std::vector<int>>& loops);
  void cluster_type3_faces();
  bool is_virtual(int v) const { return v >= num_real_vertices_; }
  int corner_of_cluster(int cl);
  const std::vector<int>& cluster_faces(int cl);

  // contours.cpp
  struct Step
  {
    int face;
    int x, y; // entry edge, x inside
  };
  /// A contour cut into runs of steps in the same corner cluster: seq starts at a run.
  struct ContourRuns
  {
    std::vector<Step> seq;
    std::vector<int> begin, end, cluster; // [begin, end) of each run in seq
  };
  Vec3 crossing_point(int x, int y) const;
  int out_edge(int f, int s) const;
  void trace_contours();
  std::vector<std::vector<int>> mixed_faces() const;
  std::vector<Step> walk_contour(int s, const std::vector<int>& mixed) const;
  ContourRuns contour_runs(int s, const std::vector<Step>& steps) const;
  void add_contour_arcs(
    int s, const ContourRuns& runs, std::map<std::pair<int, int>, int>& arc_by_last_edge);
  void index_corner_arcs();
  double arc_length(const ArcB& a) const;

  // arc_contraction.cpp
  std::set<int> corner_segments(int c) const;
  bool patch_has_corner_twice(int s) const;
  bool can_contract(int a) const;
  bool try_contract(int a);
  void merge_short_arcs();

  // median_rule.cpp
  /// A node of the breadth-first search of augment_defects: a patch, the node it was reached
  /// from, the arc crossed, and whether the next operation from it is a split.
  struct PathNode
  {
    int patch, parent, arc;
    bool split_next;
  };
  int split_arc(int a, int m);
  static int median_index(int k);
  void split_side(int s, int i);
  void fix_multi_arcs();
  int corners_of(int s) const { return static_cast<int>(patches_[s].size()); }
  template <class Pred>
  void split_while(Pred want);
  void augment_defects();
  int find_alternating_path(int start, double contract_limit, std::vector<PathNode>& nodes,
    int& boundary_arc) const;
  void apply_alternating_path(const std::vector<PathNode>& nodes, int found, int boundary_arc);
  double median_arc_length() const;
  void apply_median_rule();
  void split_paired_deficits();
  void contract_surplus_pairs();
  void split_remaining_deficits();

  // layout.cpp
  PatchLayout compact();
  void record_original_corners();

  const ClosestPointQuery& query() { return async_query_.get(); }

  const TriMesh& mesh_;
  const Topology& topo_;
  const Segmentation& seg_;
  PatchOptions options_;
  AsyncClosestPointQuery& async_query_;
  int num_segments_ = 0;
  int num_real_vertices_ = 0;
  TriMesh ext_;
  std::vector<int> labels_;
  const Topology* ext_topo_ = nullptr;
  std::unique_ptr<Topology> ext_topo_owned_;
  std::vector<char> type3_;
  std::vector<int> cluster_;
  std::vector<int> cluster_corner_;
  std::vector<std::vector<int>> cluster_faces_;
  std::vector<CornerB> corners_;
  std::vector<ArcB> arcs_;
  std::vector<std::vector<int>> corner_arcs_; // arcs with an end at each corner (with repeats)
  std::vector<std::vector<SideB>> patches_;
  std::vector<int> original_corners_;
};

} // namespace patch_internal
} // namespace srmesh
