// Feature lines (sharp creases) of the input: its feature edges (dihedral angle above a
// threshold) chained between feature corners, and the smooth regions they bound.
#pragma once

#include "mesh/tri_mesh.h"

#include <vector>

namespace srmesh
{

/// Feature lines of a mesh.
struct FeatureLines
{
  /// Polylines of input vertex ids, each from a corner to a corner (a closed loop without a
  /// corner is split into three open chains at arc-length thirds).
  std::vector<std::vector<int>> chains;
  std::vector<char> corner;      ///< per vertex: feature corner (feature valence != 2, or a sharp turn)
  std::vector<int> face_region;  ///< per face: smooth region (faces joined across non-feature edges)
  int num_regions = 0;
  int num_feature_edges = 0;
};

/// Detects the feature edges of `mesh`: interior edges whose faces' normals differ by more
/// than `angle_degrees`. Boundary edges are not features (the boundary is kept by the
/// stitcher anyway) but a feature vertex on the boundary is a corner. A feature vertex is a
/// corner where the feature graph has valence != 2 or turns by more than `corner_degrees`.
FeatureLines detect_features(const TriMesh& mesh, double angle_degrees = 45.0,
  double corner_degrees = 60.0);


} // namespace srmesh
