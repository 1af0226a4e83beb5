// The coordinates srmesh supports (docs/robustness.md, "Supported coordinate range").
#pragma once

#include "mesh/tri_mesh.h"

#include <string>
#include <vector>

namespace srmesh
{

/// Every |coordinate| <= 1e50 and a bounding-box diagonal of at least 1e-50 (or exactly 0, left
/// to the cleaning's "all triangles degenerate"). The whole pipeline was measured correct on a
/// sphere from diagonal 1e-75 to 1e75; beyond, squared lengths of cross products underflow or
/// overflow (1e-80: every triangle of zero area; 1e80: infinite quality values). The margin of
/// 1e25 leaves room for products of more coordinates. validate_mesh() checks this range.
constexpr double kMaxCoordinate = 1e50;
constexpr double kMinDiagonal = 1e-50;

/// "" when `points` are in the supported range, else the reason ("point 3 has a coordinate of
/// magnitude 1e+60 (the supported range is |x| <= 1e50)", "the bounding-box diagonal 1e-60 is
/// below the supported minimum of 1e-50").
std::string coordinate_range_error(const std::vector<Vec3>& points);

/// Throws InvalidInput with coordinate_range_error() when it is not empty.
void check_coordinate_range(const std::vector<Vec3>& points);

} // namespace srmesh
