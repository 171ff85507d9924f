#pragma once
// Planners by name, for the CLI, Python and the benchmarks. Each planner is
// one entry beside its code (PlannerEntry<Options>): its description, its
// typed parameters and its typed run(). The registry is the list of those
// entries; objsearch::plan() looks one up, parses the user's settings into
// its options, compiles the problem, runs it and evaluates the steps.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "objsearch/planners/parameters.hpp"
#include "objsearch/problem/compiled.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch {

struct PlannerInfo {
  PlannerInfo() = default;
  PlannerInfo(std::string name_, std::string description_, bool single_keyplace_only_ = true,
              bool proves_optimality_ = false, bool anytime_ = false)
      : name(std::move(name_)), description(std::move(description_)), single_keyplace_only(single_keyplace_only_),
        proves_optimality(proves_optimality_), anytime(anytime_) {}

  std::string name;
  std::string description;
  bool single_keyplace_only = true;  ///< Dogar et al.'s setting: one key-place
  bool proves_optimality = false;    ///< status optimal when it finishes
  bool anytime = false;              ///< reports improvements as it goes
  std::vector<ParameterInfo> parameters;
};

/// One registered planner.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual const PlannerInfo& info() const = 0;
  /// Throws Error for a setting the planner does not have or a value out of its range.
  virtual void check(const ParameterValues& values) const = 0;
  /// Parses `values` into the planner's options (Error on a bad one) and plans.
  virtual Plan run(const CompiledProblem& problem, const ParameterValues& values, const RunContext& ctx) const = 0;
};

/// A planner made of an options struct, its parameters and a typed run.
/// `preset` holds the fields this entry fixes (two entries may share a run:
/// omega2-astar and omega2-arastar differ in `anytime`).
template <class Options>
class PlannerEntry final : public Planner {
 public:
  using Run = Plan (*)(const CompiledProblem&, const Options&, const RunContext&);
  PlannerEntry(PlannerInfo info, ParameterSet<Options> parameters, Run run, Options preset = Options{})
      : info_(std::move(info)), parameters_(std::move(parameters)), run_(run), preset_(std::move(preset)) {
    info_.parameters = parameters_.info(preset_);
  }
  const PlannerInfo& info() const override { return info_; }
  void check(const ParameterValues& values) const override { (void)options(values); }
  Plan run(const CompiledProblem& problem, const ParameterValues& values, const RunContext& ctx) const override {
    return run_(problem, parameters_.parse(info_.name, values, preset_), ctx);
  }
  /// The options `values` give (for callers that run the typed function).
  Options options(const ParameterValues& values = {}) const { return parameters_.parse(info_.name, values, preset_); }

 private:
  PlannerInfo info_;
  ParameterSet<Options> parameters_;
  Run run_;
  Options preset_;
};

/// For planners without parameters.
struct NoOptions {};

/// Every registered planner: the built-in ones in a fixed order, then the
/// ones added with register_planner.
std::vector<const Planner*> planners();
std::vector<PlannerInfo> planner_list();
/// Throws Error listing the planners when `name` is none of them.
const Planner& find_planner(const std::string& name);
/// Adds a planner of the caller's (it must outlive every use). Throws Error
/// when its name is taken.
void register_planner(const Planner& planner);

/// Plans with the named planner. Unknown planners and settings, and
/// problems the planner cannot take, throw Error. The steps come back with
/// their durations and revealed weights (from evaluate()); cost is the
/// planner's own figure, which the tests compare with evaluate().
Plan plan(const Problem& problem, const std::string& planner = "connected-components",
          const ParameterValues& settings = {}, const RunContext& ctx = {});

}  // namespace objsearch
