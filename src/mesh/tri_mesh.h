// The triangle mesh every stage of the core works on, and the errors the core throws.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srmesh
{

using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;

/// An indexed triangle mesh. Faces are counter-clockwise seen from outside (the input's own
/// orientation is kept by every stage).
struct TriMesh
{
  std::vector<Vec3> points;
  std::vector<Face> faces;

  int num_vertices() const { return static_cast<int>(points.size()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
};

/// Base of every error the core throws. Filters catch it, report what() and return 0.
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The input mesh cannot be processed as it is (empty, non-finite, bad indices, ...).
class InvalidInput : public Error
{
public:
  using Error::Error;
};

/// A parameter is out of its documented range.
class InvalidParameter : public Error
{
public:
  using Error::Error;
};

/// The algorithm failed on a valid input (should be rare; the message says why).
class ProcessingError : public Error
{
public:
  using Error::Error;
};

/// The user asked to stop (the progress callback returned false).
class Aborted : public Error
{
public:
  Aborted()
    : Error("aborted by the user")
  {
  }
};

/// Progress callback: receives a fraction in [0,1]; returning false aborts the stage.
using ProgressCallback = std::function<bool(double)>;

/// Calls `progress` (when set) and throws Aborted when it asks to stop.
inline void report_progress(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw Aborted();
  }
}

/// Throws InvalidInput unless the mesh has faces, finite coordinates and valid indices.
void validate_mesh(const TriMesh& mesh);

/// Axis-aligned bounding box diagonal length (0 for an empty mesh).
double bounding_box_diagonal(const std::vector<Vec3>& points);
/// The same over the points the faces use (0 without faces); indices must be valid.
double used_bounding_box_diagonal(const TriMesh& mesh);

} // namespace srmesh
