#include "objsearch/search/termination.hpp"

#include "objsearch/error.hpp"

namespace objsearch {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::none: return "none";
    case StopReason::time: return "time";
    case StopReason::expansions: return "expansions";
    case StopReason::memory: return "memory";
    case StopReason::cancelled: return "cancelled";
  }
  return "?";
}

StopReason stop_reason_from_string(const std::string& text) {
  for (StopReason r : {StopReason::none, StopReason::time, StopReason::expansions, StopReason::memory,
                       StopReason::cancelled})
    if (text == to_string(r)) return r;
  throw Error("unknown stop reason '" + text + "'");
}

}  // namespace objsearch
