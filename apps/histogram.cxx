#include "histogram.h"

#include "render.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkFloatArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace srmesh
{
namespace cli
{

std::vector<double> histogram_percent(const std::vector<double>& values, int bins)
{
  std::vector<double> h(std::max(1, bins), 0.0);
  for (double v : values)
  {
    const int b = std::clamp(static_cast<int>(v * bins), 0, bins - 1);
    h[b] += 1.0;
  }
  if (!values.empty())
  {
    for (double& x : h)
    {
      x *= 100.0 / values.size();
    }
  }
  return h;
}

void render_quality_histogram(const std::vector<HistogramSeries>& series, const std::string& png,
  int bins, int width, int height, const std::string& title)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto x = vtkSmartPointer<vtkFloatArray>::New();
  x->SetName("Q");
  table->AddColumn(x);
  for (const auto& s : series)
  {
    auto col = vtkSmartPointer<vtkFloatArray>::New();
    col->SetName(s.name.c_str());
    table->AddColumn(col);
  }
  table->SetNumberOfRows(bins);
  std::vector<std::vector<double>> h;
  for (const auto& s : series)
  {
    h.push_back(histogram_percent(s.values, bins));
  }
  for (int b = 0; b < bins; ++b)
  {
    table->SetValue(b, 0, (b + 0.5) / bins);
    for (std::size_t k = 0; k < series.size(); ++k)
    {
      table->SetValue(b, static_cast<vtkIdType>(k + 1), h[k][b]);
    }
  }
  auto view = vtkSmartPointer<vtkContextView>::New();
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1, 1, 1);
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  view->GetScene()->AddItem(chart);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->SetTitle(title.empty() ? "Triangle quality Q = (6/sqrt(3)) r / h" : title);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("triangle quality Q");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("% of triangles");
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0, 1);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  const unsigned char colors[][3] = { { 214, 39, 40 }, { 31, 119, 180 }, { 44, 160, 44 },
    { 255, 127, 14 }, { 148, 103, 189 }, { 140, 86, 75 } };
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, static_cast<vtkIdType>(k + 1));
    const unsigned char* c = colors[k % 6];
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(3.0);
  }
  view->GetRenderWindow()->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  write_png(grab->GetOutputPort(), png);
}

} // namespace cli
} // namespace srmesh
