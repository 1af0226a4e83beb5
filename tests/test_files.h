// Files and runs of the srmesh program for the C++ tests.
#pragma once

#include <string>

namespace srmesh
{
namespace test
{

/// <build>/Testing/Temporary/<group>/<name of the running test>, created when missing: ctest
/// runs the tests of one executable in parallel processes, so each test has its own directory.
/// With `fresh`, whatever an earlier run left there is removed first.
std::string test_directory(const std::string& group, bool fresh = false);

/// The whole contents of the file at `path` ("" when it cannot be read).
std::string slurp(const std::string& path);
/// Writes `text` to `path`, replacing the file.
void write_file(const std::string& path, const std::string& text);

/// The exit code (-1 when the program did not exit normally), standard output and standard
/// error of a run.
struct CommandRun
{
  int code = -1;
  std::string out, err;
};
/// Runs `ENV srmesh ARGS` through the shell (ARGS quoted by the caller), its output captured
/// in `dir`/stdout.txt and `dir`/stderr.txt.
CommandRun run_srmesh(const std::string& dir, const std::string& args, const std::string& env = "");

} // namespace test
} // namespace srmesh
