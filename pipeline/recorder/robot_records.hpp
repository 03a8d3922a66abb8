#pragma once
// From the robot interface's types to recorder rows. One robot side fills a contiguous block of
// the row: its arm joints, then its hand joints; a bimanual row puts the left side at offset 0
// and the right side after it. /observations/qpos takes the measured state, /action the command
// that went out (after the safety chain).

#include <cstddef>

#include "hal/robot/robot_types.hpp"
#include "pipeline/recorder/records.hpp"

namespace ace::recorder {

// Joints one side occupies in a row.
constexpr std::size_t side_width(const robot::RobotCommand& c) noexcept {
  return static_cast<std::size_t>(c.arm_count) + c.hand_count;
}

// Writes the side at `offset` of qpos and action; returns false (writing nothing) when the
// side would not fit in kMaxJoints.
bool fill_side(ControlRecord& row, std::size_t offset, const robot::RobotState& measured,
               const robot::RobotCommand& sent) noexcept;

}  // namespace ace::recorder
