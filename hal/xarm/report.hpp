#pragma once
// The push reports of ports 30001/30002/30003: a u32 BE total length, then state/mode, the
// command count and fp32 LE blocks. The real-time report (30003) is 87 bytes, 135 with a
// force-torque sensor; the normal/rich reports (30001/30002) add brake/enable bits and the
// error and warning codes from byte 87.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/xarm/registers.hpp"

namespace ace::xarm {

constexpr std::size_t kRealReportSize = 87;
constexpr std::size_t kNormalReportMinSize = 91;  // up to and including the warning code

enum class ReportKind : std::uint8_t { RealTime, Normal };

enum class ReportError : std::uint8_t {
  None,
  TooShort,        // shorter than the layout needs
  LengthMismatch,  // the length prefix disagrees with the frame size
};

const char* report_error_name(ReportError e) noexcept;

struct Report {
  std::uint32_t length = 0;
  std::uint8_t state = 0;  // ControllerState value
  std::uint8_t mode = 0;
  std::uint16_t command_count = 0;
  std::array<double, kJoints> joints{};   // [rad]
  std::array<double, 6> tcp_pose{};       // x, y, z [mm], roll, pitch, yaw [rad]
  std::array<double, kJoints> torques{};  // joint torques or currents
  bool has_codes = false;                 // Normal reports only
  std::uint8_t brake_bits = 0;
  std::uint8_t enable_bits = 0;
  std::uint8_t error_code = 0;
  std::uint8_t warning_code = 0;
};

// `frame` is one whole report, length prefix included.
ReportError decode_report(std::span<const std::uint8_t> frame, ReportKind kind,
                          Report& out) noexcept;

// Writes an 87-byte real-time report (the mock's side). Returns 0 when `out` is too small.
std::size_t encode_real_report(const Report& r, std::span<std::uint8_t> out) noexcept;

}  // namespace ace::xarm
