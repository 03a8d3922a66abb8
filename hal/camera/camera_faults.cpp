#include "hal/camera/camera_faults.hpp"

#include <algorithm>
#include <cstring>

namespace ace::camera {
namespace {

constexpr CameraFaultInfo kInfo[] = {
    {"camera_lost",
     "the camera vanished (unplugged or driver gone); frames stop, consumers hold, and the "
     "device is reopened when it returns"},
    {"camera_stale", "no frame for longer than the stage's stale_after; consumers hold"},
    {"camera_dropped", "frames were lost before the last one (sequence gap); the newest is used"},
    {"camera_corrupt", "the last frame was flagged by the driver or failed to decode; skipped"},
};
static_assert(sizeof(kInfo) / sizeof(kInfo[0]) == static_cast<std::size_t>(CameraFault::Count));

}  // namespace

const CameraFaultInfo& camera_fault_info(CameraFault f) noexcept {
  return kInfo[static_cast<std::size_t>(f)];
}

std::size_t format_camera_faults(std::uint32_t bits, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  std::size_t len = 0;
  auto put = [&](const char* text) {
    const std::size_t n = std::min(size - 1 - len, std::strlen(text));
    std::memcpy(out + len, text, n);
    len += n;
  };
  if (bits == 0) put("none");
  for (std::size_t i = 0; i < static_cast<std::size_t>(CameraFault::Count); ++i) {
    if ((bits & (std::uint32_t{1} << i)) == 0) continue;
    if (len > 0) put(",");
    put(kInfo[i].name);
  }
  out[len] = '\0';
  return len;
}

}  // namespace ace::camera
