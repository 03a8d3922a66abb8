#include "hal/unitree_backend/b1z1_fault.hpp"

namespace ace::unitree {

const char* b1z1_fault_name(B1Z1Fault f) noexcept {
  switch (f) {
    case B1Z1Fault::None:
      return "none";
    case B1Z1Fault::B1Silent:
      return "b1_silent";
    case B1Z1Fault::Z1Silent:
      return "z1_silent";
    case B1Z1Fault::B1SendFailed:
      return "b1_send_failed";
    case B1Z1Fault::Z1SendFailed:
      return "z1_send_failed";
    case B1Z1Fault::Z1Refused:
      return "z1_refused";
    case B1Z1Fault::Z1LeftJointCtrl:
      return "z1_left_jointctrl";
    case B1Z1Fault::Z1MotorError:
      return "z1_motor_error";
    case B1Z1Fault::Z1BadState:
      return "z1_bad_state";
  }
  return "unknown";
}

}  // namespace ace::unitree
