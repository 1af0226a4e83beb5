#include "cli.h"

#include "io/obj.h"
#include "io/off.h"
#include "io/ply.h"
#include "io/stl.h"
#include "io/vtk_legacy.h"
#include "mesh/coordinate_range.h"
#include "vtkSRMeshConvertInternal.h"

#include <vtkAlgorithm.h>
#include <vtkLogger.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "mesh/topology.h"

namespace srmesh
{
namespace cli
{
namespace
{
// Every path this run may write: claimed outputs and -o/--output values seen while parsing.
std::vector<std::string>& output_paths()
{
  static std::vector<std::string> paths;
  return paths;
}

} // namespace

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
        // A missing value (end of the line, or the next word is an option) is reported by the
        // getter, or as an unknown option by finish(): the rest of the line, -o included, is
        // still parsed.
        const std::string next = i + 1 < argc ? argv[i + 1] : "";
        if (i + 1 >= argc || next == "-o" || (next.size() > 2 && next.compare(0, 2, "--") == 0))
        {
          missing_[name] = true;
        }
        else
        {
          value = argv[++i];
        }
      }
      if (is_flag)
      {
        flags_[name] = true;
      }
      else
      {
        if (name == "output")
        {
          output_paths().push_back(value);
        }
        if (name == "ref")
        {
          note_input(value); // stats --ref: an input no output may overwrite
        }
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
      output_paths().push_back(options_["output"]);
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])))
    {
      throw usage_error("unknown option '" + a + "' (see srmesh " + command_ + " --help)");
    }
    positionals_.push_back(a);
    note_input(a);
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

void Args::check_value(const std::string& name) const
{
  if (missing_.count(name))
  {
    throw usage_error("option --" + name + " needs a value");
  }
}

std::string Args::get(const std::string& name, const std::string& fallback)
{
  read_[name] = true;
  check_value(name);
  auto it = options_.find(name);
  return it == options_.end() ? fallback : it->second;
}

std::string Args::require(const std::string& name)
{
  read_[name] = true;
  check_value(name);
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
  check_value(name);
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
  check_value(name);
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

// Polygons and triangle strips of more points are refused (see finish_mesh).
constexpr vtkIdType kMaxPolygonPoints = 1000;

// vtkXMLPolyDataReader 9.1 trusts the sizes a .vtp declares: the Piece's NumberOfPoints and
// cell counts are allocated before any data is read, and a compressed array's header (number
// of blocks, block sizes) is allocated as it says (found by fuzzing: a header of 2^32 blocks
// took minutes and gigabytes). Checked here against the bytes the file has: every count at most
// what the file could hold (1100 times its size when compressed: zlib's ratio is at most 1032),
// every array header (inline base64 or appended, raw or base64) no larger than its data.
void check_vtp_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& why) {
    return input_error("cannot read '" + path + "': " + why);
  };
  // The value of attribute `name` in the tag starting at `tag` ("" when absent).
  const auto attribute = [&](std::size_t tag, const std::string& name) {
    const std::size_t close = text.find('>', tag);
    std::size_t at = tag;
    while (true)
    {
      at = text.find(name + "=\"", at);
      if (at == std::string::npos || at > close)
      {
        return std::string();
      }
      if (std::isspace(static_cast<unsigned char>(text[at - 1])))
      {
        break;
      }
      ++at;
    }
    const std::size_t start = at + name.size() + 2;
    const std::size_t end = text.find('"', start);
    return end == std::string::npos ? std::string() : text.substr(start, end - start);
  };
  const std::size_t file = text.find("<VTKFile");
  if (file == std::string::npos)
  {
    return; // left to the reader's own error
  }
  const bool compressed = !attribute(file, "compressor").empty();
  const int word = attribute(file, "header_type") == "UInt64" ? 8 : 4;
  const bool big_endian = attribute(file, "byte_order") == "BigEndian";
  const double size = static_cast<double>(text.size());
  const double capacity = compressed ? 1100.0 * size : size;
  for (std::size_t piece = text.find("<Piece"); piece != std::string::npos;
       piece = text.find("<Piece", piece + 1))
  {
    for (const char* name :
      { "NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
    {
      const std::string v = attribute(piece, name);
      char* end = nullptr;
      const double n = v.empty() ? 0.0 : std::strtod(v.c_str(), &end);
      if (!v.empty() && (*end != '\0' || !(n >= 0) || n > capacity))
      {
        throw bad(std::string("the Piece's ") + name + " " + v + " does not fit in the file");
      }
    }
  }
  // Base64 decoding of the header words at `pos` (stops at the first non-base64 character).
  const auto decode = [&](std::size_t pos, std::size_t bytes) {
    static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    unsigned value = 0;
    int bits = 0;
    for (; pos < text.size() && out.size() < bytes; ++pos)
    {
      const std::size_t d = alphabet.find(text[pos]);
      if (d == std::string::npos)
      {
        break;
      }
      value = (value << 6) | static_cast<unsigned>(d);
      bits += 6;
      if (bits >= 8)
      {
        bits -= 8;
        out.push_back(static_cast<char>((value >> bits) & 0xFF));
      }
    }
    return out;
  };
  const auto word_at = [&](const std::string& bytes, std::size_t k) {
    unsigned char b[8] = {};
    std::memcpy(b, bytes.data() + k * word, word);
    if (big_endian)
    {
      std::reverse(b, b + word);
    }
    std::uint64_t v = 0;
    for (int i = word - 1; i >= 0; --i)
    {
      v = (v << 8) | b[i];
    }
    return static_cast<double>(v);
  };
  // A header (when compressed: blocks, block size, last block size, then the compressed size of
  // every block; else the byte count) checked against `available`, the bytes of data it
  // describes at most. `read(n)` gives the first n bytes of the header.
  const auto check_header = [&](const std::function<std::string(std::size_t)>& read,
                              double available) {
    const std::size_t words = compressed ? 3 : 1;
    const std::string header = read(words * word);
    if (header.size() < words * word)
    {
      return; // too short: the reader reports it
    }
    if (!compressed)
    {
      if (word_at(header, 0) > available)
      {
        char t[32];
        std::snprintf(t, sizeof t, "%.0f", word_at(header, 0));
        throw bad(std::string("a DataArray declares ") + t + " bytes, more than the file holds");
      }
      return;
    }
    // The reader allocates a block of `block` bytes (the last one `last`; 0: a full block) to
    // inflate each compressed block into: neither may exceed what zlib can inflate the data
    // to (1032:1 at most).
    const double blocks = word_at(header, 0), block = word_at(header, 1),
                 last = word_at(header, 2);
    if (blocks * word > available || blocks * block > 1100.0 * available + block ||
      block > 1100.0 * available + 65536.0 || last > block)
    {
      // Header words are up to 2^64: printed from the double, never cast to an integer type.
      const auto integer = [](double v) {
        char t[32];
        std::snprintf(t, sizeof t, "%.0f", v);
        return std::string(t);
      };
      throw bad("a compressed DataArray's header declares " + integer(blocks) + " blocks of " +
        integer(block) + " bytes, more than its data can hold");
    }
    // The reader allocates each block's compressed size before it reads the block.
    const std::size_t n = static_cast<std::size_t>(blocks);
    const std::string sizes = read((3 + n) * word);
    if (sizes.size() < (3 + n) * word)
    {
      return; // too short: the reader reports it
    }
    double total = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      total += word_at(sizes, 3 + k);
    }
    if (total > available)
    {
      char t[32];
      std::snprintf(t, sizeof t, "%.0f", total);
      throw bad(std::string("a compressed DataArray's blocks declare ") + t +
        " compressed bytes, more than the file holds");
    }
  };
  const std::size_t appended = text.find("<AppendedData");
  std::size_t appended_start = std::string::npos;
  bool appended_raw = false;
  if (appended != std::string::npos)
  {
    appended_raw = attribute(appended, "encoding") == "raw";
    appended_start = text.find('_', text.find('>', appended));
    if (appended_start != std::string::npos)
    {
      ++appended_start;
    }
  }
  for (std::size_t array = text.find("<DataArray"); array != std::string::npos;
       array = text.find("<DataArray", array + 1))
  {
    const std::string format = attribute(array, "format");
    if (format == "binary")
    {
      std::size_t start = text.find('>', array);
      if (start == std::string::npos)
      {
        return;
      }
      ++start;
      while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start])))
      {
        ++start;
      }
      const std::size_t end = std::min(text.find('<', start), text.size());
      check_header([&](std::size_t bytes) { return decode(start, bytes); },
        0.75 * static_cast<double>(end - start));
    }
    else if (format == "appended" && appended_start != std::string::npos)
    {
      const std::string v = attribute(array, "offset");
      char* e = nullptr;
      const double offset = std::strtod(v.c_str(), &e);
      if (v.empty() || *e != '\0' || !(offset >= 0) ||
        offset >= static_cast<double>(text.size() - appended_start))
      {
        throw bad("a DataArray's offset '" + v + "' is outside the appended data");
      }
      const std::size_t at = appended_start + static_cast<std::size_t>(offset);
      const double left = static_cast<double>(text.size() - at);
      check_header(
        [&](std::size_t bytes) { return appended_raw ? text.substr(at, bytes) : decode(at, bytes); },
        appended_raw ? left : 0.75 * left);
    }
  }
}

// A mesh of srmesh's own readers (src/io/) as vtkPolyData: double points, the four cell kinds.
vtkSmartPointer<vtkPolyData> to_polydata(const PolygonSoup& in)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(in.points.size() / 3));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, &in.points[3 * i]);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  const auto cells = [](const PolyCells& c) {
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(static_cast<vtkIdType>(c.offsets.size()));
    std::copy(c.offsets.begin(), c.offsets.end(), offsets->GetPointer(0));
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(c.connectivity.size()));
    std::copy(c.connectivity.begin(), c.connectivity.end(), connectivity->GetPointer(0));
    auto array = vtkSmartPointer<vtkCellArray>::New();
    array->SetData(offsets, connectivity);
    return array;
  };
  out->SetVerts(cells(in.verts));
  out->SetLines(cells(in.lines));
  out->SetPolys(cells(in.polys));
  out->SetStrips(cells(in.strips));
  return out;
}

// What every format's reading ends with: the points finite and in the supported range, every
// cell's indices in range, polygons of a bounded size, the polygons and strips as triangles.
vtkSmartPointer<vtkPolyData> finish_mesh(vtkPolyData* raw, const std::string& path);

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
  return bridge::to_polydata(mesh);
}
} // namespace

vtkSmartPointer<vtkPolyData> read_mesh(const std::string& path)
{
  {
    // Only regular files: a FIFO or a character device would block the reader forever (or
    // stream without end). Checked with stat, before anything opens the path.
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    {
      throw input_error("cannot read '" + path + "': it is a directory");
    }
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    {
      throw input_error("cannot read '" + path + "': not a regular file (" +
        (S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) ? "a character device"
          : S_ISBLK(st.st_mode) ? "a block device" : S_ISSOCK(st.st_mode) ? "a socket" : "special") +
        ")");
    }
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
  }
  const std::string ext = extension(path);
  if (ext == "ply" || ext == "obj" || ext == "stl" || ext == "vtk")
  {
    std::string bytes;
    try
    {
      bytes = read_whole_file(path);
    }
    catch (const Error& e)
    {
      throw input_error(e.what());
    }
    return parse_mesh(bytes.data(), bytes.size(), ext, path);
  }
  vtkSmartPointer<vtkPolyData> raw;
  ErrorCatcher catcher;
  if (ext == "vtp")
  {
    check_vtp_file(path);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    watch(reader, catcher);
    reader->SetFileName(path.c_str());
    reader->Update();
    raw = reader->GetOutput();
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
  return finish_mesh(raw, path);
}

vtkSmartPointer<vtkPolyData> parse_mesh(
  const char* data, std::size_t size, const std::string& ext, const std::string& name)
{
  PolygonSoup soup;
  try
  {
    if (ext == "ply")
    {
      soup = parse_ply(data, size, name);
    }
    else if (ext == "obj")
    {
      soup = parse_obj(data, size, name);
    }
    else if (ext == "stl")
    {
      soup = parse_stl(data, size, name);
    }
    else if (ext == "vtk")
    {
      soup = parse_vtk_legacy(data, size, name);
    }
    else
    {
      throw input_error("'" + name + "': parse_mesh reads .ply, .obj, .stl and .vtk, not ." + ext);
    }
  }
  catch (const Error& e)
  {
    throw input_error(e.what());
  }
  return finish_mesh(to_polydata(soup), name);
}

namespace
{
vtkSmartPointer<vtkPolyData> finish_mesh(vtkPolyData* raw, const std::string& path)
{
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
  {
    std::vector<Vec3> points(static_cast<std::size_t>(raw->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < raw->GetNumberOfPoints(); ++i)
    {
      raw->GetPoint(i, points[i].data());
    }
    const std::string range = coordinate_range_error(points);
    if (!range.empty())
    {
      throw input_error("'" + path + "': " + range);
    }
  }
  // Every cell's point indices in range, and polygons and strips of a bounded size, before
  // vtkTriangleFilter sees them: it reads through any index it is given (segfault) and its
  // ear-cutting triangulation grows quadratically with the polygon size (20000 random points in
  // one polygon: ~14 s; 1000: 0.04 s).
  {
    const vtkIdType n = raw->GetNumberOfPoints();
    vtkIdType cell = 0;
    for (vtkCellArray* cells : { raw->GetVerts(), raw->GetLines(), raw->GetPolys(), raw->GetStrips() })
    {
      const bool surface = cells == raw->GetPolys() || cells == raw->GetStrips();
      // Offsets from 0 to the connectivity's size, never decreasing (a .vtp can say anything).
      if (!cells->IsValid())
      {
        throw input_error("'" + path + "': the cell offsets are not consistent");
      }
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
      {
        vtkIdType size;
        const vtkIdType* ids;
        it->GetCurrentCell(size, ids);
        if (surface && size > kMaxPolygonPoints)
        {
          throw input_error("'" + path + "': cell " + std::to_string(cell) + " is a polygon of " +
            std::to_string(size) + " points (at most " + std::to_string(kMaxPolygonPoints) +
            " are triangulated)");
        }
        for (vtkIdType k = 0; k < size; ++k)
        {
          if (ids[k] < 0 || ids[k] >= n)
          {
            throw input_error("'" + path + "': cell " + std::to_string(cell) + " refers to point " +
              std::to_string(ids[k]) + " of " + std::to_string(n));
          }
        }
      }
    }
  }
  // Polygons and strips become triangles; lines and vertices are dropped. A mesh of triangles
  // only is what vtkTriangleFilter would return (same points, point, cell and field data, the
  // same cells): it is used as it is.
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (raw->GetNumberOfVerts() == 0 && raw->GetNumberOfLines() == 0 &&
    raw->GetNumberOfStrips() == 0 && raw->GetPolys()->IsHomogeneous() == 3)
  {
    out->ShallowCopy(raw);
  }
  else
  {
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputData(raw);
    tri->PassLinesOff();
    tri->PassVertsOff();
    tri->Update();
    out->ShallowCopy(tri->GetOutput());
  }
  if (out->GetNumberOfPolys() == 0)
  {
    throw input_error("'" + path + "' holds no triangles (empty mesh)");
  }
  return out;
}
} // namespace

TriMesh read_trimesh(const std::string& path)
{
  return bridge::to_trimesh(read_mesh(path), false);
}

namespace
{
// PLY, OBJ and STL are written here: VTK 9.1's writers for them write straight into the file
// and do not report a full disk (a truncated file came out with exit 0), and none of them can
// write into memory. The mesh's polygons are
// written as they are (OBJ) or fan-triangulated (STL); lines and vertices are left out, as
// by VTK's writers. Coordinates keep every digit of their type.
std::string obj_bytes(vtkPolyData* mesh)
{
  std::string out = "# written by srmesh\n";
  char line[160];
  const bool single = mesh->GetPoints() && mesh->GetPoints()->GetDataType() == VTK_FLOAT;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    std::snprintf(line, sizeof line, single ? "v %.9g %.9g %.9g\n" : "v %.17g %.17g %.17g\n",
      p[0], p[1], p[2]);
    out += line;
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    out += 'f';
    for (vtkIdType k = 0; k < n; ++k)
    {
      out += ' ' + std::to_string(ids[k] + 1);
    }
    out += '\n';
  }
  return out;
}

// Binary little-endian PLY as vtkPLYWriter writes it for a mesh without colours, normals or
// texture coordinates: float x, y, z per vertex, a uchar-counted int list per face.
// (vtkPLYWriter 9.1's WriteToOutputString returns an empty string.)
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the PLY and STL writers copy "
                                                         "little-endian values as they are");
std::string ply_bytes(vtkPolyData* mesh, const std::string& path)
{
  const vtkIdType nv = mesh->GetNumberOfPoints(), nf = mesh->GetNumberOfPolys();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by srmesh\n"
                    "element vertex " + std::to_string(nv) +
    "\nproperty float x\nproperty float y\nproperty float z\n"
    "element face " + std::to_string(nf) +
    "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + 12 * nv + 13 * nf);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const float f[3] = { static_cast<float>(p[0]), static_cast<float>(p[1]),
      static_cast<float>(p[2]) };
    out.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n > 255)
    {
      throw processing_error("cannot write '" + path + "': a polygon of more than 255 corners");
    }
    out += static_cast<char>(static_cast<unsigned char>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      const int32_t id = static_cast<int32_t>(ids[k]);
      out.append(reinterpret_cast<const char*>(&id), 4);
    }
  }
  return out;
}

std::string stl_bytes(vtkPolyData* mesh, const std::string& path)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      triangles.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  if (triangles.size() > 0xffffffffu)
  {
    throw processing_error("cannot write '" + path + "': too many triangles for binary STL");
  }
  // Binary STL, little endian: an 80-byte header, the count, then per triangle its unit normal,
  // its three corners (float) and a zero attribute word.
  std::string out(80, ' ');
  out.replace(0, 24, "binary STL by srmesh    ");
  const auto put = [&out](const void* data, std::size_t size) {
    out.append(static_cast<const char*>(data), size);
  };
  const uint32_t count = static_cast<uint32_t>(triangles.size());
  put(&count, 4);
  out.reserve(out.size() + 50 * triangles.size());
  for (const auto& t : triangles)
  {
    double p[3][3];
    for (int c = 0; c < 3; ++c)
    {
      mesh->GetPoint(t[c], p[c]);
    }
    double u[3], v[3], nrm[3];
    for (int d = 0; d < 3; ++d)
    {
      u[d] = p[1][d] - p[0][d];
      v[d] = p[2][d] - p[0][d];
    }
    nrm[0] = u[1] * v[2] - u[2] * v[1];
    nrm[1] = u[2] * v[0] - u[0] * v[2];
    nrm[2] = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    float f[12];
    for (int d = 0; d < 3; ++d)
    {
      f[d] = len > 0 ? static_cast<float>(nrm[d] / len) : 0.0f;
    }
    for (int c = 0; c < 3; ++c)
    {
      for (int d = 0; d < 3; ++d)
      {
        f[3 + 3 * c + d] = static_cast<float>(p[c][d]);
      }
    }
    put(f, sizeof f);
    const uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return out;
}
} // namespace

void write_mesh(vtkPolyData* mesh, const std::string& path)
{
  // Every format is made in memory and written by write_output_file(), which checks every
  // byte reached the disk. The VTK writers write into a string (WriteToOutputString), so none
  // of them ever sees a write error: vtkXMLPolyDataWriter 9.1 frees a bad pointer after one
  // (a crash on a full disk).
  const std::string ext = extension(path);
  ErrorCatcher catcher;
  bool ok = true;
  auto write_with = [&](auto writer) {
    watch(writer, catcher);
    writer->SetInputData(mesh);
    writer->WriteToOutputStringOn();
    ok = writer->Write() == 1;
  };
  std::string bytes;
  if (ext == "vtp")
  {
    auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    w->SetDataModeToBinary();
    write_with(w);
    bytes = w->GetOutputString();
  }
  else if (ext == "ply")
  {
    bytes = ply_bytes(mesh, path);
  }
  else if (ext == "vtk")
  {
    auto w = vtkSmartPointer<vtkPolyDataWriter>::New();
    w->SetFileTypeToBinary();
    write_with(w);
    bytes.assign(w->GetOutputString() ? w->GetOutputString() : "",
      static_cast<std::size_t>(w->GetOutputStringLength()));
  }
  else if (ext == "obj")
  {
    bytes = obj_bytes(mesh);
  }
  else if (ext == "stl")
  {
    bytes = stl_bytes(mesh, path);
  }
  else
  {
    throw usage_error("'" + path + "': unknown output format (expected .vtp, .ply, .obj, .stl or .vtk)");
  }
  if (!ok || catcher.error)
  {
    throw processing_error("cannot write '" + path + "'" +
      (catcher.message.empty() ? std::string() : ": " + catcher.message));
  }
  write_output_file(path, bytes);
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
  // vtkLogger (vtkLog, and the executive's "ERR| ... returned failure for request" in builds
  // where it logs) writes to stderr on its own.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

void claim_output(const std::string& path, const std::vector<std::string>& extensions)
{
  const std::string ext = extension(path);
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
  {
    std::string list;
    for (const auto& e : extensions)
    {
      list += (list.empty() ? "." : ", .") + e;
    }
    throw usage_error("'" + path + "': unknown output format (expected " + list + ")");
  }
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
  {
    throw usage_error("cannot write '" + path + "': it is a directory");
  }
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    throw usage_error("cannot write '" + path + "': directory '" + dir + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0)
  {
    throw usage_error("cannot write '" + path + "': directory '" + dir + "' is not writable");
  }
  const std::string input = input_named_by(path);
  if (!input.empty())
  {
    throw usage_error("cannot write '" + path + "': it is the input '" + input +
      "' (choose another output path)");
  }
  output_paths().push_back(path);
}

std::string discard_outputs()
{
  // Nothing of this run was renamed over an output path (main commits only after success):
  // removing the temporaries is all it takes to leave every existing file as it was.
  discard_held_outputs();
  std::string kept;
  std::vector<std::string> seen;
  for (const std::string& path : output_paths())
  {
    struct stat st;
    if (path.empty() || std::find(seen.begin(), seen.end(), path) != seen.end() ||
      output_committed(path) || !input_named_by(path).empty() || ::stat(path.c_str(), &st) != 0 ||
      !S_ISREG(st.st_mode))
    {
      continue;
    }
    seen.push_back(path);
    kept += (kept.empty() ? "" : ", ") + ("'" + path + "'");
  }
  return kept.empty() ? kept
                      : " (the existing " + kept + (seen.size() > 1 ? " kept as they were)" : " kept as it was)");
}

std::string one_line(const std::string& message)
{
  std::string m;
  m.reserve(message.size());
  for (unsigned char c : message)
  {
    if (c == '\n' || c == '\r' || c == '\t')
    {
      if (!m.empty() && m.back() != ' ')
      {
        m += ' ';
      }
    }
    else
    {
      m += (c < 0x20 || c >= 0x7f) ? '?' : static_cast<char>(c);
    }
  }
  while (!m.empty() && m.back() == ' ')
  {
    m.pop_back();
  }
  if (m.size() > 2000)
  {
    m = m.substr(0, 2000) + "...";
  }
  return m.empty() ? "unknown error" : m;
}

void run(vtkAlgorithm* algorithm, ExitCode code)
{
  ErrorCatcher catcher;
  watch(algorithm, catcher);
  algorithm->Update();
  if (catcher.error)
  {
    // The srmesh filters say why they failed (bridge::error_code): a bad input is exit 3 and a
    // bad parameter exit 2 in every command, as in remesh.
    switch (algorithm->GetErrorCode())
    {
      case bridge::kInvalidInputError: throw input_error(catcher.message);
      case bridge::kInvalidParameterError: throw usage_error(catcher.message);
      default: throw Failure(code, catcher.message);
    }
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
