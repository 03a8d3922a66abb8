#pragma once
// The camera's named fault bits, raised and cleared by CameraStage each step. Each has a stable
// name for logs and a message that says what happened and what the system does about it.

#include <cstddef>
#include <cstdint>

namespace ace::camera {

enum class CameraFault : std::uint8_t {
  Lost,     // the device vanished; reopen attempts run every reconnect_interval
  Stale,    // no frame for longer than the stage's stale_after
  Dropped,  // the last frame came after a sequence gap
  Corrupt,  // the driver flagged the last frame, or it did not decode
  Count
};

struct CameraFaultInfo {
  const char* name;
  const char* message;
};

const CameraFaultInfo& camera_fault_info(CameraFault f) noexcept;

constexpr std::uint32_t camera_fault_bit(CameraFault f) noexcept {
  return std::uint32_t{1} << static_cast<unsigned>(f);
}

// Comma-separated names of the set bits ("none" when empty), NUL-terminated and truncated to
// fit; allocation-free. Returns the length written.
std::size_t format_camera_faults(std::uint32_t bits, char* out, std::size_t size) noexcept;

}  // namespace ace::camera
