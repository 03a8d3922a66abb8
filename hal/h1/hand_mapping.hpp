#pragma once
// The hand targets of a RobotCommand for an Inspire hand: one value per actuator in [0, 1],
// 0 = closed and 1 = open, which is the hand's own 0..1000 angle scale divided by 1000 (its
// 1000 is open). Out-of-range values clamp; the command chain has rejected non-finite ones.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ace::h1 {

inline std::uint16_t hand_unit_to_angle(double unit) noexcept {
  if (!std::isfinite(unit)) return 1000;  // never reached through the chain; open is harmless
  return static_cast<std::uint16_t>(std::lround(std::clamp(unit, 0.0, 1.0) * 1000.0));
}

inline double hand_angle_to_unit(std::uint16_t angle) noexcept {
  return static_cast<double>(std::min<std::uint16_t>(angle, 1000)) / 1000.0;
}

}  // namespace ace::h1
