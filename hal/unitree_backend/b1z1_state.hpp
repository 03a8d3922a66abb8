#pragma once
// The Z1 controller's state as a RobotState, with the checks the backend acts on: every joint
// position finite (the decoder takes values as they come), and the motors' own error reports.

#include <cstdint>

#include "hal/robot/robot_types.hpp"
#include "hal/unitree/z1_messages.hpp"

namespace ace::unitree {

enum class Z1StateCheck : std::uint8_t { Ok, NonFinite, MotorError };

// Fills the arm (7 entries, the gripper last), robot_state and robot_error of `out`:
// robot_error is the first motor error byte, else that motor's link bits (6-7: 1 disconnected,
// 2 CRC error) shifted left by 8, else 0. On NonFinite `out` is left alone.
Z1StateCheck z1_to_robot_state(const z1::RecvState& s, robot::RobotState& out) noexcept;

}  // namespace ace::unitree
