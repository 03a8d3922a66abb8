#pragma once
// Why the B1 + Z1 backend stopped, finer than the RobotError it maps to.

#include <cstdint>

namespace ace::unitree {

enum class B1Z1Fault : std::uint8_t {
  None,
  B1Silent,         // no valid B1 state within stale_after         (report_timeout)
  Z1Silent,         // no valid Z1 state within stale_after         (report_timeout)
  B1SendFailed,     // the B1 command datagram could not be sent    (socket_error)
  Z1SendFailed,     // the Z1 command datagram could not be sent    (socket_error)
  Z1Refused,        // the Z1 controller did not enter JOINTCTRL     (not_ready)
  Z1LeftJointCtrl,  // the Z1 controller left JOINTCTRL while Active (controller_error)
  Z1MotorError,     // a Z1 motor reports an error or a lost link   (controller_error)
  Z1BadState        // the Z1 state holds a non-finite position      (malformed_report)
};

const char* b1z1_fault_name(B1Z1Fault f) noexcept;

}  // namespace ace::unitree
