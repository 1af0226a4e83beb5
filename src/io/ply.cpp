#include "io/ply.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
  "the PLY reader decodes binary_little_endian values as this machine's own");

namespace srmesh
{
namespace
{
struct Scalar
{
  int size = 0; // bytes in binary files
  bool is_float = false, is_signed = true;
  std::string name;
};

bool scalar_type(const std::string& t, Scalar& s)
{
  static const struct
  {
    const char *name, *alias;
    int size;
    bool is_float, is_signed;
  } types[] = { { "char", "int8", 1, false, true }, { "uchar", "uint8", 1, false, false },
    { "short", "int16", 2, false, true }, { "ushort", "uint16", 2, false, false },
    { "int", "int32", 4, false, true }, { "uint", "uint32", 4, false, false },
    { "float", "float32", 4, true, true }, { "double", "float64", 8, true, true } };
  for (const auto& type : types)
  {
    if (t == type.name || t == type.alias)
    {
      s = { type.size, type.is_float, type.is_signed, t };
      return true;
    }
  }
  return false;
}

struct Property
{
  std::string name;
  Scalar type;        // of the value, or of a list's entries
  bool list = false;
  Scalar count;       // of a list's count
};

struct Element
{
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string> words(const std::string& line)
{
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && is_space(line[i]))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      out.push_back(line.substr(start, i - start));
    }
  }
  return out;
}

std::string number_text(double v)
{
  char t[32];
  std::snprintf(t, sizeof t, "%.17g", v);
  return t;
}

class Reader
{
public:
  Reader(const char* data, std::size_t size, const std::string& name)
    : data_(data)
    , size_(size)
    , name_(name)
  {
  }

  PolygonSoup read()
  {
    const std::vector<Element> elements = header();
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    for (const Element& e : elements)
    {
      if (e.name == "vertex" || e.name == "face")
      {
        const Element*& role = e.name == "vertex" ? vertex : face;
        if (role)
        {
          throw bad("the PLY file has more than one '" + e.name + "' element");
        }
        role = &e;
      }
    }
    if (!vertex)
    {
      throw bad("the PLY file has no vertex element");
    }
    for (const char* axis : { "x", "y", "z" })
    {
      const int k = find(*vertex, { axis });
      if (k < 0 || vertex->properties[k].list)
      {
        throw bad(std::string("the PLY vertex element has no property '") + axis + "'");
      }
      axes_[axis[0] - 'x'] = k;
    }
    if (face)
    {
      face_list_ = find(*face, { "vertex_indices", "vertex_index" });
      if (face_list_ < 0 || !face->properties[face_list_].list)
      {
        throw bad("the PLY face element has no list property 'vertex_indices'");
      }
    }
    vertices_ = vertex->count;
    for (const Element& e : elements)
    {
      read_element(e, &e == vertex ? 'v' : &e == face ? 'f' : 'o');
    }
    return std::move(out_);
  }

private:
  InvalidInput bad(const std::string& why) const
  {
    return InvalidInput("cannot read '" + name_ + "': " + why);
  }
  std::size_t left() const { return size_ - pos_; }

  static int find(const Element& e, std::initializer_list<const char*> names)
  {
    for (const char* n : names)
    {
      for (std::size_t k = 0; k < e.properties.size(); ++k)
      {
        if (e.properties[k].name == n)
        {
          return static_cast<int>(k);
        }
      }
    }
    return -1;
  }

  // The next header line without its line break ("" with `ok` false at the end of the data).
  std::string line(bool& ok)
  {
    ok = pos_ < size_;
    const char* start = data_ + pos_;
    const void* nl = std::memchr(start, '\n', left());
    const std::size_t n = nl ? static_cast<const char*>(nl) - start : left();
    pos_ += nl ? n + 1 : n;
    std::string l(start, n);
    if (!l.empty() && l.back() == '\r')
    {
      l.pop_back();
    }
    return l;
  }

  std::vector<Element> header()
  {
    bool ok;
    if (line(ok) != "ply")
    {
      throw bad("not a PLY file (no 'ply' header)");
    }
    std::string format;
    std::vector<Element> elements;
    while (true)
    {
      const std::string l = line(ok);
      if (!ok)
      {
        throw bad("the PLY header has no end_header");
      }
      const std::vector<std::string> w = words(l);
      const std::string key = w.empty() ? "" : w[0];
      if (key == "end_header")
      {
        break;
      }
      if (key == "format" && w.size() >= 2)
      {
        format = w[1];
      }
      else if (key == "element" && w.size() == 3)
      {
        Element e;
        e.name = w[1];
        std::int64_t count = -1;
        if (!parse_number(w[2].data(), w[2].data() + w[2].size(), count) || count < 0)
        {
          throw bad("bad PLY element line '" + printable(l) + "'");
        }
        e.count = count;
        elements.push_back(e);
      }
      else if (key == "property" && (w.size() == 3 || (w.size() == 5 && w[1] == "list")))
      {
        if (elements.empty())
        {
          throw bad("PLY property before any element");
        }
        Property p;
        p.list = w.size() == 5;
        p.name = w.back();
        for (std::size_t k = p.list ? 2 : 1; k + 1 < w.size(); ++k)
        {
          if (!scalar_type(w[k], k == 2 && p.list ? p.count : p.type))
          {
            throw bad("unknown PLY property type '" + printable(w[k]) + "'");
          }
        }
        elements.back().properties.push_back(p);
      }
      else if (key != "comment" && key != "obj_info" && !key.empty())
      {
        throw bad("bad PLY header line '" + printable(l) + "'");
      }
    }
    ascii_ = format == "ascii";
    swap_ = format == "binary_big_endian";
    if (!ascii_ && !swap_ && format != "binary_little_endian")
    {
      throw bad("unknown PLY format '" + printable(format) + "'");
    }
    return elements;
  }

  // The next value of type `t`; false at the end of the data.
  bool value(const Scalar& t, double& v)
  {
    if (!ascii_)
    {
      if (left() < static_cast<std::size_t>(t.size))
      {
        return false;
      }
      unsigned char b[8];
      std::memcpy(b, data_ + pos_, t.size);
      pos_ += t.size;
      if (swap_)
      {
        std::reverse(b, b + t.size);
      }
      v = decode(b, t);
      return true;
    }
    while (pos_ < size_ && data_[pos_] != '\n' && is_space(data_[pos_]))
    {
      ++pos_; // an element's values are on its line
    }
    const char* start = data_ + pos_;
    while (pos_ < size_ && !is_space(data_[pos_]))
    {
      ++pos_;
    }
    const char* end = data_ + pos_;
    if (start == end)
    {
      return false;
    }
    bool ok;
    if (t.is_float && t.size == 4)
    {
      float f = 0;
      ok = parse_number(start, end, f);
      v = f;
    }
    else if (t.is_float)
    {
      ok = parse_number(start, end, v);
    }
    else
    {
      std::int64_t i = 0;
      const std::int64_t bits = 8 * t.size - (t.is_signed ? 1 : 0);
      ok = parse_number(start, end, i) && i < (std::int64_t(1) << bits) &&
        i >= (t.is_signed ? -(std::int64_t(1) << bits) : 0);
      v = static_cast<double>(i);
    }
    if (!ok)
    {
      throw bad("bad PLY number '" + printable(std::string(start, end)) + "' (a " + t.name + ")");
    }
    return true;
  }

  static double decode(const unsigned char* b, const Scalar& t)
  {
    switch (t.size)
    {
      case 1: return t.is_signed ? double(static_cast<signed char>(b[0])) : double(b[0]);
      case 2:
      {
        std::int16_t s;
        std::uint16_t u;
        std::memcpy(&s, b, 2);
        std::memcpy(&u, b, 2);
        return t.is_signed ? double(s) : double(u);
      }
      case 4:
      {
        std::int32_t s;
        std::uint32_t u;
        float f;
        std::memcpy(&s, b, 4);
        std::memcpy(&u, b, 4);
        std::memcpy(&f, b, 4);
        return t.is_float ? double(f) : t.is_signed ? double(s) : double(u);
      }
      default:
      {
        double d;
        std::memcpy(&d, b, 8);
        return d;
      }
    }
  }

  void read_element(const Element& e, char role)
  {
    if (e.properties.empty())
    {
      return; // nothing to read, whatever the count
    }
    const std::string what = "PLY element '" + printable(e.name) + "'";
    // Every element takes at least this many bytes: ASCII, a character and a separator per
    // value (a list: its count); binary, its fixed values and list counts.
    std::size_t least = 0;
    for (const Property& p : e.properties)
    {
      least += ascii_ ? 2 : p.list ? p.count.size : p.type.size;
    }
    if (static_cast<unsigned long long>(e.count) > (ascii_ ? left() + 1 : left()) / least)
    {
      throw bad("the " + what + " declares " + std::to_string(e.count) +
        " items, more than the " + std::to_string(left()) + " bytes left can hold");
    }
    // A value missing: the end of the data, or (ASCII) the end of the element's line.
    const auto missing = [&](long long i) {
      if (!ascii_ || pos_ >= size_)
      {
        return bad("the file ends early (" + what + " " + std::to_string(i) + " of " +
          std::to_string(e.count) + ")");
      }
      return bad(what + " " + std::to_string(i) + " has too few values on its line");
    };
    const bool has_list = std::any_of(e.properties.begin(), e.properties.end(),
      [](const Property& p) { return p.list; });
    if (role == 'o' && !ascii_ && !has_list)
    {
      pos_ += static_cast<std::size_t>(e.count) * least; // fits: checked above
      return;
    }
    if (role == 'v')
    {
      out_.points.reserve(3 * static_cast<std::size_t>(e.count));
    }
    if (role == 'f')
    {
      out_.polys.offsets.reserve(static_cast<std::size_t>(e.count) + 1);
    }
    double xyz[3] = { 0, 0, 0 };
    for (long long i = 0; i < e.count; ++i)
    {
      while (ascii_ && pos_ < size_ && is_space(data_[pos_]))
      {
        ++pos_; // line breaks and empty lines before the element
      }
      for (std::size_t k = 0; k < e.properties.size(); ++k)
      {
        const Property& p = e.properties[k];
        double v = 0;
        if (!p.list)
        {
          if (!value(p.type, v))
          {
            throw missing(i);
          }
          for (int a = 0; a < 3; ++a)
          {
            xyz[a] = role == 'v' && axes_[a] == static_cast<int>(k) ? v : xyz[a];
          }
          continue;
        }
        if (!value(p.count, v))
        {
          throw missing(i);
        }
        if (!(v >= 0) || v != std::floor(v))
        {
          throw bad(what + " " + std::to_string(i) + ": bad list size " +
            number_text(v));
        }
        // Binary entries take their size each, ASCII ones a character and a separator.
        const std::size_t need = ascii_ ? 2 : static_cast<std::size_t>(p.type.size);
        if (v > static_cast<double>((ascii_ ? left() + 1 : left()) / need))
        {
          throw missing(i);
        }
        const auto n = static_cast<std::size_t>(v);
        const bool indices = role == 'f' && static_cast<int>(k) == face_list_;
        if (!ascii_ && !indices)
        {
          pos_ += n * need; // fits: checked above
          continue;
        }
        for (std::size_t j = 0; j < n; ++j)
        {
          if (!value(p.type, v))
          {
            throw missing(i);
          }
          if (indices)
          {
            if (!(v >= 0) || v >= static_cast<double>(vertices_) || v != std::floor(v))
            {
              throw bad("face " + std::to_string(i) + " refers to vertex " + number_text(v) +
                " of " + std::to_string(vertices_));
            }
            out_.polys.connectivity.push_back(static_cast<std::int64_t>(v));
          }
        }
        if (indices)
        {
          out_.polys.close_cell();
        }
      }
      while (ascii_ && pos_ < size_ && data_[pos_] != '\n' && is_space(data_[pos_]))
      {
        ++pos_;
      }
      if (ascii_ && pos_ < size_ && data_[pos_] != '\n')
      {
        throw bad(what + " " + std::to_string(i) + " has more values on its line than properties");
      }
      if (role == 'v')
      {
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
        {
          throw InvalidInput(
            "'" + name_ + "': point " + std::to_string(i) + " has a non-finite coordinate");
        }
        out_.points.insert(out_.points.end(), xyz, xyz + 3);
      }
    }
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string name_;
  bool ascii_ = false, swap_ = false;
  int axes_[3] = { -1, -1, -1 };
  int face_list_ = -1;
  long long vertices_ = 0;
  PolygonSoup out_;
};
} // namespace

PolygonSoup parse_ply(const char* data, std::size_t size, const std::string& name)
{
  return Reader(data, size, name).read();
}

PolygonSoup read_ply(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  return parse_ply(bytes.data(), bytes.size(), path);
}

} // namespace srmesh
