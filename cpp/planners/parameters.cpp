#include "objsearch/planners/parameters.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace objsearch {

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::number: return "number";
    case ParameterType::integer: return "integer";
    case ParameterType::boolean: return "boolean";
    case ParameterType::choice: return "choice";
  }
  return "?";
}

std::string ParameterInfo::range() const {
  switch (type) {
    case ParameterType::boolean: return "true or false";
    case ParameterType::choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case ParameterType::number:
    case ParameterType::integer: break;
  }
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return detail::number_text(min) + ".." + detail::number_text(max);
  if (lo) return ">= " + detail::number_text(min);
  if (hi) return "<= " + detail::number_text(max);
  return "any number";
}

namespace detail {

std::string number_text(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) < 1e15) {  // whole numbers as integers: "20", not "2e+01"
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  // Otherwise the shortest text that reads back as v.
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void bad_parameter(const std::string& planner, const ParameterInfo& p, const std::string& rule) {
  throw Error("planner '" + planner + "': setting '" + p.name + "' " + rule);
}

double number_value(const std::string& planner, const ParameterInfo& p, const ParameterValue& v) {
  if (const double* d = std::get_if<double>(&v)) {
    if (!std::isfinite(*d)) bad_parameter(planner, p, "must be a finite number");
    return *d;
  }
  bad_parameter(planner, p, "must be a number, not '" + std::get<std::string>(v) + "'");
}

bool boolean_value(const std::string& planner, const ParameterInfo& p, const ParameterValue& v) {
  if (const double* d = std::get_if<double>(&v)) {
    if (*d == 0.0 || *d == 1.0) return *d == 1.0;
  } else {
    const std::string& s = std::get<std::string>(v);
    if (s == "true" || s == "false") return s == "true";
  }
  bad_parameter(planner, p, "must be true or false (1 or 0)");
}

}  // namespace detail
}  // namespace objsearch
