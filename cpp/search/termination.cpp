#include "objsearch/search/termination.hpp"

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

}  // namespace objsearch
