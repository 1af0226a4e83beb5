#include "render.h"

#include "cli.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <vector>

namespace srmesh
{
namespace cli
{

namespace
{
// Value of tuple i used for colouring: the component for 1-component arrays, else the magnitude.
double colour_value(vtkDataArray* a, vtkIdType i)
{
  const int nc = a->GetNumberOfComponents();
  if (nc == 1)
  {
    return a->GetComponent(i, 0);
  }
  double s = 0.0;
  for (int c = 0; c < nc; ++c)
  {
    const double v = a->GetComponent(i, c);
    s += v * v;
  }
  return std::sqrt(s);
}

void colour_range(vtkDataArray* a, const RenderOptions& o, double range[2])
{
  if (o.range_min < o.range_max)
  {
    range[0] = o.range_min;
    range[1] = o.range_max;
    return;
  }
  std::vector<double> v;
  v.reserve(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const double x = colour_value(a, i);
    if (std::isfinite(x))
    {
      v.push_back(x);
    }
  }
  if (v.empty())
  {
    range[0] = 0.0;
    range[1] = 1.0;
    return;
  }
  std::sort(v.begin(), v.end());
  const double p = std::clamp(o.clip_percent, 0.0, 49.0) / 100.0;
  const std::size_t lo = static_cast<std::size_t>(std::floor(p * (v.size() - 1)));
  const std::size_t hi = static_cast<std::size_t>(std::ceil((1.0 - p) * (v.size() - 1)));
  range[0] = v[lo];
  range[1] = v[hi];
  if (!(range[0] < range[1]))
  {
    // A constant array: widen so the colour map is defined.
    const double pad = std::max(1e-12, std::abs(range[0]) * 1e-6);
    range[0] -= pad;
    range[1] += pad;
  }
}
} // namespace

void write_png(vtkAlgorithmOutput* image, const std::string& png)
{
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputConnection(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0)
  {
    throw processing_error("cannot write '" + png + "': PNG encoding failed");
  }
  write_output_file(png, bytes->GetPointer(0), static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

void render_to_png(vtkPolyData* mesh, const RenderOptions& options, const std::string& png)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw input_error("nothing to render (empty mesh)");
  }
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
  {
    throw usage_error("the image size must be within 16x16 .. 8192x8192, got " +
      std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw processing_error("rendering needs an X display (DISPLAY is not set): run under "
                           "'xvfb-run -a' (Debian's VTK has no OSMesa/EGL)");
  }

  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* prop = actor->GetProperty();
  prop->SetColor(0.78, 0.80, 0.84);
  prop->SetAmbient(0.15);
  prop->SetDiffuse(0.85);
  prop->SetSpecular(0.0);
  if (options.edges)
  {
    prop->EdgeVisibilityOn();
    prop->SetEdgeColor(0.1, 0.1, 0.15);
    prop->SetLineWidth(1.0);
  }

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);

  if (!options.array.empty())
  {
    vtkDataArray* a = mesh->GetPointData()->GetArray(options.array.c_str());
    bool on_points = a != nullptr;
    if (!a)
    {
      a = mesh->GetCellData()->GetArray(options.array.c_str());
    }
    if (!a)
    {
      throw input_error("the mesh has no numeric point or cell array '" + options.array + "'");
    }
    double range[2];
    colour_range(a, options, range);
    auto lut = vtkSmartPointer<vtkLookupTable>::New();
    lut->SetHueRange(0.667, 0.0); // blue (low) to red (high)
    lut->SetNumberOfTableValues(256);
    lut->SetTableRange(range);
    if (a->GetNumberOfComponents() > 1)
    {
      lut->SetVectorModeToMagnitude();
    }
    lut->Build();
    mapper->SetLookupTable(lut);
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
    if (on_points)
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    else
    {
      mapper->SetScalarModeToUseCellFieldData();
    }
    mapper->SelectColorArray(options.array.c_str());
    mapper->SetColorModeToMapScalars();

    auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(lut);
    bar->SetTitle((options.bar_title.empty() ? options.array : options.bar_title).c_str());
    // Evenly spaced labels with rounding noise snapped to 0 (no "2.2e-16" for zero).
    auto labels = vtkSmartPointer<vtkDoubleArray>::New();
    for (int k = 0; k < 5; ++k)
    {
      double v = range[0] + (range[1] - range[0]) * k / 4.0;
      if (std::abs(v) < 1e-9 * (range[1] - range[0]))
      {
        v = 0.0;
      }
      labels->InsertNextValue(v);
    }
    bar->SetUseCustomLabels(true);
    bar->SetCustomLabels(labels);
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%-#8.3g");
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->GetPositionCoordinate()->SetValue(0.80, 0.1);
    bar->SetWidth(0.12);
    bar->SetHeight(0.8);
    for (vtkTextProperty* t : { bar->GetTitleTextProperty(), bar->GetLabelTextProperty() })
    {
      t->SetColor(0.0, 0.0, 0.0);
      t->SetFontFamilyToArial();
      t->BoldOff();
      t->ItalicOff();
      t->ShadowOff();
    }
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(std::max(10, options.height / 40));
    bar->GetLabelTextProperty()->SetFontSize(std::max(9, options.height / 50));
    renderer->AddViewProp(bar);
  }

  // Fixed camera: look at the centre from a fixed oblique direction, +y up, fitted to the bounds.
  double bounds[6];
  mesh->GetBounds(bounds);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.45, 0.35, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera(bounds); // fits the bounding sphere: zoom in a little
  camera->Zoom(options.array.empty() ? 1.3 : 1.15);
  if (!options.array.empty())
  {
    // Move the model left of the colour bar.
    double fp[3], pos[3];
    camera->GetFocalPoint(fp);
    camera->GetPosition(pos);
    double right[3];
    const double* vu = camera->GetViewUp();
    const double* dop = camera->GetDirectionOfProjection();
    right[0] = dop[1] * vu[2] - dop[2] * vu[1];
    right[1] = dop[2] * vu[0] - dop[0] * vu[2];
    right[2] = dop[0] * vu[1] - dop[1] * vu[0];
    const double dist = camera->GetDistance();
    const double half_height = dist * std::tan(camera->GetViewAngle() * M_PI / 360.0);
    const double shift = 0.12 * half_height * options.width / options.height;
    for (int k = 0; k < 3; ++k)
    {
      fp[k] += shift * right[k];
      pos[k] += shift * right[k];
    }
    camera->SetFocalPoint(fp);
    camera->SetPosition(pos);
  }
  renderer->ResetCameraClippingRange(bounds);

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);
  window->Render();

  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();

  write_png(grab->GetOutputPort(), png);
}

} // namespace cli
} // namespace srmesh
