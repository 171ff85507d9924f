#pragma once
// Private: the Embree device, wrapped once. Embree reports errors through a
// callback; ours throws objsearch::Error (Embree's API functions catch their
// own exceptions and call the handler from C++, so the throw propagates to
// the caller of the failing rtc* function).
#include <embree3/rtcore.h>

#include <memory>

namespace objsearch::perception::detail {

struct DeviceDeleter {
  void operator()(RTCDeviceTy* d) const { rtcReleaseDevice(d); }
};
struct SceneDeleter {
  void operator()(RTCSceneTy* s) const { rtcReleaseScene(s); }
};
using DevicePtr = std::unique_ptr<RTCDeviceTy, DeviceDeleter>;
using ScenePtr = std::unique_ptr<RTCSceneTy, SceneDeleter>;

/// A new device with the throwing error handler installed.
DevicePtr make_device();
/// Throws if the device has a pending error (belt and braces after calls
/// whose errors Embree only records).
void check_device(RTCDevice device, const char* what);
/// Flush denormals to zero in the calling thread, as Embree asks of every
/// thread that traces.
void set_flush_to_zero();

}  // namespace objsearch::perception::detail
