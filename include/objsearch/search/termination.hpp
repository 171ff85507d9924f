#pragma once
// When work must stop: time, expansions, memory, or a cancel flag that
// another thread (Python's Ctrl-C handler) sets.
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

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  double time_limit_s = std::numeric_limits<double>::infinity();
  long long max_expansions = -1;       ///< negative: no limit
  std::size_t memory_limit_bytes = 0;  ///< 0: no limit
  const std::atomic<bool>* cancel = nullptr;

  Termination() : start_(Clock::now()) {}
  /// Restarts the clock (plan() does when a planner starts).
  void restart() { start_ = Clock::now(); }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// For a search, cheap enough at every expansion: the clock and the flag
  /// are read every 256 calls. Not for several threads at once.
  StopReason check(long long expansions, std::size_t memory_bytes) const {
    if (max_expansions >= 0 && expansions >= max_expansions) return StopReason::expansions;
    if (memory_limit_bytes && memory_bytes > memory_limit_bytes) return StopReason::memory;
    if ((++calls_ & 255) == 0 || expansions == 0) return time_or_cancel();
    return StopReason::none;
  }
  /// The cancel flag and the clock only, read now; safe from any thread.
  StopReason time_or_cancel() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) return StopReason::cancelled;
    if (elapsed_s() > time_limit_s) return StopReason::time;
    return StopReason::none;
  }

 private:
  Clock::time_point start_;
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
