#pragma once
// What every planner and every build stage is run with: the seed, the
// threads, where progress goes, when to stop, and where an anytime
// planner's improvements go. Options structs hold only what describes the
// problem or the method; everything about the run is here, once.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "objsearch/problem/plan.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {

/// (stage, done, total): `done` of `total` items of `stage` are finished.
/// Called from any thread, never from two at once.
using ProgressCallback = std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;
/// Every improved solution of an anytime planner, on the planning thread.
using ImprovementCallback = std::function<void(const Improvement&)>;

struct RunContext {
  /// Every randomised step derives its seed from this one (stream_seed).
  std::uint64_t seed = 1;
  /// Worker threads for parallel stages (0: all cores). Results never
  /// depend on it.
  int threads = 0;
  ProgressCallback progress;
  /// Time, expansion and memory limits and the cancel flag.
  Termination termination;
  ImprovementCallback on_improvement;

  void report(const std::string& stage, std::size_t done, std::size_t total) const {
    if (progress) progress(stage, done, total);
  }
  void improved(const Improvement& improvement) const {
    if (on_improvement) on_improvement(improvement);
  }
  /// For work with no partial result: throws Stopped, naming `what`, once
  /// the cancel flag is set or the time limit has passed. Any thread.
  void throw_if_stopped(const std::string& what) const;
  /// The same context with another seed (a sub-task's own stream).
  RunContext with_seed(std::uint64_t other) const {
    RunContext c = *this;
    c.seed = other;
    return c;
  }
};

/// Progress from several worker threads, serialised: each call reports one
/// more finished item of `total`.
class ProgressCounter {
 public:
  ProgressCounter(const RunContext& ctx, std::string stage, std::size_t total)
      : ctx_(ctx), stage_(std::move(stage)), total_(total) {}
  void step() {
    if (!ctx_.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    ctx_.progress(stage_, ++done_, total_);
  }

 private:
  const RunContext& ctx_;
  std::string stage_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

}  // namespace objsearch
