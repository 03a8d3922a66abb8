#pragma once
// Control loop, last stage: what the ROS 2 topics (pipeline/ros2) show of the run. Every
// `every` cycles it copies the robot arms' measured state and last sent command, the
// exoskeleton wrists and hands and the mapped targets into a RosFrame and writes it into the
// topics' latest-value channel: wait-free and allocation-free, so the topics' thread and the ROS
// graph behind it can never hold the loop.

#include <array>
#include <cstdint>

#include "app/run/motion_stage.hpp"
#include "app/run/robot_stage.hpp"
#include "firmware_like/stage.hpp"
#include "pipeline/ros2/ros_frame.hpp"

namespace ace::app {

struct RosTapInputs {
  const MotionStage* motion = nullptr;
  std::array<const RobotStage*, 2> robots{};  // null: no such robot arm
  std::array<bool, 2> hand_measured{};        // the robot reports its hand joints
  std::array<bool, 2> exo{};                  // exoskeleton arms in use
};

class RosTapStage final : public Stage {
 public:
  RosTapStage(RosTapInputs in, ros2::RosFrameChannel& out, std::uint64_t every)
      : in_(in), out_(out), every_(every < 1 ? 1 : every) {}
  const char* name() const noexcept override { return "ros2 tap"; }
  void step(const CycleInfo& cycle) noexcept override;
  std::uint64_t frames() const noexcept { return frames_; }

 private:
  RosTapInputs in_;
  ros2::RosFrameChannel& out_;
  std::uint64_t every_;
  ros2::RosFrame frame_{};
  std::uint64_t frames_ = 0;
};

}  // namespace ace::app
