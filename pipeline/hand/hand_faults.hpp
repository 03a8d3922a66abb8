#pragma once
// The hand stage's named fault bits, raised and cleared by HandTrackerStage on every camera
// frame. Consumers hold their last command while any of them is active.

#include <cstddef>
#include <cstdint>

namespace ace::hand {

enum class HandFault : std::uint8_t {
  Lost,       // no hand in the frame (or the tracker lost it); palm detection runs each frame
  WrongSide,  // a hand is there but labelled as the other side; its keypoints are not used
  NoFrame,    // the camera frame was unusable (not RGB24, invalid) or inference failed
  Count
};

struct HandFaultInfo {
  const char* name;
  const char* message;
};

const HandFaultInfo& hand_fault_info(HandFault f) noexcept;

constexpr std::uint32_t hand_fault_bit(HandFault f) noexcept {
  return std::uint32_t{1} << static_cast<unsigned>(f);
}

// Comma-separated names of the set bits ("none" when empty), NUL-terminated and truncated to
// fit; allocation-free. Returns the length written.
std::size_t format_hand_faults(std::uint32_t bits, char* out, std::size_t size) noexcept;

}  // namespace ace::hand
