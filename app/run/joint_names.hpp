#pragma once
// The names of a robot arm's joints as the recorder and the ROS 2 topics publish them: the arm
// model's joints along the chain the IK drives, then the end effector's (gripper, or the
// retargeted hand's joints), and whether the backend measures the hand joints at all.

#include <string>
#include <vector>

#include "app/run/run_config.hpp"

namespace ace::app {

// `dof` names; joint_<i> where the model cannot be read (the pipeline then fails to build).
std::vector<std::string> arm_joint_names(const RobotArmSettings& a, int dof);
// `count` names for robot side `side` (0 left); hand_joint_<i> past what the hand model names.
std::vector<std::string> hand_joint_names(const RobotArmSettings& a, int side, int count);
// Whether the backend measures the hand or gripper joints (robot::RobotState::hand_count > 0).
bool hand_measured(const RunConfig& config, int side);

}  // namespace ace::app
