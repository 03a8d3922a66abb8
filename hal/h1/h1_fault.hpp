#pragma once
// Why the H1 arm backend stopped: a finer name than the generic RobotError it maps to, so that
// a log line says which device failed (a joint, the CAN bus, the hand).

#include <cstdint>

namespace ace::h1 {

enum class H1Fault : std::uint8_t {
  None,
  MotorSilent,   // a joint did not answer within joint_stale_after   (report_timeout)
  BusOff,        // the CAN controller left the bus                    (socket_error)
  BusError,      // the transport refused frames for another reason    (socket_error)
  TxFull,        // the controller's transmit queue was full           (send_blocked)
  HandSilent,    // no completed hand read within the hand's stale_after (report_timeout)
  HandCorrupt,   // hand replies failed their checksum/CRC repeatedly   (malformed_reply)
  HandPortLost,  // the hand's serial adapter went away                 (socket_error)
  HandError,     // the hand's ERROR register reports a fault           (controller_error)
};

const char* h1_fault_name(H1Fault f) noexcept;

}  // namespace ace::h1
