#include "hal/can/can_frame.hpp"

namespace ace::can {

bool is_valid_fd_length(std::uint8_t len) noexcept {
  if (len <= 8) return true;
  switch (len) {
    case 12:
    case 16:
    case 20:
    case 24:
    case 32:
    case 48:
    case 64:
      return true;
    default:
      return false;
  }
}

bool is_valid(const Frame& frame) noexcept {
  const std::uint32_t id_mask = frame.extended ? kExtendedIdMask : kStandardIdMask;
  if ((frame.id & ~id_mask) != 0) return false;
  if (frame.fd) return !frame.remote && is_valid_fd_length(frame.len);
  if (frame.bit_rate_switch) return false;
  return frame.len <= kClassicMaxData;
}

bool passes(const Filter& filter, const Frame& frame) noexcept {
  if (filter.extended != frame.extended) return false;
  return (frame.id & filter.mask) == (filter.id & filter.mask);
}

}  // namespace ace::can
