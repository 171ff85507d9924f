#include "embree_device.hpp"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <string>

#include "objsearch/error.hpp"

namespace objsearch::perception::detail {
namespace {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "error";
}

void on_error(void*, RTCError code, const char* message) {
  throw Error(std::string("Embree: ") + error_name(code) + (message ? std::string(": ") + message : std::string()));
}

}  // namespace

DevicePtr make_device() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) throw Error(std::string("Embree: cannot create a device: ") + error_name(rtcGetDeviceError(nullptr)));
  DevicePtr owned(device);
  rtcSetDeviceErrorFunction(device, on_error, nullptr);
  return owned;
}

void check_device(RTCDevice device, const char* what) {
  RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throw Error(std::string("Embree: ") + what + ": " + error_name(code));
}

void set_flush_to_zero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace objsearch::perception::detail
