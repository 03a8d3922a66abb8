#pragma once
// What every robot backend exchanges with the pipeline: a stamped joint command and a stamped
// measured state. Fixed-size so that a cycle never allocates; the counts say how many entries
// are meaningful.

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"

namespace ace::robot {

constexpr std::size_t kMaxArmJoints = 8;
constexpr std::size_t kMaxHandJoints = 12;

struct RobotCommand {
  Nanos stamp = 0;  // CLOCK_MONOTONIC time the target was computed
  std::uint8_t arm_count = 0;
  std::uint8_t hand_count = 0;
  std::array<double, kMaxArmJoints> arm{};    // joint position targets [rad]
  std::array<double, kMaxHandJoints> hand{};  // gripper or hand targets [rad or m, per robot]
};

struct RobotState {
  Nanos stamp = 0;  // CLOCK_MONOTONIC time the state was received
  std::uint8_t arm_count = 0;
  std::uint8_t hand_count = 0;
  std::array<double, kMaxArmJoints> arm{};  // measured joint positions [rad]
  std::array<double, kMaxHandJoints> hand{};
  // The robot's own codes, untranslated (0: none). Their meaning is per robot.
  std::int32_t robot_error = 0;
  std::int32_t robot_warning = 0;
  // The controller's own state and mode numbers (per robot; -1 when it has none).
  std::int32_t robot_state = -1;
  std::int32_t robot_mode = -1;
  std::uint64_t sequence = 0;  // counts states received since configure
};

}  // namespace ace::robot
