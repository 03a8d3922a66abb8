#include "hal/h1/h1_fault.hpp"

namespace ace::h1 {

const char* h1_fault_name(H1Fault f) noexcept {
  switch (f) {
    case H1Fault::None:
      return "none";
    case H1Fault::MotorSilent:
      return "motor_silent";
    case H1Fault::BusOff:
      return "bus_off";
    case H1Fault::BusError:
      return "bus_error";
    case H1Fault::TxFull:
      return "tx_full";
    case H1Fault::HandSilent:
      return "hand_silent";
    case H1Fault::HandCorrupt:
      return "hand_corrupt";
    case H1Fault::HandPortLost:
      return "hand_port_lost";
    case H1Fault::HandError:
      return "hand_error";
  }
  return "unknown";
}

}  // namespace ace::h1
