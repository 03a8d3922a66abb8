#include "hal/h1/h1_config.hpp"

#include <string>

#include "hal/robot/robot_types.hpp"

namespace ace::h1 {

Status H1Config::validate() const {
  if (joints.empty() || joints.size() > robot::kMaxArmJoints) {
    return Status::error("h1: 1 to " + std::to_string(robot::kMaxArmJoints) + " arm joints (got " +
                         std::to_string(joints.size()) + ")");
  }
  if (joint_stale_after <= 0) return Status::error("h1: joint_stale_after must be positive");
  if (setup_timeout <= 0) return Status::error("h1: setup_timeout must be positive");
  if (has_hand()) {
    if (hand_baud == 0) return Status::error("h1: hand_baud must be positive");
    if (hand_bad_reply_limit < 1) return Status::error("h1: hand_bad_reply_limit must be >= 1");
    if (hand.reply_timeout <= 0 || hand.stale_after <= 0) {
      return Status::error("h1: hand reply_timeout and stale_after must be positive");
    }
  }
  // Ids, ranges, signs and gains are checked per joint by MitJointBus::configure.
  return Status::ok();
}

}  // namespace ace::h1
