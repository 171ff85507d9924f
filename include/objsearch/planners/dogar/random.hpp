#pragma once
// Dogar et al.'s baseline: remove a uniformly random accessible object until
// every cell is revealed. Seeded and portable (the same plan for a seed on
// every platform: no std::uniform_int_distribution).
#include <cstdint>

#include "objsearch/planners/dogar/single_keyplace.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::dogar {

struct RandomSettings {
  std::uint64_t seed = 0;
};

Plan random_plan(const Problem& problem, const CompiledProblem& cp, const RandomSettings& settings,
                 const Termination& termination);

}  // namespace objsearch::dogar
