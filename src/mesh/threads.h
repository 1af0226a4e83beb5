// Worker threads whose exceptions reach the thread that joins them.
//
// An exception that leaves the function of a std::thread calls std::terminate: out of memory in
// a worker (the right half of the closest-point tree, a distance pool) used to abort the program
// instead of ending in "srmesh: error: out of memory" (issue 17). Every worker of the core is
// started through ThreadGroup: what a worker throws is kept and rethrown by join() in the
// joining thread, and a thread that cannot be started (no memory for its stack, no threads
// left) runs its work on the calling thread instead, so the result is the same.
#pragma once

#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace srmesh
{

class ThreadGroup
{
public:
  ThreadGroup() = default;
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;
  /// Waits for the threads still running (the caller is leaving through an exception of its
  /// own, which wins; theirs are dropped). Never lets a joinable std::thread be destroyed.
  ~ThreadGroup() { wait(); }

  /// Runs work() on a new thread, or here when no thread can be started.
  template <class Work>
  void run(Work work)
  {
    auto guarded = [this, work]() mutable {
      try
      {
        work();
      }
      catch (...)
      {
        keep(std::current_exception());
      }
    };
    bool started = false;
    try
    {
      threads_.emplace_back(guarded);
      started = true;
    }
    catch (const std::system_error&)
    {
    }
    catch (const std::bad_alloc&)
    {
    }
    if (!started)
    {
      guarded();
    }
  }

  /// Joins every thread, then rethrows the first exception a worker threw (if any).
  void join()
  {
    wait();
    if (error_)
    {
      std::exception_ptr e = std::move(error_);
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

private:
  void wait()
  {
    for (std::thread& t : threads_)
    {
      if (t.joinable())
      {
        t.join();
      }
    }
    threads_.clear();
  }
  void keep(std::exception_ptr e)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_)
    {
      error_ = std::move(e);
    }
  }

  std::vector<std::thread> threads_;
  std::exception_ptr error_;
  std::mutex mutex_;
};

} // namespace srmesh
