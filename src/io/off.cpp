#include "io/off.h"

#include "io/polygon_soup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace srmesh
{
namespace
{
// Next non-empty, non-comment line.
bool next_line(std::istream& in, std::string& line, long& number)
{
  while (std::getline(in, line))
  {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

// The next word of `s` as a whole number ("12.-06506" is none: stream extraction read it as 12
// and -6506); false when there is no word or it is not a number of that type.
template <typename T>
bool next_number(std::istringstream& s, T& value)
{
  std::string word;
  return static_cast<bool>(s >> word) && parse_number(word.data(), word.data() + word.size(), value);
}

} // namespace

TriMesh read_off(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw InvalidInput("cannot open '" + path + "'");
  }
  std::string line;
  long number = 0;
  auto fail = [&](const std::string& what) {
    return InvalidInput("'" + path + "' line " + std::to_string(number) + ": " + what);
  };
  if (!next_line(in, line, number))
  {
    throw fail("empty file");
  }
  std::istringstream header(line);
  std::string magic;
  header >> magic;
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
  {
    throw fail("not an OFF file (no OFF header)");
  }
  if (magic.find('4') != std::string::npos || magic.find('n') != std::string::npos)
  {
    throw fail("only 3D OFF files are supported");
  }
  long nv = -1, nf = -1, ne = 0;
  if (!(header >> nv))
  {
    if (!next_line(in, line, number))
    {
      throw fail("missing counts");
    }
    header.clear();
    header.str(line);
    header >> nv;
  }
  if (!(header >> nf))
  {
    throw fail("missing face count");
  }
  header >> ne;
  constexpr long kMax = 200000000;
  if (nv < 0 || nf < 0 || nv > kMax || nf > kMax)
  {
    throw fail("invalid vertex or face count");
  }
  // The counts are only trusted as far as the file can hold them (a vertex line takes at least
  // 5 bytes, a face line 2): reserving a bogus count of 1e8 vertices asked for gigabytes (fuzz
  // finding). A file shorter than its counts fails below at its end.
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const long size = static_cast<long>(in.tellg());
  in.seekg(here);
  TriMesh mesh;
  mesh.points.reserve(static_cast<std::size_t>(std::min(nv, size / 5 + 1)));
  for (long i = 0; i < nv; ++i)
  {
    if (!next_line(in, line, number))
    {
      throw fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    std::istringstream s(line);
    double x, y, z;
    if (!next_number(s, x) || !next_number(s, y) || !next_number(s, z) || !std::isfinite(x) ||
      !std::isfinite(y) || !std::isfinite(z))
    {
      throw fail("bad vertex");
    }
    mesh.points.emplace_back(x, y, z);
  }
  mesh.faces.reserve(static_cast<std::size_t>(std::min(nf, size / 2 + 1)));
  for (long i = 0; i < nf; ++i)
  {
    if (!next_line(in, line, number))
    {
      throw fail("file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces");
    }
    std::istringstream s(line);
    std::int64_t n;
    if (!next_number(s, n) || n < 0 || n > 1000000)
    {
      throw fail("bad face");
    }
    std::vector<int> ids(n);
    for (long k = 0; k < n; ++k)
    {
      std::int64_t id;
      if (!next_number(s, id))
      {
        throw fail("face has fewer indices than it declares");
      }
      if (id < 0 || id >= nv)
      {
        throw fail("face index " + std::to_string(id) + " out of range");
      }
      ids[k] = static_cast<int>(id);
    }
    for (long k = 1; k + 1 < n; ++k)
    {
      mesh.faces.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  return mesh;
}

void write_off(const TriMesh& mesh, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    throw ProcessingError("cannot write '" + path + "'");
  }
  out << "OFF\n" << mesh.points.size() << ' ' << mesh.faces.size() << " 0\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const Vec3& p : mesh.points)
  {
    out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for (const Face& f : mesh.faces)
  {
    out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  }
  if (!out)
  {
    throw ProcessingError("cannot write '" + path + "'");
  }
}

} // namespace srmesh
