#include "io/vtk_legacy.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstring>

namespace srmesh
{
namespace
{
// A cursor over the whole file. Keywords and ASCII values are whitespace-separated words;
// BINARY values are big-endian and start after the end of their keyword line.
class Cursor
{
public:
  Cursor(const char* data, std::size_t size, const std::string& name)
    : data_(data)
    , size_(size)
    , name_(name)
  {
  }

  InvalidInput bad(const std::string& why) const
  {
    return InvalidInput("cannot read '" + name_ + "': " + why);
  }
  bool at_end()
  {
    skip_space();
    return pos_ >= size_;
  }
  std::size_t left() const { return size_ - pos_; }
  bool exhausted() const { return pos_ >= size_; }
  // The next word ("" at the end of the file).
  std::string word()
  {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < size_ && !std::isspace(static_cast<unsigned char>(data_[pos_])))
    {
      ++pos_;
    }
    return std::string(data_ + start, pos_ - start);
  }
  // The rest of the current line, without the line break; moves past it.
  std::string line()
  {
    const std::size_t start = pos_;
    while (pos_ < size_ && data_[pos_] != '\n')
    {
      ++pos_;
    }
    std::string l(data_ + start, pos_ - start);
    if (pos_ < size_)
    {
      ++pos_;
    }
    if (!l.empty() && l.back() == '\r')
    {
      l.pop_back();
    }
    return l;
  }
  const unsigned char* take(std::size_t n)
  {
    const auto* p = reinterpret_cast<const unsigned char*>(data_ + pos_);
    pos_ += n;
    return p;
  }

private:
  void skip_space()
  {
    while (pos_ < size_ && std::isspace(static_cast<unsigned char>(data_[pos_])))
    {
      ++pos_;
    }
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string name_;
};

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

struct Type
{
  int size = 0; // bytes in BINARY files
  bool is_float = false, is_signed = true;
};

bool type_of(const std::string& t, Type& type)
{
  const std::string n = lower(t);
  if (n == "char") type = { 1, false, true };
  else if (n == "unsigned_char") type = { 1, false, false };
  else if (n == "short") type = { 2, false, true };
  else if (n == "unsigned_short") type = { 2, false, false };
  else if (n == "int") type = { 4, false, true };
  else if (n == "unsigned_int") type = { 4, false, false };
  else if (n == "long" || n == "vtktypeint64" || n == "vtkidtype") type = { 8, false, true };
  else if (n == "unsigned_long" || n == "vtktypeuint64") type = { 8, false, false };
  else if (n == "float") type = { 4, true, true };
  else if (n == "double") type = { 8, true, true };
  else return false;
  return true;
}

class Reader
{
public:
  Reader(const char* data, std::size_t size, const std::string& name)
    : in_(data, size, name)
  {
  }

  PolygonSoup read()
  {
    const std::string version = in_.line();
    const std::string magic = "# vtk DataFile Version";
    if (version.compare(0, magic.size(), magic) != 0)
    {
      throw in_.bad("not a legacy VTK file (no '# vtk DataFile Version' line)");
    }
    const double number = std::atof(version.c_str() + magic.size());
    new_cells_ = number >= 5.0;
    in_.line(); // the title
    const std::string format = lower(in_.word());
    if (format != "ascii" && format != "binary")
    {
      throw in_.bad("expected ASCII or BINARY, got '" + format + "'");
    }
    binary_ = format == "binary";
    if (lower(in_.word()) != "dataset")
    {
      throw in_.bad("expected DATASET POLYDATA");
    }
    const std::string dataset = in_.word();
    if (lower(dataset) != "polydata")
    {
      throw in_.bad("DATASET " + dataset + " is not POLYDATA");
    }
    bool have_points = false;
    while (!in_.at_end())
    {
      const std::string key = lower(in_.word());
      if (key == "points")
      {
        const std::int64_t n = count("POINTS");
        Type type;
        const std::string t = in_.word();
        if (!type_of(t, type))
        {
          throw in_.bad("unsupported POINTS type '" + t + "'");
        }
        values(3 * n, type, "POINTS", out_.points);
        have_points = true;
      }
      else if (key == "vertices" || key == "lines" || key == "polygons" ||
        key == "triangle_strips")
      {
        PolyCells& cells = key == "vertices" ? out_.verts
          : key == "lines"                   ? out_.lines
          : key == "polygons"                ? out_.polys
                                             : out_.strips;
        read_cells(cells, key);
      }
      else if (key == "metadata")
      {
        skip_metadata();
      }
      else if (key == "field")
      {
        skip_field();
      }
      else if (key == "point_data" || key == "cell_data")
      {
        break; // arrays: not part of the geometry
      }
      else
      {
        throw in_.bad("unexpected '" + key + "' in a POLYDATA file");
      }
    }
    if (!have_points)
    {
      throw in_.bad("no POINTS");
    }
    const auto n = static_cast<std::int64_t>(out_.points.size() / 3);
    for (const PolyCells* cells : { &out_.verts, &out_.lines, &out_.polys, &out_.strips })
    {
      for (std::size_t c = 0; c < cells->size(); ++c)
      {
        for (std::int64_t k = cells->offsets[c]; k < cells->offsets[c + 1]; ++k)
        {
          const std::int64_t id = cells->connectivity[k];
          if (id < 0 || id >= n)
          {
            throw in_.bad("cell " + std::to_string(c) + " refers to point " +
              std::to_string(id) + " of " + std::to_string(n));
          }
        }
      }
    }
    return std::move(out_);
  }

private:
  // A non-negative count, at most what the rest of the file can hold.
  std::int64_t count(const std::string& what)
  {
    const std::string w = in_.word();
    char* end = nullptr;
    errno = 0;
    const long long n = std::strtoll(w.c_str(), &end, 10);
    if (w.empty() || *end != '\0' || n < 0 || errno != 0 ||
      static_cast<unsigned long long>(n) > in_.left())
    {
      throw in_.bad("bad " + what + " count '" + w + "'");
    }
    return n;
  }

  // `n` values of `type` into `out` (as doubles or integers), each checked.
  template <typename T>
  void values(std::int64_t n, const Type& type, const std::string& what, std::vector<T>& out)
  {
    // Every ASCII value needs a character and a separator; every binary one its bytes.
    const std::size_t need = binary_ ? static_cast<std::size_t>(type.size) : 2;
    if (static_cast<std::size_t>(n) > (in_.left() + 1) / need)
    {
      throw in_.bad("the file ends early (" + what + ": " + std::to_string(n) +
        " values do not fit in the " + std::to_string(in_.left()) + " bytes left)");
    }
    out.clear();
    out.reserve(static_cast<std::size_t>(n));
    if (binary_)
    {
      in_.line(); // binary data starts after the keyword line
      if (static_cast<std::size_t>(n) * type.size > in_.left())
      {
        throw in_.bad("the file ends early (" + what + ")");
      }
      const unsigned char* p = in_.take(static_cast<std::size_t>(n) * type.size);
      for (std::int64_t i = 0; i < n; ++i, p += type.size)
      {
        out.push_back(static_cast<T>(decode(p, type)));
      }
      return;
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      const std::string w = in_.word();
      if (w.empty())
      {
        throw in_.bad("the file ends early (" + what + " value " + std::to_string(i) + " of " +
          std::to_string(n) + ")");
      }
      char* end = nullptr;
      if (type.is_float)
      {
        // float values as float (strtof, what vtkDataReader's stream >> float gives), so the
        // points are the ones vtkPolyDataReader read.
        const double v = type.size == 4 ? double(std::strtof(w.c_str(), &end))
                                        : std::strtod(w.c_str(), &end);
        if (*end != '\0')
        {
          throw in_.bad("bad number '" + w + "' in " + what);
        }
        out.push_back(static_cast<T>(v));
      }
      else
      {
        errno = 0;
        const long long v = std::strtoll(w.c_str(), &end, 10);
        if (*end != '\0' || errno != 0)
        {
          throw in_.bad("bad integer '" + w + "' in " + what);
        }
        out.push_back(static_cast<T>(v));
      }
    }
  }

  static double decode(const unsigned char* b, const Type& type)
  {
    unsigned char v[8];
    std::reverse_copy(b, b + type.size, v); // big-endian to this (little-endian) machine
    switch (type.size)
    {
      case 1: return type.is_signed ? double(static_cast<signed char>(v[0])) : double(v[0]);
      case 2:
      {
        int16_t s;
        uint16_t u;
        std::memcpy(&s, v, 2);
        std::memcpy(&u, v, 2);
        return type.is_signed ? s : u;
      }
      case 4:
      {
        if (type.is_float)
        {
          float f;
          std::memcpy(&f, v, 4);
          return f;
        }
        int32_t s;
        uint32_t u;
        std::memcpy(&s, v, 4);
        std::memcpy(&u, v, 4);
        return type.is_signed ? double(s) : double(u);
      }
      default:
      {
        if (type.is_float)
        {
          double d;
          std::memcpy(&d, v, 8);
          return d;
        }
        int64_t s;
        uint64_t u;
        std::memcpy(&s, v, 8);
        std::memcpy(&u, v, 8);
        // Indices beyond 2^62 are out of range anyway; keep them negative or huge.
        return type.is_signed ? double(s) : double(std::min<uint64_t>(u, uint64_t(1) << 62));
      }
    }
  }

  // Integer values as int64 (binary integers are decoded exactly up to 2^53; larger ones are
  // out of range as point indices anyway).
  void integers(std::int64_t n, const Type& type, const std::string& what,
    std::vector<std::int64_t>& out)
  {
    if (type.is_float)
    {
      throw in_.bad(what + " must be integers");
    }
    if (binary_)
    {
      std::vector<double> d;
      values(n, type, what, d);
      out.resize(d.size());
      for (std::size_t i = 0; i < d.size(); ++i)
      {
        out[i] = d[i] >= 9e18 ? INT64_MAX : d[i] <= -9e18 ? INT64_MIN : std::int64_t(d[i]);
      }
      return;
    }
    values(n, type, what, out);
  }

  void read_cells(PolyCells& cells, const std::string& key)
  {
    std::string what = key;
    std::transform(what.begin(), what.end(), what.begin(), ::toupper);
    const std::int64_t a = count(what);
    const std::int64_t b = count(what);
    cells = PolyCells();
    if (new_cells_)
    {
      // VERTICES nOffsets nConnectivity, then OFFSETS type and CONNECTIVITY type blocks.
      Type type;
      if (lower(in_.word()) != "offsets" || !type_of(in_.word(), type))
      {
        throw in_.bad("expected OFFSETS and an integer type after " + what);
      }
      integers(a, type, what + " OFFSETS", cells.offsets);
      if (lower(in_.word()) != "connectivity" || !type_of(in_.word(), type))
      {
        throw in_.bad("expected CONNECTIVITY and an integer type after " + what + " OFFSETS");
      }
      integers(b, type, what + " CONNECTIVITY", cells.connectivity);
      if (cells.offsets.empty())
      {
        cells.offsets.push_back(0);
      }
      if (cells.offsets.front() != 0 || cells.offsets.back() != b)
      {
        throw in_.bad(what + " OFFSETS must run from 0 to " + std::to_string(b));
      }
      for (std::size_t i = 1; i < cells.offsets.size(); ++i)
      {
        if (cells.offsets[i] < cells.offsets[i - 1])
        {
          throw in_.bad(what + " OFFSETS decrease at " + std::to_string(i));
        }
      }
      return;
    }
    // Versions before 5: VERTICES nCells size, then per cell its point count and its points.
    std::vector<std::int64_t> flat;
    integers(b, { 4, false, true }, what, flat);
    std::size_t k = 0;
    for (std::int64_t c = 0; c < a; ++c)
    {
      if (k >= flat.size() || flat[k] < 0 ||
        static_cast<std::uint64_t>(flat[k]) > flat.size() - k - 1)
      {
        throw in_.bad(what + " cell " + std::to_string(c) + " does not fit in the " +
          std::to_string(b) + " values declared");
      }
      const std::size_t n = static_cast<std::size_t>(flat[k]);
      cells.connectivity.insert(cells.connectivity.end(), flat.begin() + k + 1,
        flat.begin() + k + 1 + n);
      cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
      k += n + 1;
    }
    if (k != flat.size())
    {
      throw in_.bad(what + " declares " + std::to_string(b) + " values, its cells use " +
        std::to_string(k));
    }
  }

  // A METADATA block: lines up to the next empty one (what vtkDataReader::ReadMetaData reads).
  void skip_metadata()
  {
    in_.line();
    while (!in_.exhausted())
    {
      const std::string l = in_.line();
      if (l.find_first_not_of(" \t\r") == std::string::npos)
      {
        break;
      }
    }
  }

  // FIELD name nArrays, then per array "name components tuples type" and its values.
  void skip_field()
  {
    in_.word(); // the field's name
    const std::int64_t arrays = count("FIELD array");
    for (std::int64_t i = 0; i < arrays; ++i)
    {
      std::string name = in_.word();
      while (lower(name) == "metadata")
      {
        skip_metadata();
        name = in_.word();
      }
      const std::int64_t components = count("FIELD component");
      const std::int64_t tuples = count("FIELD tuple");
      Type type;
      const std::string t = in_.word();
      if (!type_of(t, type))
      {
        throw in_.bad("unsupported FIELD array type '" + t + "'");
      }
      if (components > 0 && tuples > static_cast<std::int64_t>(in_.left()) / components)
      {
        throw in_.bad("the file ends early (FIELD array " + name + ")");
      }
      std::vector<double> ignored;
      values(components * tuples, type, "FIELD array " + name, ignored);
    }
  }

  Cursor in_;
  bool binary_ = false;
  bool new_cells_ = true;
  PolygonSoup out_;
};
} // namespace

PolygonSoup parse_vtk_legacy(const char* data, std::size_t size, const std::string& name)
{
  return Reader(data, size, name).read();
}

PolygonSoup read_vtk_legacy(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  return parse_vtk_legacy(bytes.data(), bytes.size(), path);
}

} // namespace srmesh
