#include "progress.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace srmesh
{
namespace cli
{

bool progress_wanted(bool quiet)
{
  return !quiet && ::isatty(STDERR_FILENO);
}

namespace
{
void on_progress(vtkObject*, unsigned long, void* client, void* call)
{
  static_cast<ProgressBar*>(client)->show(call ? *static_cast<double*>(call) : 0.0);
}
} // namespace

ProgressBar::ProgressBar(vtkAlgorithm* algorithm, const std::string& label, bool enabled)
  : algorithm_(algorithm)
  , label_(label)
  , enabled_(enabled)
{
  if (!enabled_)
  {
    return;
  }
  auto cb = vtkCallbackCommand::New();
  cb->SetCallback(&on_progress);
  cb->SetClientData(this);
  tag_ = algorithm_->AddObserver(vtkCommand::ProgressEvent, cb);
  cb->Delete();
}

ProgressBar::ProgressBar(const std::string& label, bool enabled)
  : algorithm_(nullptr)
  , label_(label)
  , enabled_(enabled)
{
}

void ProgressBar::set_label(const std::string& label)
{
  if (label != label_)
  {
    label_ = label;
    last_percent_ = -1;
  }
}

ProgressBar::~ProgressBar()
{
  if (!enabled_)
  {
    return;
  }
  if (algorithm_)
  {
    algorithm_->RemoveObserver(tag_);
  }
  if (last_percent_ >= 0)
  {
    show(1.0);
    std::fputc('\n', stderr);
  }
}

void ProgressBar::show(double fraction)
{
  if (!enabled_)
  {
    return;
  }
  const int percent = static_cast<int>(100 * std::min(1.0, std::max(0.0, fraction)));
  if (percent == last_percent_)
  {
    return;
  }
  last_percent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%-14s [%s%s] %3d%%", label_.c_str(), std::string(filled, '#').c_str(),
    std::string(kWidth - filled, '.').c_str(), percent);
  std::fflush(stderr);
}

} // namespace cli
} // namespace srmesh
