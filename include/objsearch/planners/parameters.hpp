#pragma once
// A planner's typed parameters (after OMPL's declareParam): each is a name,
// a type, a range or a list of named choices, a line of documentation, and
// a place in the planner's options struct. The default is read from a
// default-constructed options struct, so it is written once, in the struct.
// ParameterSet turns name=value pairs (CLI, Python) into that struct and
// says what is wrong, in one line, when it cannot.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "objsearch/error.hpp"

namespace objsearch {

/// A value as given by a user: a number (booleans as 0/1) or a string.
using ParameterValue = std::variant<double, std::string>;
using ParameterValues = std::map<std::string, ParameterValue>;

enum class ParameterType { number, integer, boolean, choice };
const char* to_string(ParameterType type);

struct ParameterInfo {
  std::string name;
  ParameterType type = ParameterType::number;
  std::string default_value;         ///< as text: "4", "true", "tight"
  double min = -std::numeric_limits<double>::infinity();  ///< number, integer
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  ///< choice
  std::string doc;
  /// "1..24", ">= 1", "one of tight, paper", "true or false".
  std::string range() const;
};

namespace detail {
std::string number_text(double v);
/// The error for a value that breaks a parameter's rule.
[[noreturn]] void bad_parameter(const std::string& planner, const ParameterInfo& p, const std::string& rule);
double number_value(const std::string& planner, const ParameterInfo& p, const ParameterValue& v);
bool boolean_value(const std::string& planner, const ParameterInfo& p, const ParameterValue& v);
}  // namespace detail

template <class Options>
class ParameterSet {
 public:
  /// A real number in [min, max].
  template <class Access>
  ParameterSet& number(const std::string& name, Access access, double min, double max, const std::string& doc) {
    ParameterInfo p = make(name, ParameterType::number, doc);
    p.min = min;
    p.max = max;
    return add(
        p,
        [access](Options& o, const std::string& planner, const ParameterInfo& info, const ParameterValue& v) {
          const double x = detail::number_value(planner, info, v);
          if (!(x >= info.min && x <= info.max)) detail::bad_parameter(planner, info, "must be " + info.range());
          field(access, o) = x;
        },
        [access](const Options& o) { return detail::number_text(read(access, o)); });
  }
  /// An integer in [min, max] (given as a number with no fraction).
  template <class Access>
  ParameterSet& integer(const std::string& name, Access access, long long min, long long max, const std::string& doc) {
    ParameterInfo p = make(name, ParameterType::integer, doc);
    p.min = static_cast<double>(min);
    p.max = static_cast<double>(max);
    return add(
        p,
        [access](Options& o, const std::string& planner, const ParameterInfo& info, const ParameterValue& v) {
          const double x = detail::number_value(planner, info, v);
          if (!(x >= info.min && x <= info.max) || x != std::floor(x))
            detail::bad_parameter(planner, info, "must be an integer " + info.range());
          using T = std::decay_t<decltype(field(access, o))>;
          field(access, o) = static_cast<T>(x);
        },
        [access](const Options& o) { return detail::number_text(static_cast<double>(read(access, o))); });
  }
  /// true or false (given as 1 or 0, or "true" or "false").
  template <class Access>
  ParameterSet& boolean(const std::string& name, Access access, const std::string& doc) {
    return add(
        make(name, ParameterType::boolean, doc),
        [access](Options& o, const std::string& planner, const ParameterInfo& info, const ParameterValue& v) {
          field(access, o) = detail::boolean_value(planner, info, v);
        },
        [access](const Options& o) { return std::string(read(access, o) ? "true" : "false"); });
  }
  /// One of the named values of an enum (given as the name).
  template <class Access, class E>
  ParameterSet& choice(const std::string& name, Access access, std::vector<std::pair<std::string, E>> names,
                       const std::string& doc) {
    ParameterInfo p = make(name, ParameterType::choice, doc);
    for (const auto& n : names) p.choices.push_back(n.first);
    return add(
        p,
        [access, names](Options& o, const std::string& planner, const ParameterInfo& info, const ParameterValue& v) {
          const std::string* text = std::get_if<std::string>(&v);
          if (text)
            for (const auto& [n, value] : names)
              if (n == *text) {
                field(access, o) = value;
                return;
              }
          detail::bad_parameter(planner, info,
                                "must be " + info.range() + (text ? ", not '" + *text + "'" : ", not a number"));
        },
        [access, names](const Options& o) {
          for (const auto& [n, value] : names)
            if (value == read(access, o)) return n;
          return std::string("?");
        });
  }

  /// `base` (the planner's preset: default options, or options with the
  /// fields the planner fixes) with the given values applied. Throws Error
  /// naming the planner and the parameter for an unknown name or a value
  /// that breaks its rule.
  Options parse(const std::string& planner, const ParameterValues& values, Options base = Options{}) const {
    for (const auto& [name, value] : values) {
      const Param* p = find(name);
      if (!p) {
        std::string names;
        for (const Param& q : params_) names += (names.empty() ? "" : ", ") + q.info.name;
        throw Error("planner '" + planner + "' has no setting '" + name + "'" +
                    (names.empty() ? " (it takes none)" : " (settings: " + names + ")"));
      }
      p->set(base, planner, p->info, value);
    }
    return base;
  }
  /// The parameters, their defaults read from `preset`.
  std::vector<ParameterInfo> info(const Options& preset = Options{}) const {
    std::vector<ParameterInfo> out;
    for (const Param& p : params_) {
      out.push_back(p.info);
      out.back().default_value = p.text(preset);
    }
    return out;
  }

 private:
  using Setter = std::function<void(Options&, const std::string&, const ParameterInfo&, const ParameterValue&)>;
  using Getter = std::function<std::string(const Options&)>;
  struct Param {
    ParameterInfo info;
    Setter set;
    Getter text;
  };

  // `access`: a member pointer, or a function from Options& to a field.
  template <class Access>
  static decltype(auto) field(const Access& access, Options& o) {
    if constexpr (std::is_member_object_pointer_v<Access>) return (o.*access);
    else return access(o);
  }
  template <class Access>
  static auto read(const Access& access, const Options& o) {
    Options copy = o;
    return field(access, copy);
  }
  static ParameterInfo make(const std::string& name, ParameterType type, const std::string& doc) {
    ParameterInfo p;
    p.name = name;
    p.type = type;
    p.doc = doc;
    return p;
  }
  ParameterSet& add(ParameterInfo info, Setter set, Getter text) {
    info.default_value = text(Options{});
    params_.push_back(Param{std::move(info), std::move(set), std::move(text)});
    return *this;
  }
  const Param* find(const std::string& name) const {
    for (const Param& p : params_)
      if (p.info.name == name) return &p;
    return nullptr;
  }
  std::vector<Param> params_;
};

}  // namespace objsearch
