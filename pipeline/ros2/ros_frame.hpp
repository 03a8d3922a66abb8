#pragma once
// What the ROS 2 topics show of one control cycle: each robot arm's measured and commanded
// joints, each exoskeleton arm's wrist pose and hand keypoints, and each robot arm's mapped
// target. The control loop writes it into a latest-value channel (wait-free, allocation-free);
// the topics' own thread reads the newest one at the publishing rate, so a slow or absent ROS
// graph never reaches the loop, and a subscriber sees current state rather than a backlog.

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/latest_value.hpp"
#include "hal/robot/robot_types.hpp"

namespace ace::ros2 {

struct RosPose {
  bool valid = false;
  Nanos stamp = 0;                   // CLOCK_MONOTONIC capture time of the data behind it
  std::array<double, 3> position{};  // [m]
  std::array<double, 4> rotation{0.0, 0.0, 0.0, 1.0};  // quaternion x, y, z, w
};

struct RosArm {
  bool enabled = false;
  std::uint8_t arm_count = 0;
  std::uint8_t hand_count = 0;
  Nanos measured_stamp = 0;   // when the state arrived (0: none yet)
  Nanos commanded_stamp = 0;  // the sent command's stamp (0: none sent yet)
  std::array<double, robot::kMaxArmJoints + robot::kMaxHandJoints> measured{};  // arm, then hand
  std::array<double, robot::kMaxArmJoints + robot::kMaxHandJoints> commanded{};
  RosPose target;  // the mapping's target for this arm, robot root frame
};

struct RosExo {
  RosPose wrist;  // operator frame
  bool hand_present = false;
  Nanos hand_stamp = 0;                              // camera capture time
  std::array<std::array<float, 3>, 21> keypoints{};  // MediaPipe order, hand wrist frame [m]
};

struct RosFrame {
  Nanos stamp = 0;              // the control cycle that wrote it
  std::array<RosArm, 2> arm{};  // robot left, right
  std::array<RosExo, 2> exo{};  // exoskeleton left, right
};
using RosFrameChannel = LatestValue<RosFrame>;

}  // namespace ace::ros2
