#pragma once
// The ARA* parameters every anytime planner declares alike.
#include "objsearch/planners/parameters.hpp"
#include "objsearch/search/arastar.hpp"

namespace objsearch::detail {

/// `access` maps the planner's options to its AraStarOptions.
template <class Options, class Access>
void declare_arastar_parameters(ParameterSet<Options>& params, Access access) {
  params
      .number(
          "initial_epsilon", [access](Options& o) -> double& { return access(o).initial_epsilon; }, 1.0,
          1e6, "ARA*'s first inflation")
      .number(
          "epsilon_step", [access](Options& o) -> double& { return access(o).epsilon_step; }, 1e-9, 1e6,
          "how much epsilon drops per iteration");
}

}  // namespace objsearch::detail
