#include "cli.h"

#include "io/off.h"

#include <vtkAlgorithm.h>
#include <vtkLogger.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace srmesh
{
namespace cli
{

// ---------------------------------------------------------------------------------------------
Args::Args(const std::string& command, int argc, char** argv, const std::vector<std::string>& flags)
  : command_(command)
{
  for (int i = 1; i < argc; ++i)
  {
    std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      help_ = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2), value;
      const auto eq = name.find('=');
      const bool is_flag = std::find(flags.begin(), flags.end(), name) != flags.end();
      if (eq != std::string::npos)
      {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      else if (!is_flag)
      {
        if (i + 1 >= argc)
        {
          throw usage_error("option --" + name + " needs a value");
        }
        value = argv[++i];
      }
      if (is_flag)
      {
        flags_[name] = true;
      }
      else
      {
        options_[name] = value;
      }
      continue;
    }
    if (a == "-o")
    {
      if (i + 1 >= argc)
      {
        throw usage_error("option -o needs a value");
      }
      options_["output"] = argv[++i];
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])))
    {
      throw usage_error("unknown option '" + a + "' (see srmesh " + command_ + " --help)");
    }
    positionals_.push_back(a);
  }
}

void Args::expect_positionals(std::size_t n, const std::string& what) const
{
  if (positionals_.size() != n)
  {
    throw usage_error("expected " + what + " (see srmesh " + command_ + " --help)");
  }
}

bool Args::has(const std::string& name) const
{
  read_[name] = true;
  return options_.count(name) || flags_.count(name);
}

std::string Args::get(const std::string& name, const std::string& fallback)
{
  read_[name] = true;
  auto it = options_.find(name);
  return it == options_.end() ? fallback : it->second;
}

std::string Args::require(const std::string& name)
{
  read_[name] = true;
  auto it = options_.find(name);
  if (it == options_.end() || it->second.empty())
  {
    throw usage_error(std::string("missing ") + (name == "output" ? "-o OUTPUT" : "--" + name) +
      " (see srmesh " + command_ + " --help)");
  }
  return it->second;
}

long Args::get_int(const std::string& name, long fallback, long min, long max)
{
  read_[name] = true;
  auto it = options_.find(name);
  if (it == options_.end())
  {
    return fallback;
  }
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno == ERANGE)
  {
    throw usage_error("--" + name + " must be an integer, got '" + it->second + "'");
  }
  if (v < min || v > max)
  {
    throw usage_error("--" + name + " must be in [" + std::to_string(min) + ", " +
      std::to_string(max) + "], got " + it->second);
  }
  return v;
}

double Args::get_double(const std::string& name, double fallback, double min, double max)
{
  read_[name] = true;
  auto it = options_.find(name);
  if (it == options_.end())
  {
    return fallback;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v))
  {
    throw usage_error("--" + name + " must be a number, got '" + it->second + "'");
  }
  if (v < min || v > max)
  {
    throw usage_error("--" + name + " must be in [" + std::to_string(min) + ", " +
      std::to_string(max) + "], got " + it->second);
  }
  return v;
}

bool Args::flag(const std::string& name)
{
  read_[name] = true;
  return flags_.count(name) > 0;
}

void Args::finish() const
{
  for (const auto& o : options_)
  {
    if (!read_.count(o.first))
    {
      throw usage_error("unknown option --" + o.first + " (see srmesh " + command_ + " --help)");
    }
  }
  for (const auto& f : flags_)
  {
    if (!read_.count(f.first))
    {
      throw usage_error("unknown option --" + f.first + " (see srmesh " + command_ + " --help)");
    }
  }
}

// ---------------------------------------------------------------------------------------------
namespace
{
std::string extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Collects the last error message a VTK object reports.
struct ErrorCatcher
{
  std::string message;
  bool error = false;
  static void callback(vtkObject*, unsigned long, void* client, void* call)
  {
    auto* self = static_cast<ErrorCatcher*>(client);
    self->error = true;
    std::string m = call ? static_cast<const char*>(call) : "unknown error";
    // vtkErrorMacro text: "ERROR: In file, line N\nvtkClass (0x...): message\n\n"
    const auto close = m.find("): ");
    if (close != std::string::npos)
    {
      m = m.substr(close + 3);
    }
    while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
    {
      m.pop_back();
    }
    std::replace(m.begin(), m.end(), '\n', ' ');
    if (self->message.empty())
    {
      self->message = m;
    }
  }
};

void watch(vtkObject* object, ErrorCatcher& catcher)
{
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(&ErrorCatcher::callback);
  cb->SetClientData(&catcher);
  object->AddObserver(vtkCommand::ErrorEvent, cb);
  object->AddObserver(vtkCommand::WarningEvent, vtkSmartPointer<vtkCallbackCommand>::New());
}

// vtkOBJReader 9.1 parses "nan" and "inf" as 0: scan the vertex lines ourselves.
void check_obj_coordinates(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  long index = 0;
  while (std::getline(in, line))
  {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t'))
    {
      continue;
    }
    const char* p = line.c_str() + 2;
    for (int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p)
      {
        break; // malformed: left to the reader
      }
      if (!std::isfinite(x))
      {
        throw input_error("'" + path + "': point " + std::to_string(index) +
          " has a non-finite coordinate");
      }
      p = end;
    }
    ++index;
  }
}

vtkSmartPointer<vtkPolyData> read_off_as_polydata(const std::string& path)
{
  TriMesh mesh;
  try
  {
    mesh = read_off(path);
  }
  catch (const Error& e)
  {
    throw input_error(e.what());
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Vec3& p : mesh.points)
  {
    points->InsertNextPoint(p.data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (const Face& f : mesh.faces)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}
} // namespace

vtkSmartPointer<vtkPolyData> read_mesh(const std::string& path)
{
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
    {
      throw input_error("cannot read '" + path + "': " + std::strerror(errno));
    }
    char c;
    if (!probe.get(c))
    {
      throw input_error("'" + path + "' is empty");
    }
    // vtkPLYReader reports a file without the PLY magic only through a generic warning.
    char magic[3] = { c, 0, 0 };
    probe.read(magic + 1, 2);
    if (extension(path) == "ply" && std::string(magic, 3) != "ply")
    {
      throw input_error("cannot read '" + path + "': not a PLY file (no 'ply' header)");
    }
  }
  const std::string ext = extension(path);
  vtkSmartPointer<vtkPolyData> raw;
  ErrorCatcher catcher;
  auto read_with = [&](auto reader) {
    watch(reader, catcher);
    reader->SetFileName(path.c_str());
    reader->Update();
    raw = reader->GetOutput();
  };
  if (ext == "ply")
  {
    read_with(vtkSmartPointer<vtkPLYReader>::New());
  }
  else if (ext == "obj")
  {
    check_obj_coordinates(path);
    read_with(vtkSmartPointer<vtkOBJReader>::New());
  }
  else if (ext == "stl")
  {
    read_with(vtkSmartPointer<vtkSTLReader>::New());
  }
  else if (ext == "vtp")
  {
    read_with(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  }
  else if (ext == "vtk")
  {
    read_with(vtkSmartPointer<vtkPolyDataReader>::New());
  }
  else if (ext == "off")
  {
    raw = read_off_as_polydata(path);
  }
  else
  {
    throw input_error("'" + path +
      "': unknown mesh format (expected .ply, .obj, .stl, .vtp, .vtk or .off)");
  }
  if (catcher.error)
  {
    throw input_error("cannot read '" + path + "': " + catcher.message);
  }
  if (!raw || raw->GetNumberOfPoints() == 0 || raw->GetNumberOfPolys() + raw->GetNumberOfStrips() == 0)
  {
    throw input_error("'" + path + "' holds no triangles (empty mesh)");
  }
  for (vtkIdType i = 0; i < raw->GetNumberOfPoints(); ++i)
  {
    double p[3];
    raw->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw input_error("'" + path + "': point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  // Polygons and strips become triangles; lines and vertices are dropped.
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputData(raw);
  tri->PassLinesOff();
  tri->PassVertsOff();
  tri->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(tri->GetOutput());
  if (out->GetNumberOfPolys() == 0)
  {
    throw input_error("'" + path + "' holds no triangles (empty mesh)");
  }
  return out;
}

void write_mesh(vtkPolyData* mesh, const std::string& path)
{
  const std::string ext = extension(path);
  // The temporary keeps the extension: some writers look at it.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid()) + "." + ext;
  ErrorCatcher catcher;
  bool ok = true;
  auto write_with = [&](auto writer) {
    watch(writer, catcher);
    writer->SetInputData(mesh);
    writer->SetFileName(tmp.c_str());
    ok = writer->Write() == 1;
  };
  if (ext == "vtp")
  {
    auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    w->SetDataModeToBinary();
    write_with(w);
  }
  else if (ext == "ply")
  {
    auto w = vtkSmartPointer<vtkPLYWriter>::New();
    w->SetFileTypeToBinary();
    write_with(w);
  }
  else if (ext == "obj")
  {
    write_with(vtkSmartPointer<vtkOBJWriter>::New());
  }
  else if (ext == "stl")
  {
    auto w = vtkSmartPointer<vtkSTLWriter>::New();
    w->SetFileTypeToBinary();
    write_with(w);
  }
  else if (ext == "vtk")
  {
    auto w = vtkSmartPointer<vtkPolyDataWriter>::New();
    w->SetFileTypeToBinary();
    write_with(w);
  }
  else
  {
    throw usage_error("'" + path + "': unknown output format (expected .vtp, .ply, .obj, .stl or .vtk)");
  }
  if (!ok || catcher.error)
  {
    std::remove(tmp.c_str());
    throw processing_error("cannot write '" + path + "'" +
      (catcher.message.empty() ? std::string() : ": " + catcher.message));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw processing_error("cannot write '" + path + "': " + why);
  }
}

namespace
{
// Discards the text of messages no observer took.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
};
vtkStandardNewMacro(QuietOutputWindow);
} // namespace

void quiet_vtk_output()
{
  auto w = vtkSmartPointer<QuietOutputWindow>::New();
  vtkOutputWindow::SetInstance(w);
  // VTK's executives also log through vtkLogger ("... returned failure for request").
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

void run(vtkAlgorithm* algorithm, ExitCode code)
{
  ErrorCatcher catcher;
  watch(algorithm, catcher);
  algorithm->Update();
  if (catcher.error)
  {
    throw Failure(code, catcher.message);
  }
}

// ---------------------------------------------------------------------------------------------
namespace
{
std::vector<Command>& registry()
{
  static std::vector<Command> r;
  return r;
}
} // namespace

Registrar::Registrar(const Command& c)
{
  auto& r = registry();
  r.push_back(c);
  std::sort(r.begin(), r.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
}

const std::vector<Command>& commands()
{
  return registry();
}

} // namespace cli
} // namespace srmesh
