#pragma once
// Private: what base and arm planning share to use OMPL deterministically
// and quietly.
//
// Determinism. Every ompl::RNG takes its seed from one process-wide seed
// generator when it is constructed, so the samples of a query depend on how
// many RNGs the process made before it. We reseed each RNG a query uses from
// the query's own seed instead: the state samplers (the space's sampler
// allocator makes SeededSampler, each allocation with the next seed of the
// query), and the path simplifier's own RNG (SeededSimplifier).
// RRTConnect's draws all come from its state sampler (its own rng_ member is
// not drawn from in 1.5.2), and its trees use NearestNeighborsLinear (GNAT, the
// default, picks pivots with its own unseedable RNG, so ties could depend on
// it). With the same seed the same sequence of samples, validity checks and
// shortcuts follows, whatever ran before in the process. Only a wall-clock
// limit can break this (a query that succeeds just before its time limit may
// fail on a slower run), so simplification runs a fixed number of rounds,
// not a time budget.
//
// Quiet. OMPL logs through one process-wide output handler; QuietOmpl
// installs a silent one (and LOG_NONE) for its lifetime and restores the
// user's when the last concurrent QuietOmpl ends, so callers' own OMPL
// logging is not muted afterwards. (OMPL messages of other threads are muted
// while a planning call runs.)
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>

#include "objsearch/random.hpp"
#include "objsearch/run_context.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

namespace objsearch::motion::detail {

/// An OMPL query bounded by work, not by the clock, so that its outcome is
/// the same on any machine under any load: it stops after `iterations`
/// calls of its termination condition (RRTConnect asks once per
/// iteration), or when the run is cancelled or past its time limit. The
/// clock is only a safety net: a query still running after `safety_s`
/// stops and safety_tripped() says so, and the caller fails loudly
/// (finishing it would make the build depend on the machine's speed).
class BoundedQuery {
 public:
  BoundedQuery(long long iterations, double safety_s, const RunContext& ctx)
      : iterations_(iterations), safety_s_(safety_s), ctx_(ctx), start_(std::chrono::steady_clock::now()) {}
  ompl::base::PlannerTerminationCondition condition() {
    return ompl::base::PlannerTerminationCondition([this] {
      if (++calls_ > iterations_) return true;
      if ((calls_ & 63) == 0) {
        if (ctx_.termination.time_or_cancel() != StopReason::none) return true;
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > safety_s_)
          return safety_tripped_ = true;
      }
      return false;
    });
  }
  bool safety_tripped() const { return safety_tripped_; }
  long long calls() const { return calls_; }

 private:
  long long iterations_;
  double safety_s_;
  const RunContext& ctx_;
  std::chrono::steady_clock::time_point start_;
  long long calls_ = 0;
  bool safety_tripped_ = false;
};

/// OMPL seeds are 32-bit in effect (std::mt19937); 0 is avoided.
inline std::uint_fast32_t ompl_seed(std::uint64_t seed) {
  const auto s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  return s == 0 ? 1u : s;
}

/// A uniform sampler over a real vector space whose RNG is seeded by us.
class SeededSampler : public ompl::base::RealVectorStateSampler {
 public:
  SeededSampler(const ompl::base::StateSpace* space, std::uint64_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(ompl_seed(seed));
  }
};

/// Makes `space` allocate SeededSamplers: the k-th allocation of this space
/// gets stream_seed(seed, k). Allocation order is fixed by the algorithm, so the
/// seeds are too.
inline void seed_samplers(ompl::base::StateSpace& space, std::uint64_t seed) {
  auto count = std::make_shared<std::uint64_t>(0);
  space.setStateSamplerAllocator([seed, count](const ompl::base::StateSpace* s) -> ompl::base::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, stream_seed(seed, (*count)++));
  });
}

/// OMPL's path simplifier with its RNG seeded by us.
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed) : PathSimplifier(si) {
    rng_.setLocalSeed(ompl_seed(seed));
  }
};

/// Shortens `path` with a fixed amount of work (no clock): vertex
/// short-cuts, then rounds of short-cuts between random points on the
/// segments (`attempts` tries each, stopping after `patience` fruitless
/// ones in a row) while a round still helps, at most `rounds`. OMPL's own
/// default of one try per path vertex is too few for paths of a handful of
/// vertices.
inline void simplify_fixed(ompl::geometric::PathSimplifier& simplifier, ompl::geometric::PathGeometric& path,
                           unsigned attempts, unsigned patience, int rounds) {
  simplifier.reduceVertices(path);
  simplifier.collapseCloseVertices(path);
  for (int r = 0; r < rounds && simplifier.shortcutPath(path, attempts, patience, 1.0); ++r) {
  }
  simplifier.reduceVertices(path);
}

/// Silences OMPL's console for its lifetime (see the file comment).
class QuietOmpl {
 public:
  QuietOmpl() {
    std::lock_guard<std::mutex> lock(state().mutex);
    if (state().depth++ == 0) {
      state().saved_handler = ompl::msg::getOutputHandler();
      state().saved_level = ompl::msg::getLogLevel();
      ompl::msg::useOutputHandler(&state().silent);
      ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    }
  }
  ~QuietOmpl() {
    std::lock_guard<std::mutex> lock(state().mutex);
    if (--state().depth == 0) {
      ompl::msg::setLogLevel(state().saved_level);
      ompl::msg::useOutputHandler(state().saved_handler);
    }
  }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  struct Silent : ompl::msg::OutputHandler {
    void log(const std::string&, ompl::msg::LogLevel, const char*, int) override {}
  };
  struct State {
    std::mutex mutex;
    int depth = 0;
    ompl::msg::OutputHandler* saved_handler = nullptr;
    ompl::msg::LogLevel saved_level = ompl::msg::LOG_INFO;
    Silent silent;
  };
  static State& state() {
    static State s;  // one per process: the handler it guards is one per process
    return s;
  }
};

}  // namespace objsearch::motion::detail
