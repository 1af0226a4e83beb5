// Figure-10-style histogram of triangle quality for several remeshers, rendered offscreen.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace srmesh
{
namespace cli
{

struct HistogramSeries
{
  std::string name;
  std::vector<double> values; ///< one value per triangle, in [0, 1]
};

/// Renders the distributions of `series` (percent of triangles per bin of width 1/bins over
/// [0,1]) as one line per method into `png` (width x height). Needs an X server (xvfb-run).
/// Throws std::runtime_error when the PNG cannot be written.
void render_quality_histogram(const std::vector<HistogramSeries>& series, const std::string& png,
  int bins = 20, int width = 900, int height = 600, const std::string& title = "");

/// Percent of values in each of `bins` equal bins over [0, 1] (values outside are clamped).
std::vector<double> histogram_percent(const std::vector<double>& values, int bins);

} // namespace cli
} // namespace srmesh
