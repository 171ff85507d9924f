#include "objsearch/run_context.hpp"

namespace objsearch {

void RunContext::throw_if_stopped(const std::string& what) const {
  const StopReason r = termination.time_or_cancel();
  if (r == StopReason::none) return;
  throw Stopped(r, what + ": stopped (" + std::string(r == StopReason::cancelled ? "cancelled" : "time limit") + ")");
}

}  // namespace objsearch
