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

namespace {
thread_local const Termination* current_termination = nullptr;
}

StopScope::StopScope(const Termination* termination) : previous_(current_termination) {
  current_termination = termination;
}

StopScope::~StopScope() { current_termination = previous_; }

void StopScope::poll(const char* what) {
  if (!current_termination) return;
  const StopReason reason = current_termination->time_or_cancel();
  if (reason == StopReason::cancelled) throw Stopped(reason, std::string(what) + ": cancelled");
  if (reason == StopReason::time)
    throw Stopped(reason, std::string(what) + ": stopped at the time limit");
}

}  // namespace objsearch
