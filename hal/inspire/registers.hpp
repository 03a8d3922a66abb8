#pragma once
// Register map of the Inspire RH56 dexterous hands (RH56DFX and relatives), as the public
// third-party drivers agree on it. Addresses are byte addresses: a block of six 16-bit values
// occupies 12 bytes, a block of six 8-bit values 6. Values are 0..1000 (1000 = open).

#include <cstdint>

namespace ace::inspire {

inline constexpr int kActuators = 6;  // little, ring, middle, index, thumb bend, thumb rotation
inline constexpr const char* kActuatorNames[kActuators] = {
    "little", "ring", "middle", "index", "thumb_bend", "thumb_rotation"};

namespace reg {
inline constexpr std::uint16_t kHandId = 1000;
inline constexpr std::uint16_t kClearError = 1004;
inline constexpr std::uint16_t kSave = 1005;
inline constexpr std::uint16_t kResetParameters = 1006;
inline constexpr std::uint16_t kForceSensorCalibration = 1009;
inline constexpr std::uint16_t kAngleSet = 1486;     // 6 x u16, 0..1000; 0xFFFF = leave unchanged
inline constexpr std::uint16_t kForceSet = 1498;     // 6 x u16, grasp force limit 0..1000
inline constexpr std::uint16_t kSpeedSet = 1522;     // 6 x u16, 0..1000
inline constexpr std::uint16_t kAngleAct = 1546;     // 6 x u16, measured
inline constexpr std::uint16_t kForceAct = 1582;     // 6 x u16, measured
inline constexpr std::uint16_t kError = 1606;        // 6 x u8, fault bits per actuator
inline constexpr std::uint16_t kStatus = 1612;       // 6 x u8
inline constexpr std::uint16_t kTemperature = 1618;  // 6 x u8, °C
inline constexpr std::uint16_t kFirst = 1000;
inline constexpr std::uint16_t kEnd = 1624;  // one past the last byte modelled
}  // namespace reg

inline constexpr std::uint16_t kValueMax = 1000;
inline constexpr std::uint16_t kLeaveUnchanged = 0xFFFF;

}  // namespace ace::inspire
