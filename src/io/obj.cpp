#include "io/obj.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <vector>

namespace srmesh
{
namespace
{
bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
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
    // First the points and the numbers of texture coordinates and normals (positive indices
    // may refer to any of them, also to those defined after the face), then the cells.
    while (next_line())
    {
      const std::string cmd = word();
      if (cmd == "v")
      {
        vertex();
      }
      else if (cmd == "vt" || cmd == "vn")
      {
        ++total_[cmd == "vt" ? 1 : 2];
      }
    }
    total_[0] = static_cast<long long>(out_.num_points());
    keep_doubles_when_far();
    pos_ = 0;
    physical_ = 0;
    while (next_line())
    {
      const std::string cmd = word();
      if (cmd == "v" || cmd == "vt" || cmd == "vn")
      {
        ++so_far_[cmd == "v" ? 0 : cmd == "vt" ? 1 : 2];
      }
      else if (cmd == "f")
      {
        cell(out_.polys, 3, "a face needs at least 3 corners");
      }
      else if (cmd == "l")
      {
        cell(out_.lines, 2, "a line needs at least 2 points");
      }
      else if (cmd == "p")
      {
        cell(out_.verts, 1, "a point element needs at least 1 index");
      }
    }
    return std::move(out_);
  }

private:
  // The points are the floats vtkOBJReader gives (the results of earlier versions stay), unless
  // the mesh lies so far from the origin that rounding to float would move its points by more
  // than ~1e-5 of its size (a coordinate above 100 times the bounding-box diagonal: a unit
  // sphere at 1e7 collapses to a few float steps): then the doubles of the file are kept.
  void keep_doubles_when_far()
  {
    if (exact_.empty())
    {
      return;
    }
    double lo[3], hi[3], largest = 0;
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = hi[k] = exact_[k];
    }
    for (std::size_t i = 0; i < exact_.size(); ++i)
    {
      const int k = static_cast<int>(i % 3);
      lo[k] = std::min(lo[k], exact_[i]);
      hi[k] = std::max(hi[k], exact_[i]);
      largest = std::max(largest, std::abs(exact_[i]));
    }
    const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
      (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    if (largest > 100.0 * diag)
    {
      out_.points = exact_;
    }
  }

  InvalidInput bad(const std::string& why) const
  {
    return InvalidInput("cannot read '" + name_ + "': line " + std::to_string(number_) + ": " + why);
  }

  // The next logical line, as [cur_, end_): physical lines joined where one ends with '\',
  // without its line break and without its comment.
  bool next_line()
  {
    if (pos_ >= size_)
    {
      return false;
    }
    number_ = physical_ + 1;
    joined_.clear();
    bool joining = false;
    while (true)
    {
      const char* start = data_ + pos_;
      const void* nl = std::memchr(start, '\n', size_ - pos_);
      const char* end = nl ? static_cast<const char*>(nl) : data_ + size_;
      pos_ = end - data_ + (nl ? 1 : 0);
      ++physical_;
      while (end > start && end[-1] == '\r')
      {
        --end;
      }
      if (end > start && end[-1] == '\\')
      {
        joined_.append(start, end - 1);
        joined_ += ' ';
        joining = true;
        if (pos_ < size_)
        {
          continue;
        }
        start = end; // a '\' on the last line continues nothing
      }
      if (joining)
      {
        joined_.append(start, end);
        start = joined_.data();
        end = start + joined_.size();
      }
      const void* hash = std::memchr(start, '#', end - start);
      cur_ = start;
      end_ = hash ? static_cast<const char*>(hash) : end;
      return true;
    }
  }

  // The next word of the line as [b, e); false at its end.
  bool word(const char*& b, const char*& e)
  {
    while (cur_ < end_ && is_space(*cur_))
    {
      ++cur_;
    }
    b = cur_;
    while (cur_ < end_ && !is_space(*cur_))
    {
      ++cur_;
    }
    e = cur_;
    return b < e;
  }
  std::string word()
  {
    const char *b, *e;
    word(b, e);
    return std::string(b, e);
  }

  void vertex()
  {
    double xyz[3];
    for (double& c : xyz)
    {
      const char *b, *e;
      if (!word(b, e))
      {
        throw bad("a vertex needs 3 coordinates");
      }
      float f;
      if (!parse_number(b, e, f) || !parse_number(b, e, c))
      {
        throw bad("bad coordinate '" + printable(std::string(b, e)) + "' (not a float number)");
      }
      exact_.push_back(c);
      c = f;
    }
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
    {
      throw InvalidInput("'" + name_ + "': point " + std::to_string(out_.num_points()) +
        " has a non-finite coordinate");
    }
    out_.points.insert(out_.points.end(), xyz, xyz + 3);
  }

  // A cell of at least `least` corners, each v, v/vt, v//vn or v/vt/vn.
  void cell(PolyCells& cells, std::size_t least, const char* too_few)
  {
    static const char* const lists[3] = { "point", "texture coordinate", "normal" };
    std::size_t n = 0;
    const char *b, *e;
    while (word(b, e))
    {
      const std::string w = printable(std::string(b, e));
      const char* field = b;
      for (int k = 0;; ++k)
      {
        const void* slash = std::memchr(field, '/', e - field);
        const char* end = slash ? static_cast<const char*>(slash) : e;
        if (k == 3 || (end == field && k == 0))
        {
          throw bad("bad index '" + w + "'");
        }
        if (end > field) // empty: v//vn, or a trailing '/'
        {
          std::int64_t id = 0;
          if (!parse_number(field, end, id))
          {
            throw bad("bad index '" + w + "'");
          }
          const long long count = id < 0 ? so_far_[k] : total_[k];
          if (id == 0 || id > count || id < -count)
          {
            throw bad(w + " refers to " + lists[k] + " " + std::to_string(id) + " of " +
              std::to_string(count));
          }
          if (k == 0)
          {
            cells.connectivity.push_back(id > 0 ? id - 1 : count + id);
          }
        }
        if (!slash)
        {
          break;
        }
        field = end + 1;
      }
      ++n;
    }
    if (n < least)
    {
      throw bad(too_few);
    }
    cells.close_cell();
  }

  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string name_;
  long long physical_ = 0, number_ = 0;
  std::string joined_;
  const char* cur_ = nullptr;
  const char* end_ = nullptr;
  long long total_[3] = { 0, 0, 0 };  // v, vt, vn in the file
  long long so_far_[3] = { 0, 0, 0 }; // before the current line
  PolygonSoup out_;
  std::vector<double> exact_; // the coordinates of the "v" lines as doubles
};
} // namespace

PolygonSoup parse_obj(const char* data, std::size_t size, const std::string& name)
{
  return Reader(data, size, name).read();
}

PolygonSoup read_obj(const std::string& path)
{
  const std::string bytes = read_whole_file(path);
  return parse_obj(bytes.data(), bytes.size(), path);
}

} // namespace srmesh
