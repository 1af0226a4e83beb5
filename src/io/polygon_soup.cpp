#include "io/polygon_soup.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>

namespace srmesh
{

std::string read_whole_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InvalidInput("cannot read '" + path + "': cannot open it");
  }
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string printable(const std::string& text)
{
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < 60; ++i)
  {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F)
    {
      out += static_cast<char>(c);
    }
    else
    {
      static const char hex[] = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return text.size() > 60 ? out + "..." : out;
}

namespace
{
template <typename T>
bool parse_with_from_chars(const char* begin, const char* end, T& value)
{
  if (begin < end && *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+')
  {
    ++begin;
  }
  if (begin == end)
  {
    return false;
  }
  T v{};
  const std::from_chars_result r = std::from_chars(begin, end, v);
  if (r.ec != std::errc() || r.ptr != end)
  {
    return false;
  }
  value = v;
  return true;
}
} // namespace

bool parse_number(const char* begin, const char* end, double& value)
{
  return parse_with_from_chars(begin, end, value);
}

bool parse_number(const char* begin, const char* end, float& value)
{
  if (parse_with_from_chars(begin, end, value))
  {
    return true;
  }
  // from_chars refuses what underflows: such a number is the float nearest to it (0 or a
  // subnormal), as strtof gives it.
  double d;
  if (!parse_with_from_chars(begin, end, d) || !(std::fabs(d) < 1))
  {
    return false;
  }
  value = static_cast<float>(d);
  return true;
}

bool parse_number(const char* begin, const char* end, std::int64_t& value)
{
  return parse_with_from_chars(begin, end, value);
}

} // namespace srmesh
