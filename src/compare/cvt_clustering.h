// A CVT clustering peer for comparisons (the paper's [38], as ACVD does it): the Delaunay-like
// dual of a CVT segmentation, one vertex per site and one triangle per corner (type III) face.
#pragma once

#include "segment/segmentation.h"

namespace srmesh
{

/// Triangulates the dual of `seg`: vertex i at the mean of the vertices of segment i, one triangle (a, b, c) per type III face with labels a, b, c,
/// oriented like that face; repeated triangles are kept once. The result is what CVT clustering
/// outputs; it is not guaranteed to be manifold (neither is ACVD's).
TriMesh cvt_clustering_mesh(const TriMesh& mesh, const Segmentation& seg);

} // namespace srmesh
