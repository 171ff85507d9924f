#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace objsearch {

/// Misuse and bad input. The message says what is wrong, where (file, field,
/// index) and why, in one line: control characters it quotes from the input
/// (a newline or a NUL in an id) are written as `\n`, `\r`, `\t` or `\xNN`.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(one_line(message)) {}

 private:
  static std::string one_line(const std::string& message) {
    std::string out;
    out.reserve(message.size());
    for (const char ch : message) {
      const auto c = static_cast<unsigned char>(ch);
      if (c >= 0x20 && c != 0x7f) out += ch;
      else if (ch == '\n') out += "\\n";
      else if (ch == '\r') out += "\\r";
      else if (ch == '\t') out += "\\t";
      else {
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02x", c);
        out += hex;
      }
    }
    return out;
  }
};

}  // namespace objsearch
