#pragma once
// The Python face of a plan: the C++ Plan with the problem it was made for,
// so that steps and the JSON name key-places and objects by id.
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"
#include "paths.hpp"

namespace objsearch::bindings {

namespace py = pybind11;

/// One step as Python sees it: ids, not indices.
struct StepView {
  std::string action;  ///< "move" or "pick"
  std::string target;  ///< key-place id (move) or object id (pick)
  double duration = 0.0;
  double revealed = 0.0;
};

/// A Problem argument kept as the Python object (a PlanView holds it);
/// its signature says Problem.
class ProblemObject : public py::object {
  PYBIND11_OBJECT_DEFAULT(ProblemObject, object, any_object)
  using object::object;
};

struct PlanView {
  Plan plan;
  py::object problem;  ///< the Problem (kept alive)
  const Problem& source() const { return problem.cast<const Problem&>(); }
};

std::vector<StepView> step_views(const Problem& p, const std::vector<Step>& steps);
/// (action, id) pairs into steps; Error naming the step for an unknown id.
std::vector<Step> steps_from_pairs(const Problem& p, const std::vector<std::pair<std::string, std::string>>& items);

}  // namespace objsearch::bindings

namespace pybind11::detail {
template <>
struct handle_type_name<objsearch::bindings::ProblemObject> {
  static constexpr auto name = make_caster<objsearch::Problem>::name;
};
}  // namespace pybind11::detail
