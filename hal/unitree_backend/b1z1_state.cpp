#include "hal/unitree_backend/b1z1_state.hpp"

#include <cmath>

namespace ace::unitree {

Z1StateCheck z1_to_robot_state(const z1::RecvState& s, robot::RobotState& out) noexcept {
  for (const z1::JointState& j : s.joints) {
    if (!std::isfinite(j.position)) return Z1StateCheck::NonFinite;
  }
  std::int32_t motor_error = 0;
  out.arm_count = static_cast<std::uint8_t>(z1::kJoints);
  out.hand_count = 0;
  for (std::size_t j = 0; j < z1::kJoints; ++j) {
    out.arm[j] = s.joints[j].position;
    for (const z1::MotorState& m : s.joints[j].motors) {
      const std::int32_t link = (m.connected >> 6) & 0x3;
      const std::int32_t code = m.error != 0 ? m.error : link << 8;
      if (motor_error == 0 && code != 0) motor_error = code;
    }
  }
  out.robot_error = motor_error;
  out.robot_warning = 0;
  out.robot_state = static_cast<std::int32_t>(s.state);
  return motor_error != 0 ? Z1StateCheck::MotorError : Z1StateCheck::Ok;
}

}  // namespace ace::unitree
