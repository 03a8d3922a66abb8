#include "pipeline/recorder/robot_records.hpp"

#include <algorithm>

namespace ace::recorder {

bool fill_side(ControlRecord& row, std::size_t offset, const robot::RobotState& measured,
               const robot::RobotCommand& sent) noexcept {
  const std::size_t arm = sent.arm_count, hand = sent.hand_count;
  if (arm > robot::kMaxArmJoints || hand > robot::kMaxHandJoints ||
      offset + arm + hand > kMaxJoints)
    return false;
  for (std::size_t j = 0; j < arm; ++j) {
    row.action[offset + j] = sent.arm[j];
    // A state with fewer joints than the command leaves zeros rather than stale values.
    row.qpos[offset + j] = j < measured.arm_count ? measured.arm[j] : 0.0;
  }
  for (std::size_t j = 0; j < hand; ++j) {
    row.action[offset + arm + j] = sent.hand[j];
    row.qpos[offset + arm + j] = j < measured.hand_count ? measured.hand[j] : 0.0;
  }
  return true;
}

}  // namespace ace::recorder
