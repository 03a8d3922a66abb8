#include "hal/can/can_transport.hpp"

namespace ace::can {

const char* to_string(SendResult r) noexcept {
  switch (r) {
    case SendResult::Sent:
      return "sent";
    case SendResult::TxBufferFull:
      return "transmit buffer full";
    case SendResult::BusOff:
      return "bus-off";
    case SendResult::InvalidFrame:
      return "invalid frame";
    case SendResult::Error:
      return "error";
  }
  return "?";
}

const char* to_string(BusState s) noexcept {
  switch (s) {
    case BusState::Active:
      return "error-active";
    case BusState::Warning:
      return "error-warning";
    case BusState::Passive:
      return "error-passive";
    case BusState::BusOff:
      return "bus-off";
  }
  return "?";
}

}  // namespace ace::can
