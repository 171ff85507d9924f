#pragma once
// Every rule of docs/problem-format.md, checked on the C++ type. The error
// names the field, the index and the rule, e.g.
//   "objects[2].blocked_by[0]: an object never blocks itself ('box')".
#include <string>

#include "objsearch/problem/problem.hpp"

namespace objsearch {

/// Relative slack of the triangle inequality on travel_time.
inline constexpr double kTriangleSlack = 1e-9;

/// Throws Error on the first broken rule; `source` prefixes the message.
void validate(const Problem& problem, const std::string& source = "problem");

/// The rules that name resolution in the JSON reader needs first (ids
/// non-empty and unique); part of validate().
void validate_ids(const Problem& problem, const std::string& source = "problem");

}  // namespace objsearch
