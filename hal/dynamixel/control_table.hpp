#pragma once
// XL330-M288-T control table: the addresses and sizes the HAL uses (e-manual, XL330-M288-T).

#include <cstdint>

namespace ace::dxl::xl330 {

inline constexpr std::uint16_t kModelNumber = 0;  // 2 bytes, read-only
inline constexpr std::uint16_t kFirmwareVersion = 6;
inline constexpr std::uint16_t kId = 7;
inline constexpr std::uint16_t kBaudRate = 8;
inline constexpr std::uint16_t kReturnDelayTime = 9;  // unit 2 us
inline constexpr std::uint16_t kDriveMode = 10;
inline constexpr std::uint16_t kOperatingMode = 11;
inline constexpr std::uint16_t kTorqueEnable = 64;
inline constexpr std::uint16_t kLed = 65;
inline constexpr std::uint16_t kStatusReturnLevel = 68;
inline constexpr std::uint16_t kHardwareErrorStatus = 70;
inline constexpr std::uint16_t kPresentVelocity = 128;  // 4 bytes, signed, 0.229 rpm
inline constexpr std::uint16_t kPresentPosition = 132;  // 4 bytes, signed, pulse
inline constexpr std::uint16_t kPositionTrajectory = 140;
inline constexpr std::uint16_t kTableSize = 228;  // up to and including Indirect Data 20

inline constexpr std::uint16_t kModelNumberValue = 1200;
inline constexpr std::uint8_t kOperatingModePosition = 3;
inline constexpr std::uint8_t kOperatingModeExtendedPosition = 4;
inline constexpr int kTicksPerTurn = 4096;
inline constexpr unsigned kReturnDelayUnitUs = 2;

// Baud Rate register value -> bits per second; 0 for a value the XL330 does not define.
constexpr std::uint32_t baud_from_register(std::uint8_t value) {
  switch (value) {
    case 0:
      return 9600;
    case 1:
      return 57600;
    case 2:
      return 115200;
    case 3:
      return 1000000;
    case 4:
      return 2000000;
    case 5:
      return 3000000;
    case 6:
      return 4000000;
    default:
      return 0;
  }
}

// Bits per second -> Baud Rate register value; -1 when the XL330 cannot run at that rate.
constexpr int register_from_baud(std::uint32_t baud) {
  for (int v = 0; v <= 6; ++v) {
    if (baud_from_register(static_cast<std::uint8_t>(v)) == baud) return v;
  }
  return -1;
}

}  // namespace ace::dxl::xl330
