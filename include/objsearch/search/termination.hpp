#pragma once
// When work must stop: time, expansions, memory, or a cancel flag that
// another thread (Python's Ctrl-C handler) sets.
//
// The memory limit bounds what the work adds to the process: its own count
// (a search's pool, table and heap), and, read every 256 checks, the growth
// since restart() of the resident set and of the heap in use, since the
// tables, rehashes and containers the count misses are memory too.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace objsearch {

enum class StopReason { none, time, expansions, memory, cancelled };
const char* to_string(StopReason reason);
StopReason stop_reason_from_string(const std::string& text);  ///< throws Error

/// This process's resident set now, in bytes (Linux: /proc/self/statm);
/// 0 where it cannot be read.
std::size_t resident_bytes();
/// Bytes the C heap has handed out and not taken back (glibc's
/// mallinfo2, or AddressSanitizer's own count in a sanitized build; 0
/// elsewhere). Unlike the resident set, it grows when freed
/// memory is reused, as after an earlier plan in the same process.
std::size_t heap_in_use_bytes();

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  double time_limit_s = std::numeric_limits<double>::infinity();
  long long max_expansions = -1;       ///< negative: no limit
  std::size_t memory_limit_bytes = 0;  ///< 0: no limit
  const std::atomic<bool>* cancel = nullptr;

  Termination() : start_(Clock::now()) {}
  /// Restarts the clock and, with a memory limit, takes the resident set it
  /// counts from (plan() does both when a planner starts).
  void restart() {
    start_ = Clock::now();
    outside_ = 0;
    calls_ = 0;
    read_ = false;
    baseline_ = false;
    if (memory_limit_bytes) take_baseline();
  }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// For a search, cheap enough at every expansion: `memory_bytes` is the
  /// search's own count, `growth_bytes` what its next growths would add;
  /// the clock, the flag and the resident set are read every 256 calls, and
  /// what the process holds beyond the search's count (its tables, the
  /// compiled problem) is added to the count from then on. Not for several
  /// threads at once.
  StopReason check(long long expansions, std::size_t memory_bytes, std::size_t growth_bytes = 0) const {
    if (max_expansions >= 0 && expansions >= max_expansions) return StopReason::expansions;
    if (memory_limit_bytes && memory_bytes + growth_bytes + outside_ > memory_limit_bytes) return StopReason::memory;
    if ((++calls_ & 255) == 0 || expansions == 0) {
      if (const StopReason r = time_or_cancel(); r != StopReason::none) return r;
      if (memory_limit_bytes) {
        const std::size_t grown = recent_memory_growth();
        outside_ = grown > memory_bytes ? grown - memory_bytes : 0;
        if (grown > memory_limit_bytes) return StopReason::memory;
      }
    }
    return StopReason::none;
  }
  /// The flag and the clock read now, and the memory at most once a
  /// millisecond: for work that checks every few thousand steps. Not for
  /// several threads at once.
  StopReason check_now() const {
    if (const StopReason r = time_or_cancel(); r != StopReason::none) return r;
    if (memory_limit_bytes && recent_memory_growth() > memory_limit_bytes) return StopReason::memory;
    return StopReason::none;
  }
  /// The larger growth of the process's resident set or heap in use since
  /// restart() (or, without one, since the first read): process-wide, so
  /// plans running at once in one process count each other's memory.
  std::size_t memory_growth() const {
    if (!baseline_) take_baseline();
    const std::size_t resident = resident_bytes(), heap = heap_in_use_bytes();
    return std::max(resident > resident_at_start_ ? resident - resident_at_start_ : 0,
                    heap > heap_at_start_ ? heap - heap_at_start_ : 0);
  }
  /// memory_growth(), read again only a millisecond after the last read
  /// (mallinfo2 walks the heap's free lists).
  std::size_t recent_memory_growth() const {
    const Clock::time_point now = Clock::now();
    if (!read_ || now - last_read_ >= std::chrono::milliseconds(1)) {
      last_growth_ = memory_growth();
      last_read_ = now;
      read_ = true;
    }
    return last_growth_;
  }
  /// The cancel flag and the clock only, read now; safe from any thread.
  StopReason time_or_cancel() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) return StopReason::cancelled;
    if (elapsed_s() > time_limit_s) return StopReason::time;
    return StopReason::none;
  }

 private:
  void take_baseline() const {
    resident_at_start_ = resident_bytes();
    heap_at_start_ = heap_in_use_bytes();
    baseline_ = true;
  }

  Clock::time_point start_;
  mutable std::size_t resident_at_start_ = 0, heap_at_start_ = 0;
  mutable bool baseline_ = false, read_ = false;
  mutable Clock::time_point last_read_;
  mutable std::size_t last_growth_ = 0;
  mutable std::size_t outside_ = 0;  ///< resident beyond the search's own count, at the last read
  mutable unsigned calls_ = 0;
};

/// Thrown by work that cannot return a partial result (a build stage) when
/// its termination says stop.
class Stopped : public std::runtime_error {
 public:
  Stopped(StopReason reason, const std::string& what) : std::runtime_error(what), reason_(reason) {}
  StopReason reason() const { return reason_; }

 private:
  StopReason reason_;
};

/// Work that takes no Termination of its own (reading, validating and
/// compiling a problem) polls the calling thread's: a StopScope sets it for
/// its lifetime (the Python bindings do, for Ctrl-C and a whole command's
/// time limit). Scopes nest; none set: poll() never stops.
class StopScope {
 public:
  explicit StopScope(const Termination* termination);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;
  /// Throws Stopped, naming `what` was stopped, when the current thread's
  /// termination says stop (its flag or its clock). Reads the clock: call it
  /// every few thousand steps of a loop, not at each.
  static void poll(const char* what);

 private:
  const Termination* previous_;
};

}  // namespace objsearch
