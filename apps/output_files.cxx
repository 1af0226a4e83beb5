#include "output_files.h"

#include "cli.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

namespace srmesh
{
namespace cli
{
namespace
{
// ---------------------------------------------------------------------------------------------
// The paths a signal handler must remove: a fixed table, since a handler may not allocate or
// lock. A slot is written completely before its state says it is in use (state is the last
// store, behind a signal fence), and only the main thread writes the table.
enum SlotState : int
{
  kFree = 0,
  kFile = 1,      ///< a temporary file: unlinked
  kDirectory = 2, ///< a directory this run created: removed when empty, after the files
};
struct Slot
{
  char path[4096];
  volatile std::sig_atomic_t state;
};
constexpr int kSlots = 256;
Slot g_slots[kSlots];
// Set while commit_outputs() renames: a signal then may come after some of the renames.
volatile std::sig_atomic_t g_committing = 0;

int take_slot(const std::string& path, SlotState state)
{
  if (path.size() >= sizeof g_slots[0].path)
  {
    throw processing_error("cannot write '" + path + "': the path is too long");
  }
  for (int i = 0; i < kSlots; ++i)
  {
    if (g_slots[i].state == kFree)
    {
      std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
      std::atomic_signal_fence(std::memory_order_seq_cst);
      g_slots[i].state = state;
      return i;
    }
  }
  throw processing_error("cannot write '" + path + "': more than " + std::to_string(kSlots) +
    " output files in one run");
}

void free_slot(int slot)
{
  if (slot >= 0)
  {
    g_slots[slot].state = kFree;
  }
}

// Async-signal-safe: unlink, rmdir, write and _exit only.
extern "C" void on_stop_signal(int sig)
{
  for (int i = 0; i < kSlots; ++i)
  {
    if (g_slots[i].state == kFile)
    {
      ::unlink(g_slots[i].path);
    }
  }
  for (int i = kSlots - 1; i >= 0; --i) // the inner directories were made last
  {
    if (g_slots[i].state == kDirectory)
    {
      ::rmdir(g_slots[i].path);
    }
  }
  const char* what = sig == SIGINT ? "srmesh: error: interrupted (SIGINT)"
    : sig == SIGTERM               ? "srmesh: error: terminated (SIGTERM)"
    : sig == SIGPIPE               ? "srmesh: error: standard output closed (SIGPIPE)"
                                   : "srmesh: error: hung up (SIGHUP)";
  const char* note = g_committing ? ", some outputs may be in place already\n"
                                  : ", no output written\n";
  ssize_t ignored = ::write(STDERR_FILENO, what, std::strlen(what));
  ignored = ::write(STDERR_FILENO, note, std::strlen(note));
  (void)ignored;
  ::_exit(128 + sig);
}

// ---------------------------------------------------------------------------------------------
struct Held
{
  std::string path, tmp;
  int slot;
};
bool g_hold = false;
std::vector<Held> g_held;
std::vector<std::string> g_committed;
struct MadeDirectory
{
  std::string path;
  int slot;
};
std::vector<MadeDirectory> g_made_dirs;
std::vector<std::string> g_inputs;

bool same_file(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  return a == b ||
    (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
      sa.st_ino == sb.st_ino);
}

// PATH.tmp-PID.EXT: the extension stays last (some tools look at it), the PID keeps two runs
// writing the same output apart.
std::string temporary_name(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return path + ".tmp-" + std::to_string(::getpid()) + (has_ext ? path.substr(dot) : "");
}

void rename_held(const Held& h)
{
  if (std::rename(h.tmp.c_str(), h.path.c_str()) != 0)
  {
    const int err = errno;
    std::string done;
    for (const std::string& p : g_committed)
    {
      done += (done.empty() ? "" : ", ") + ("'" + p + "'");
    }
    throw processing_error("cannot write '" + h.path + "': " + std::strerror(err) +
      (done.empty() ? "" : " (already replaced: " + done + ")"));
  }
  g_committed.push_back(h.path);
}
} // namespace

void install_signal_handlers()
{
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // SIGPIPE too: "srmesh stats M -o OUT | true" must not leave OUT's temporary.
  for (int sig : { SIGINT, SIGTERM, SIGHUP, SIGPIPE })
  {
    sigaddset(&sa.sa_mask, sig); // one handler at a time
  }
  for (int sig : { SIGINT, SIGTERM, SIGHUP, SIGPIPE })
  {
    ::sigaction(sig, &sa, nullptr);
  }
  std::signal(SIGXFSZ, SIG_IGN);
}

void hold_outputs()
{
  g_hold = true;
}

void note_input(const std::string& path)
{
  g_inputs.push_back(path);
}

std::string input_named_by(const std::string& path)
{
  for (const std::string& in : g_inputs)
  {
    if (same_file(in, path))
    {
      return in;
    }
  }
  return "";
}

void write_output_file(const std::string& path, const void* data, std::size_t size)
{
  const std::string input = input_named_by(path);
  if (!input.empty())
  {
    throw usage_error("cannot write '" + path + "': it is the input '" + input +
      "' (choose another output path)");
  }
  // A second write of the same path in one run replaces the first one's temporary.
  for (auto it = g_held.begin(); it != g_held.end(); ++it)
  {
    if (it->path == path)
    {
      ::unlink(it->tmp.c_str());
      free_slot(it->slot);
      g_held.erase(it);
      break;
    }
  }
  const std::string tmp = temporary_name(path);
  // The slot first: from the moment the file exists, a signal removes it.
  const int slot = take_slot(tmp, kFile);
  int fd = -1;
  const auto fail = [&](int err) {
    if (fd >= 0)
    {
      ::close(fd);
    }
    ::unlink(tmp.c_str());
    free_slot(slot);
    throw processing_error("cannot write '" + path + "': " + std::strerror(err));
  };
  // O_EXCL: never write through whatever sits at the temporary's name (a stale temporary of a
  // killed run with the same PID is replaced once).
  const int flags = O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC;
  fd = ::open(tmp.c_str(), flags, 0666);
  if (fd < 0 && errno == EEXIST && ::unlink(tmp.c_str()) == 0)
  {
    fd = ::open(tmp.c_str(), flags, 0666);
  }
  if (fd < 0)
  {
    fail(errno);
  }
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0)
  {
    const ssize_t n = ::write(fd, p, std::min<std::size_t>(left, std::size_t(1) << 30));
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      fail(n < 0 ? errno : EIO);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // The bytes must be on the disk before the rename makes them the output (a crash between
  // the two must not leave an empty file at the output path).
  // EINVAL: a file system without fsync (then close is the last check).
  if (::fsync(fd) != 0 && errno != EINVAL)
  {
    fail(errno);
  }
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0)
  {
    fail(errno);
  }
  Held h{ path, tmp, slot };
  if (g_hold)
  {
    g_held.push_back(h);
    return;
  }
  try
  {
    rename_held(h);
  }
  catch (...)
  {
    ::unlink(tmp.c_str());
    free_slot(slot);
    throw;
  }
  free_slot(slot);
}

int make_output_directory(const std::string& dir)
{
  if (::mkdir(dir.c_str(), 0777) != 0)
  {
    return errno;
  }
  g_made_dirs.push_back({ dir, -1 });
  g_made_dirs.back().slot = take_slot(dir, kDirectory);
  return 0;
}

void prepare_output_directory(
  const std::string& option, const std::string& dir, const std::vector<std::string>& names)
{
  // Made now, before the work (a failed or stopped run removes it again while it is empty).
  const int made = make_output_directory(dir);
  if (made != 0 && made != EEXIST)
  {
    throw usage_error(option + ": cannot create '" + dir + "': " + std::strerror(made));
  }
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    throw usage_error(option + ": '" + dir + "' is not a directory");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
  {
    throw usage_error(option + ": '" + dir + "' is not writable");
  }
  for (const std::string& name : names)
  {
    const std::string path = dir + "/" + name;
    if (!input_named_by(path).empty())
    {
      throw usage_error(option + ": cannot write '" + path + "': it is the input '" +
        input_named_by(path) + "' (choose another directory)");
    }
    if (::lstat(path.c_str(), &st) == 0)
    {
      throw usage_error(option + ": '" + dir + "' already holds " + name +
        " (choose a new or empty directory; nothing is overwritten)");
    }
  }
}

void commit_outputs()
{
  // Taken off the list one by one: what discard_held_outputs() finds after a failed rename is
  // only what was not renamed.
  g_committing = 1;
  while (!g_held.empty())
  {
    const Held h = g_held.front();
    try
    {
      rename_held(h);
    }
    catch (...)
    {
      g_committing = 0;
      throw;
    }
    g_held.erase(g_held.begin());
    free_slot(h.slot);
  }
  g_committing = 0;
  for (const MadeDirectory& d : g_made_dirs)
  {
    free_slot(d.slot); // the run succeeded: its directories stay
  }
  g_made_dirs.clear();
}

void discard_held_outputs()
{
  for (const Held& h : g_held)
  {
    ::unlink(h.tmp.c_str());
    free_slot(h.slot);
  }
  g_held.clear();
  for (auto it = g_made_dirs.rbegin(); it != g_made_dirs.rend(); ++it)
  {
    ::rmdir(it->path.c_str()); // only when empty: a file someone else put there stays
    free_slot(it->slot);
  }
  g_made_dirs.clear();
}

bool output_committed(const std::string& path)
{
  return std::find(g_committed.begin(), g_committed.end(), path) != g_committed.end();
}

void flush_stdout()
{
  errno = 0;
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout);
  const int err = errno;
  std::cout.flush();
  if (failed || !std::cout)
  {
    throw processing_error(std::string("cannot write the standard output: ") +
      (err != 0 ? std::strerror(err) : "write error"));
  }
}

} // namespace cli
} // namespace srmesh
