#include "hal/dynamixel/joint_map.hpp"

#include <cmath>
#include <numbers>

#include "hal/dynamixel/control_table.hpp"

namespace ace::dxl {
namespace {
constexpr double kRadPerTick = 2.0 * std::numbers::pi / xl330::kTicksPerTurn;
constexpr std::int64_t kTurn = xl330::kTicksPerTurn;
}  // namespace

double JointUnwrapper::angle(std::int32_t ticks, const JointCalibration& c) const {
  return c.sign * static_cast<double>(ticks + turn_ticks_) * kRadPerTick + c.offset_rad;
}

void JointUnwrapper::place_near(std::int32_t ticks, const JointCalibration& c,
                                double reference_rad) {
  turn_ticks_ = 0;
  const double q = angle(ticks, c);
  const double turns = std::round(c.sign * (reference_rad - q) / (2.0 * std::numbers::pi));
  turn_ticks_ = static_cast<std::int64_t>(turns) * kTurn;
  previous_ = ticks + turn_ticks_;
  have_previous_ = true;
}

void JointUnwrapper::update(std::int32_t ticks) {
  std::int64_t now = ticks + turn_ticks_;
  if (have_previous_) {
    const std::int64_t delta = now - previous_;
    if (delta > kTurn / 2 || delta < -kTurn / 2) {
      const std::int64_t wraps = (delta + (delta > 0 ? kTurn / 2 : -kTurn / 2)) / kTurn;
      turn_ticks_ -= wraps * kTurn;
      now = ticks + turn_ticks_;
    }
  }
  previous_ = now;
  have_previous_ = true;
}

}  // namespace ace::dxl
