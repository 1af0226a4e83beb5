// Shared pieces of the srmesh command-line program: argument parsing, exit codes, mesh I/O,
// running a VTK filter with its error turned into an exception.
#pragma once

#include "mesh/tri_mesh.h"
#include "output_files.h"

#include <vtkSmartPointer.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace srmesh
{
namespace cli
{

enum ExitCode
{
  kOk = 0,
  kUsage = 2,      ///< bad command line
  kInput = 3,      ///< unreadable or invalid input
  kProcessing = 4, ///< processing failed (also: output could not be written)
};

/// Failures carry their exit code; main prints "srmesh: error: <what>" and returns the code.
class Failure : public std::runtime_error
{
public:
  Failure(ExitCode code, const std::string& what)
    : std::runtime_error(what)
    , code(code)
  {
  }
  ExitCode code;
};
inline Failure usage_error(const std::string& w) { return Failure(kUsage, w); }
inline Failure input_error(const std::string& w) { return Failure(kInput, w); }
inline Failure processing_error(const std::string& w) { return Failure(kProcessing, w); }

/// Command line of one subcommand: positionals and --options (values follow the option as the
/// next word or after '='). Every option a command reads must be declared through the getters;
/// finish() rejects anything left over.
class Args
{
public:
  Args(const std::string& command, int argc, char** argv, const std::vector<std::string>& flags);

  const std::string& command() const { return command_; }
  bool help() const { return help_; }
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// Exactly `n` positionals, else a usage error naming `what`.
  void expect_positionals(std::size_t n, const std::string& what) const;

  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback);
  /// Required string option.
  std::string require(const std::string& name);
  long get_int(const std::string& name, long fallback, long min, long max);
  double get_double(const std::string& name, double fallback, double min, double max);
  bool flag(const std::string& name);
  /// Throws a usage error for options no getter asked for.
  void finish() const;

private:
  std::string command_;
  bool help_ = false;
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> options_;
  std::map<std::string, bool> flags_;
  mutable std::map<std::string, bool> read_;
  std::map<std::string, bool> missing_; ///< options given without a value
  void check_value(const std::string& name) const;
};

/// Reads PLY, OBJ, STL, VTP, legacy VTK and OFF by extension; polygons are triangulated.
/// Throws input errors for missing, unreadable, empty or non-finite meshes. PLY, OBJ, STL and
/// legacy VTK are read by srmesh's own parsers (src/io/), VTP by vtkXMLPolyDataReader.
vtkSmartPointer<vtkPolyData> read_mesh(const std::string& path);
/// read_mesh() of a .ply, .obj, .stl or .vtk file's bytes in memory (`ext` without the dot,
/// `name` used in messages): the same parsers, checks and triangulation. The fuzz harness
/// calls this.
vtkSmartPointer<vtkPolyData> parse_mesh(
  const char* data, std::size_t size, const std::string& ext, const std::string& name);
/// read_mesh() as a core TriMesh (points and triangles).
TriMesh read_trimesh(const std::string& path);
/// Writes by extension (.vtp, .ply, .obj, .stl, .vtk) through write_output_file(): made in
/// memory, written to a temporary with every write checked, renamed into place (by
/// commit_outputs() in the program, at once in the library).
void write_mesh(vtkPolyData* mesh, const std::string& path);

/// Declares a file this run will write (the main output, --stats, --render, a --keep-stages
/// file) and checks it before any work is done: a known extension (from `extensions`, lower
/// case without the dot), an existing writable directory, not a directory itself, not one of
/// the input files (under any name: the same path, "./", a symlink, a hard link). Throws a
/// usage error otherwise.
void claim_output(const std::string& path,
  const std::vector<std::string>& extensions = { "vtp", "ply", "obj", "stl", "vtk" });
/// After a failure: removes this run's temporaries (nothing was renamed over an output path
/// yet, see output_files.h), so every file at an output path is as it was before the run.
/// Returns the note for the error line naming the files kept at output paths ("" for none).
std::string discard_outputs();

/// Turns a message into one printable line (control and non-ASCII bytes become '?'), for the
/// single "srmesh: error:" line.
std::string one_line(const std::string& message);

/// Updates `algorithm`; if it reports an error, throws a Failure with the filter's own message:
/// an input error (exit 3) or a usage error (exit 2) when an srmesh filter says its input or a
/// parameter was bad (its ErrorCode), else `code`.
void run(vtkAlgorithm* algorithm, ExitCode code = kProcessing);

/// Stops VTK from printing warnings and errors on the console while keeping ErrorEvents (which
/// run() and read_mesh() turn into one "srmesh: error:" line). Do not use
/// vtkObject::GlobalWarningDisplayOff() for this: it also disables every vtkErrorMacro, so
/// filter failures would go unnoticed.
void quiet_vtk_output();

/// A subcommand: its name, one-line summary and entry point.
struct Command
{
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
  int order; ///< position in `srmesh --help`
};
/// Registers a command (used through SRMESH_COMMAND in each cmd_*.cxx).
struct Registrar
{
  explicit Registrar(const Command& c);
};
const std::vector<Command>& commands();

} // namespace cli
} // namespace srmesh

#define SRMESH_COMMAND(order, name, summary, fn)                                                  \
  static const srmesh::cli::Registrar srmesh_registrar_##fn({ name, summary, fn, order })
