// A progress bar on stderr fed by a VTK filter's ProgressEvent.
#pragma once

#include <string>

class vtkAlgorithm;

namespace srmesh
{
namespace cli
{

/// Shows "label [#####.....]  45%" on stderr while `algorithm` runs, when enabled and stderr is
/// a terminal. Attach before Update(); the bar is finished when the object is destroyed.
class ProgressBar
{
public:
  ProgressBar(vtkAlgorithm* algorithm, const std::string& label, bool enabled);
  /// A bar fed by show() only.
  ProgressBar(const std::string& label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void show(double fraction);
  /// Shows `label` from the next show() on.
  void set_label(const std::string& label);

private:
  vtkAlgorithm* algorithm_;
  std::string label_;
  bool enabled_;
  unsigned long tag_ = 0;
  int last_percent_ = -1;
};

/// True when progress bars should be drawn: not quiet and stderr is a terminal.
bool progress_wanted(bool quiet);

} // namespace cli
} // namespace srmesh
