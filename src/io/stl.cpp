#include "io/stl.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <unordered_map>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
  "the STL reader decodes binary STL values as this machine's own");

namespace srmesh
{
namespace
{
// Exact coordinates as a hash key, 0 and -0 the same (vtkMergePoints compares with ==).
struct Key
{
  std::uint32_t bits[3];
  bool operator==(const Key& o) const
  {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};
struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    std::uint64_t h = k.bits[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k.bits[1];
    h = h * 0x9E3779B97F4A7C15ull ^ k.bits[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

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
    std::uint32_t count = 0;
    if (size_ >= 84)
    {
      std::memcpy(&count, data_ + 80, 4);
    }
    if (size_ >= 84 && (size_ - 84) % 50 == 0 && (size_ - 84) / 50 == count)
    {
      binary(count);
    }
    else if (lower(word()) == "solid")
    {
      // A binary file whose header starts with "solid" and that has bytes after its triangles
      // (some exporters write them) is no valid ASCII, or ASCII without a facet: binary when
      // its count fits.
      const bool fits = size_ >= 84 && count > 0 && count <= (size_ - 84) / 50;
      bool facets = false;
      try
      {
        ascii();
        facets = triangles_ > 0;
      }
      catch (const InvalidInput&)
      {
        if (!fits)
        {
          throw;
        }
      }
      if (!facets && fits)
      {
        Reader again(data_, size_, name_);
        return again.read_binary(count);
      }
    }
    else if (size_ < 84)
    {
      throw bad("a binary STL file of " + std::to_string(size_) +
        " bytes (the header alone is 84)");
    }
    else if (count > (size_ - 84) / 50)
    {
      throw bad("the binary STL header declares " + std::to_string(count) +
        " triangles, the file holds at most " + std::to_string((size_ - 84) / 50));
    }
    else
    {
      binary(count);
    }
    return std::move(out_);
  }

  PolygonSoup read_binary(std::uint32_t count)
  {
    binary(count);
    return std::move(out_);
  }

private:
  InvalidInput bad(const std::string& why) const
  {
    return InvalidInput("cannot read '" + name_ + "': " + why);
  }
  InvalidInput bad_line(const std::string& why) const
  {
    return bad("line " + std::to_string(line_) + ": " + why);
  }

  // Merges the corners into the points and keeps the triangle unless two corners are one.
  void triangle(const float v[9])
  {
    if (!std::all_of(v, v + 9, [](float c) { return std::isfinite(c); }))
    {
      throw bad("triangle " + std::to_string(triangles_) + " has a non-finite coordinate");
    }
    ++triangles_;
    std::int64_t id[3];
    for (int i = 0; i < 3; ++i)
    {
      Key key;
      for (int a = 0; a < 3; ++a)
      {
        const float c = v[3 * i + a] == 0 ? 0.0f : v[3 * i + a];
        std::memcpy(&key.bits[a], &c, 4);
      }
      const auto inserted =
        ids_.emplace(key, static_cast<std::int64_t>(out_.num_points()));
      if (inserted.second)
      {
        out_.points.insert(out_.points.end(), v + 3 * i, v + 3 * i + 3);
      }
      id[i] = inserted.first->second;
    }
    if (id[0] != id[1] && id[0] != id[2] && id[1] != id[2])
    {
      out_.polys.connectivity.insert(out_.polys.connectivity.end(), id, id + 3);
      out_.polys.close_cell();
    }
  }

  // `count` records of 50 bytes after the 84 of header and count (which fit: checked).
  void binary(std::uint32_t count)
  {
    out_.points.reserve(3 * static_cast<std::size_t>(std::min<std::uint32_t>(count, 1u << 24)));
    for (std::uint32_t t = 0; t < count; ++t)
    {
      float v[9];
      std::memcpy(v, data_ + 84 + 50 * static_cast<std::size_t>(t) + 12, sizeof v);
      triangle(v);
    }
  }

  static std::string lower(std::string s)
  {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  }

  // The next whitespace-separated word ("" at the end of the data); line_ is its line.
  std::string word()
  {
    while (pos_ < size_ && std::isspace(static_cast<unsigned char>(data_[pos_])))
    {
      line_ += data_[pos_++] == '\n';
    }
    const std::size_t start = pos_;
    while (pos_ < size_ && !std::isspace(static_cast<unsigned char>(data_[pos_])))
    {
      ++pos_;
    }
    return std::string(data_ + start, pos_ - start);
  }
  void skip_line()
  {
    while (pos_ < size_ && data_[pos_] != '\n')
    {
      ++pos_;
    }
  }
  void expect(const char* keyword)
  {
    const std::string w = word();
    if (w.empty())
    {
      throw bad("the file ends early (in facet " + std::to_string(triangles_) + ")");
    }
    if (lower(w) != keyword)
    {
      throw bad_line(std::string("expected '") + keyword + "', found '" + printable(w) + "'");
    }
  }

  void ascii()
  {
    skip_line(); // the solid's name
    while (true)
    {
      const std::string w = word();
      const std::string key = lower(w);
      if (key == "facet")
      {
        skip_line(); // the normal
        expect("outer");
        expect("loop");
        float v[9];
        for (int k = 0; k < 9; ++k)
        {
          if (k % 3 == 0)
          {
            expect("vertex");
          }
          const std::string c = word();
          if (c.empty())
          {
            throw bad("the file ends early (in facet " + std::to_string(triangles_) + ")");
          }
          if (!parse_number(c.data(), c.data() + c.size(), v[k]))
          {
            throw bad_line("bad coordinate '" + printable(c) + "'");
          }
        }
        expect("endloop");
        expect("endfacet");
        triangle(v);
      }
      else if (key == "endsolid" || key == "color")
      {
        skip_line();
        if (key == "endsolid")
        {
          const std::string next = word();
          if (next.empty())
          {
            return;
          }
          if (lower(next) != "solid")
          {
            throw bad_line("expected 'solid' after 'endsolid', found '" + printable(next) + "'");
          }
          skip_line();
        }
      }
      else if (w.empty())
      {
        return; // no endsolid: the facets read are kept
      }
      else
      {
        throw bad_line("expected 'facet' or 'endsolid', found '" + printable(w) + "'");
      }
    }
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  long long line_ = 1;
  std::string name_;
  std::size_t triangles_ = 0;
  std::unordered_map<Key, std::int64_t, KeyHash> ids_;
  PolygonSoup out_;
};
} // namespace

PolygonSoup parse_stl(const char* data, std::size_t size, const std::string& name)
{
  return Reader(data, size, name).read();
}

PolygonSoup read_stl(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  return parse_stl(bytes.data(), bytes.size(), path);
}

} // namespace srmesh
