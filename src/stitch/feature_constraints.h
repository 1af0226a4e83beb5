// The output's vertices bound to the input's feature lines: a chain of output edges is picked
// along every feature line (a shortest path in a corridor around the line), its vertices are
// put onto the line, corners are pinned, and every other vertex is assigned the smooth region
// of the input it projects onto.
#pragma once

#include "mesh/closest_point.h"
#include "mesh/tri_mesh.h"
#include "stitch/feature_lines.h"

#include <array>
#include <memory>
#include <vector>

namespace srmesh
{

struct ChainOptions
{
  /// Chains shorter than this many mean output edge lengths are ignored (noise on scans).
  /// Default 1.
  double min_chain_edges = 1.0;
  /// Chains of fewer input edges than this are ignored (isolated sharp edges of scans).
  /// Default 4.
  int min_chain_input_edges = 4;
  /// The output path of a chain may stay at most this many mean edge lengths from it.
  /// Default 1.5.
  double corridor = 1.5;
};

/// The output's vertices constrained by the feature lines.
struct FeatureConstraints
{
  enum Kind : char
  {
    Smooth = 0,
    OnLine = 1,
    Corner = 2,
  };
  std::vector<char> kind;       ///< per output vertex
  std::vector<int> chain;       ///< per output vertex: chain of an OnLine vertex, else -1
  std::vector<int> region;      ///< per output vertex: input region it projects onto (-1 any)
  /// per OnLine vertex: its two neighbours along the line (-1 elsewhere)
  std::vector<std::array<int, 2>> line_neighbors;
  /// Output edges along the feature lines (never flipped).
  std::vector<std::array<int, 2>> line_edges;
  /// Target position of every Corner vertex (the input corner).
  std::vector<Vec3> corner_position;
  int chains_found = 0;         ///< chains reproduced by an output edge path
  int chains_skipped = 0;       ///< chains too short or without a path in their corridor
  bool any() const;
};

/// Projection of points onto the input's feature lines and smooth regions.
class FeatureProjector
{
public:
  FeatureProjector(const TriMesh& input, const FeatureLines& lines);
  /// With the caller's closest-point query of the whole input (`input.mesh()`), which must
  /// outlive the projector.
  FeatureProjector(const ClosestPointQuery& input, const FeatureLines& lines);
  ~FeatureProjector();
  const FeatureLines& lines() const { return *lines_; }
  const TriMesh& input() const { return *input_; }
  /// Closest point on chain `c`.
  Vec3 onto_chain(int c, const Vec3& p) const;
  /// Distance from p to chain `c`.
  double distance_to_chain(int c, const Vec3& p) const;
  /// Closest point on the faces of region `r` (all faces when r < 0); `normal` receives the
  /// unit normal of the face hit.
  Vec3 onto_region(int r, const Vec3& p, Vec3* normal = nullptr, int* face = nullptr) const;

private:
  void build_regions();

  const TriMesh* input_;
  const FeatureLines* lines_;
  std::vector<Vec3> face_normals_;
  std::vector<std::unique_ptr<ClosestPointQuery>> region_query_;
  std::unique_ptr<ClosestPointQuery> own_query_; ///< the whole input's, when not given
  const ClosestPointQuery* all_query_ = nullptr;
};

/// Picks output edge paths along the feature lines, moves their vertices onto the lines and
/// labels every vertex. `mesh` must already lie on the input surface.
FeatureConstraints constrain_to_features(TriMesh& mesh, const FeatureProjector& features,
  const ChainOptions& options = {});

} // namespace srmesh
