#pragma once
// A CAN or CAN FD frame as the HAL passes it around: fixed size, trivially copyable, so it can
// travel through the executive's rings. Identifiers are 11-bit (standard) or 29-bit (extended).

#include <array>
#include <cstdint>

namespace ace::can {

inline constexpr std::uint32_t kStandardIdMask = 0x7FF;
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFF;
inline constexpr std::uint8_t kClassicMaxData = 8;
inline constexpr std::uint8_t kFdMaxData = 64;

struct Frame {
  std::uint32_t id = 0;   // without flag bits
  bool extended = false;  // 29-bit identifier
  bool remote = false;    // RTR (classic CAN only)
  bool fd = false;        // CAN FD frame
  bool bit_rate_switch = false;
  std::uint8_t len = 0;  // data bytes: 0..8 classic, 0..64 FD (valid FD lengths only)
  std::array<std::uint8_t, kFdMaxData> data{};
};

// CAN FD allows only these lengths above 8: 12, 16, 20, 24, 32, 48, 64.
bool is_valid_fd_length(std::uint8_t len) noexcept;
// True when the identifier fits its format and the length fits the frame type.
bool is_valid(const Frame& frame) noexcept;

// Acceptance filter, as SocketCAN defines it: a frame passes when (id & mask) == (want & mask)
// and its format (standard/extended) matches.
struct Filter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
};
bool passes(const Filter& filter, const Frame& frame) noexcept;

}  // namespace ace::can
