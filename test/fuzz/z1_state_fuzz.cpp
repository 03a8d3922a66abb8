// libFuzzer target: a Z1 state datagram of any length through the decoder and the B1 + Z1
// backend's state check: whatever it passes on as a RobotState must be finite.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "hal/unitree/z1_messages.hpp"
#include "hal/unitree_backend/b1z1_state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ace::unitree;
  z1::RecvState s;
  if (!z1::decode_recv_state(std::span<const std::uint8_t>(data, size), s)) return 0;
  ace::robot::RobotState out;
  const Z1StateCheck check = z1_to_robot_state(s, out);
  if (check == Z1StateCheck::NonFinite) return 0;
  if (out.arm_count != z1::kJoints) std::abort();
  for (std::size_t j = 0; j < z1::kJoints; ++j) {
    if (!std::isfinite(out.arm[j])) std::abort();
  }
  if ((check == Z1StateCheck::MotorError) != (out.robot_error != 0)) std::abort();
  (void)z1::to_string(s.state);
  return 0;
}
