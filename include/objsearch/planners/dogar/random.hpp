#pragma once
// Dogar et al.'s baseline: remove a uniformly random accessible object until
// every cell is revealed. Seeded by the run context's seed, and portable
// (the same plan for a seed on every platform: splitmix64, no std
// distributions).
#include "objsearch/planners/dogar/single_keyplace.hpp"
#include "objsearch/planners/planner.hpp"

namespace objsearch::dogar {

Plan random_plan(const CompiledProblem& problem, const NoOptions& options, const RunContext& ctx);
const Planner& random_planner();

}  // namespace objsearch::dogar
