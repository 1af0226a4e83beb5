// srmesh: curvature-adapted semi-regular remeshing from the command line.
#include "cli.h"

#include <vtkObject.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
constexpr off_t kHugePageInputBytes = 16 * 1024 * 1024;

// Whether some argument names a regular file of at least kHugePageInputBytes.
bool has_large_file_argument(int argc, char** argv)
{
  for (int i = 2; i < argc; ++i)
  {
    struct stat st;
    if (::stat(argv[i], &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= kHugePageInputBytes)
    {
      return true;
    }
  }
  return false;
}

// A run on a large input file starts itself again with the glibc tunable
// glibc.malloc.hugetlb=1, which makes malloc ask for transparent huge pages for its large
// blocks. glibc serves every block over 32 MB from a fresh mapping, so each big array of a big
// mesh is page-faulted in again; where page faults are slow that is a large part of the run
// (docs/speed.md: 20-32% of it at 2.2M vertices). Tunables are read at start-up only, hence the
// restart. The output does not change. Skipped when the tunable is already set (either way),
// when SRMESH_HUGE_PAGES=0, unless the kernel gives huge pages on request only ("[madvise]";
// with "[always]" they come without asking, with "[never]" not at all), and when the restart
// fails.
void restart_with_huge_pages_for_large_inputs(int argc, char** argv)
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const char* wanted = std::getenv("SRMESH_HUGE_PAGES");
  if ((tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) ||
    (wanted && std::strcmp(wanted, "0") == 0) || !has_large_file_argument(argc, argv))
  {
    return;
  }
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(thp, mode);
  if (mode.find("[madvise]") == std::string::npos)
  {
    return; // "[always]" needs no request, "[never]" grants none
  }
  const std::string old = tunables ? tunables : "";
  const std::string value = (old.empty() ? "" : old + ":") + "glibc.malloc.hugetlb=1";
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
  {
    return;
  }
  ::execv("/proc/self/exe", argv);
  // The restart failed: run as we are.
  if (tunables)
  {
    ::setenv("GLIBC_TUNABLES", old.c_str(), 1);
  }
  else
  {
    ::unsetenv("GLIBC_TUNABLES");
  }
}

void print_help()
{
  std::cout << "usage: srmesh <command> [arguments]   (srmesh <command> --help for details)\n\n"
               "commands:\n";
  for (const auto& c : srmesh::cli::commands())
  {
    std::cout << "  " << c.name << std::string(12 - std::min<size_t>(11, std::strlen(c.name)), ' ')
              << c.summary << "\n";
  }
  std::cout << "\nexit codes: 0 success, 2 usage error, 3 unreadable or invalid input, "
               "4 processing failure\n(or an output that could not be written), 130/143/129 "
               "stopped by SIGINT/SIGTERM/SIGHUP\n";
}
} // namespace

int main(int argc, char** argv)
{
  restart_with_huge_pages_for_large_inputs(argc, argv);
  // Every stage allocates and frees arrays of tens of MB on a large mesh (topologies, trees,
  // conversions). With glibc's default dynamic mmap threshold each of them is a fresh mapping
  // that is page-faulted in and zeroed again; at half a million vertices that was a large part
  // of the run (docs/speed.md). Blocks up to 32 MB (the largest threshold glibc accepts) now
  // come from the heap, and freed memory is kept for reuse instead of being trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  // Filters report errors through events the commands turn into one line of their own; VTK's
  // console output is silenced (not GlobalWarningDisplayOff: that would disable the events).
  srmesh::cli::quiet_vtk_output();
  // A stopped run removes its temporaries; a file over `ulimit -f` is a write error, not a kill.
  srmesh::cli::install_signal_handlers();
  // Outputs are renamed into place only once the whole command has succeeded.
  srmesh::cli::hold_outputs();
  if (argc < 2)
  {
    print_help();
    std::cerr << "srmesh: error: no command given\n";
    return srmesh::cli::kUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help")
  {
    print_help();
    return 0;
  }
  for (const auto& c : srmesh::cli::commands())
  {
    if (name == c.name)
    {
      // Every failure: remove what the run itself put in place, then one "srmesh: error:" line
      // (naming the files at output paths that were kept).
      using srmesh::cli::one_line;
      try
      {
        const int code = c.run(argc - 1, argv + 1);
        // Standard output first: when the results printed there were lost (a full disk, a
        // closed pipe), the run failed and no file is put in place either.
        srmesh::cli::flush_stdout();
        srmesh::cli::commit_outputs();
        return code;
      }
      catch (const srmesh::cli::Failure& f)
      {
        const std::string kept = srmesh::cli::discard_outputs();
        std::cerr << "srmesh: error: " << one_line(f.what() + kept) << std::endl;
        return f.code;
      }
      catch (const std::bad_alloc&)
      {
        const std::string kept = srmesh::cli::discard_outputs();
        std::cerr << "srmesh: error: " << one_line("out of memory" + kept) << std::endl;
        return srmesh::cli::kProcessing;
      }
      catch (const std::exception& e)
      {
        const std::string kept = srmesh::cli::discard_outputs();
        std::cerr << "srmesh: error: " << one_line(e.what() + kept) << std::endl;
        return srmesh::cli::kProcessing;
      }
      catch (...)
      {
        const std::string kept = srmesh::cli::discard_outputs();
        std::cerr << "srmesh: error: " << one_line("unknown failure" + kept) << std::endl;
        return srmesh::cli::kProcessing;
      }
    }
  }
  std::cerr << "srmesh: error: unknown command '" << name << "' (see srmesh --help)\n";
  return srmesh::cli::kUsage;
}
