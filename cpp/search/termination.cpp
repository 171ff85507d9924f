#include "objsearch/search/termination.hpp"

#include <malloc.h>
#include <unistd.h>
#if defined(__SANITIZE_ADDRESS__)
// libasan's; GCC ships no header declaring it (clang's allocator_interface.h does).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

#include <cstdio>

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

std::size_t resident_bytes() {
  // statm: size resident shared ... in pages; one read(2) of a short line.
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int got = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  if (got != 2) return 0;
  static const long page = sysconf(_SC_PAGESIZE);
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(page > 0 ? page : 4096);
}

std::size_t heap_in_use_bytes() {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's allocator replaces glibc's: mallinfo2 reads zeros.
  return __sanitizer_get_current_allocated_bytes();
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
#else
  return 0;
#endif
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
