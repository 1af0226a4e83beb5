// How the srmesh program puts files in place without ever losing a user's file (issue 17).
//
// Every file a command writes (meshes, --stats, --render, --keep-stages, compare's --out-dir and
// --histogram) goes through write_output_file(): the bytes are written to a temporary next to
// the output, PATH.tmp-PID.EXT, with every write, the fsync and the close checked, so a full disk
// or a file size limit is an error (exit 4) and never a truncated file. main() holds the
// temporaries until the command has succeeded (hold_outputs()), then renames them all over their
// paths (commit_outputs()): a run that fails at any point, even after its first file was
// complete, leaves every existing file at an output path as it was and removes its temporaries
// (discard_outputs() in cli.h). The temporaries are also removed when the run is stopped by
// SIGINT, SIGTERM, SIGHUP or SIGPIPE (install_signal_handlers()).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace srmesh
{
namespace cli
{

/// SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporaries of this run (and the directories
/// it created for them, when empty), print one "srmesh: error:" line and exit with 128 + the
/// signal number (130, 143, 129, 141). SIGXFSZ is ignored, so a file over `ulimit -f` fails its
/// write (EFBIG, exit 4) instead of killing the program.
void install_signal_handlers();

/// From now on write_output_file() only writes the temporaries; commit_outputs() renames them.
/// Without it (the library used by tests and tools) every file is renamed as soon as written.
void hold_outputs();

/// Writes `size` bytes to the temporary of `path` and checks that they all reached the file
/// (write, fsync, close): a processing error naming `path` and the reason otherwise, with the
/// temporary removed. `path` must not be one of the input files (a usage error: claim_output
/// refuses it before the work; this is the last line of defence).
void write_output_file(const std::string& path, const void* data, std::size_t size);
inline void write_output_file(const std::string& path, const std::string& bytes)
{
  write_output_file(path, bytes.data(), bytes.size());
}

/// Creates directory `dir` for output files (mode 0777 minus the umask); a failed or stopped run
/// removes it again when it is still empty. Returns 0, or the errno of mkdir (EEXIST: it was
/// there already and is left alone).
int make_output_directory(const std::string& dir);

/// Checks, before the work, a directory an option (`option`, e.g. "--keep-stages") writes the
/// files `names` into: it is created when missing (make_output_directory), must be a writable
/// directory, and none of `names` may exist in it or be an input. Usage errors
/// ("OPTION: 'DIR' already holds NAME (choose a new or empty directory; nothing is
/// overwritten)") otherwise.
void prepare_output_directory(
  const std::string& option, const std::string& dir, const std::vector<std::string>& names);

/// Renames every held temporary over its path, in the order written. A rename that fails is a
/// processing error naming the files already replaced.
void commit_outputs();

/// Removes the held temporaries and the empty directories made by make_output_directory()
/// (after a failure). Returns the paths that had already been renamed (commit_outputs() failing
/// half way), which the error line must not call kept.
void discard_held_outputs();
/// Whether `path` was renamed into place by commit_outputs() in this run.
bool output_committed(const std::string& path);

/// Flushes standard output; a processing error when that fails ("srmesh stats --json >
/// /dev/full"): the results were not delivered.
void flush_stdout();

/// The input files of this run (positionals, --ref): no output may be one of them.
void note_input(const std::string& path);
/// The input file `path` is (under any name: symlink, hard link, "./"), or "" when none.
std::string input_named_by(const std::string& path);

} // namespace cli
} // namespace srmesh
