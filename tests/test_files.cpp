#include "test_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

namespace srmesh
{
namespace test
{

std::string test_directory(const std::string& group, bool fresh)
{
  std::string dir = std::string(SRMESH_BUILD_DIR);
  for (const std::string part : { "Testing", "Temporary", group.c_str() })
  {
    dir += "/" + part;
    ::mkdir(dir.c_str(), 0755);
  }
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  dir += "/" + std::string(info ? info->name() : "common");
  if (fresh)
  {
    std::system(("rm -rf '" + dir + "'").c_str());
  }
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

CommandRun run_srmesh(const std::string& dir, const std::string& args, const std::string& env)
{
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const std::string cmd =
    env + " '" + std::string(SRMESH_BINARY) + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

} // namespace test
} // namespace srmesh
