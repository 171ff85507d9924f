#pragma once
#include <stdexcept>
#include <string>

namespace objsearch {

/// Misuse and bad input. The message says what is wrong, where (file, field,
/// index) and why, in one line.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace objsearch
