// Offscreen rendering of a mesh to a PNG with a fixed camera (shared by `srmesh render`,
// `remesh --render`, `compare --histogram` and the image regression tests).
#pragma once

#include <string>

class vtkAlgorithmOutput;
class vtkPolyData;
class vtkRenderWindow;

namespace srmesh
{
namespace cli
{

struct RenderOptions
{
  /// Point or cell array to colour by (point data is searched first); empty = plain grey.
  std::string array;
  /// Draw the triangle edges over the surface.
  bool edges = false;
  int width = 800;
  int height = 600;
  /// Colour range: the array's [clip_percent, 100 - clip_percent] percentiles (0 = full range),
  /// unless range_min < range_max, which is then used as it is.
  double clip_percent = 0.0;
  double range_min = 0.0, range_max = 0.0;
  /// Title of the colour bar (default: the array name).
  std::string bar_title;
};

/// Renders `mesh` offscreen (fixed size, no multisampling, camera looking along a fixed
/// direction and fitted to the bounds, white background, headlight) and writes `png`.
/// Throws Failure: input error when the array does not exist, processing error when there is
/// no X display (run under `xvfb-run -a`: Debian's VTK has no OSMesa/EGL) or the PNG cannot be
/// written.
void render_to_png(vtkPolyData* mesh, const RenderOptions& options, const std::string& png);

/// Encodes the image at `image` as PNG in memory and writes it to `png` through
/// write_output_file() (checked writes, renamed into place). Processing error on failure.
void write_png(vtkAlgorithmOutput* image, const std::string& png);

} // namespace cli
} // namespace srmesh
