#pragma once
// A second thread for the best-first search's parallel rounds
// (best_first.hpp): the caller posts one job, does its own share, then
// waits for the job. Rounds last tens of microseconds, so both sides spin
// (yielding after a while, for a loaded machine) instead of sleeping on a
// condition variable, whose wake-up costs as much as a round.
#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <utility>

#include "objsearch/search/worker_slot.hpp"

namespace objsearch::detail {

class SearchWorker {
 public:
  SearchWorker() : thread_([this] { run(); }) {}
  ~SearchWorker() {
    quit_.store(true, std::memory_order_release);
    thread_.join();
  }
  SearchWorker(const SearchWorker&) = delete;
  SearchWorker& operator=(const SearchWorker&) = delete;

  void post(std::function<void()> job) {
    job_ = std::move(job);
    posted_.store(++round_, std::memory_order_release);
  }
  /// Blocks until the posted job has run; rethrows what it threw.
  void wait() {
    for (int spins = 0; done_.load(std::memory_order_acquire) != round_; ++spins) pause(spins);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  static void pause(int spins) {
    if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
  void run() {
    search_slot = 1;
    long long seen = 0;
    for (;;) {
      long long r;
      for (int spins = 0; (r = posted_.load(std::memory_order_acquire)) == seen; ++spins) {
        if (quit_.load(std::memory_order_acquire)) return;
        pause(spins);
      }
      seen = r;
      try {
        job_();
      } catch (...) {
        error_ = std::current_exception();
      }
      done_.store(r, std::memory_order_release);
    }
  }

  std::function<void()> job_;
  std::exception_ptr error_;
  long long round_ = 0;
  alignas(64) std::atomic<long long> posted_{0};
  alignas(64) std::atomic<long long> done_{0};
  std::atomic<bool> quit_{false};
  alignas(64) std::thread thread_;  ///< last: started once the rest is built
};

}  // namespace objsearch::detail
