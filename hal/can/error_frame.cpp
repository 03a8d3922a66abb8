#include "hal/can/error_frame.hpp"

#include <linux/can/error.h>

namespace ace::can {

void decode_error_frame(std::uint32_t error_class, std::span<const std::uint8_t> data,
                        BusState& state, BusCounters& counters) noexcept {
  ++counters.error_frames;
  if ((error_class & CAN_ERR_ACK) != 0) ++counters.no_ack;
  if ((error_class & CAN_ERR_CRTL) != 0 && data.size() > 1) {
    const std::uint8_t ctrl = data[1];
    if ((ctrl & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) ++counters.rx_overflow;
    if ((ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      state = BusState::Passive;
    } else if ((ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      state = BusState::Warning;
    } else if ((ctrl & CAN_ERR_CRTL_ACTIVE) != 0) {
      state = BusState::Active;
    }
  }
  if ((error_class & CAN_ERR_BUSOFF) != 0) {
    state = BusState::BusOff;
    ++counters.bus_off_events;
  }
  if ((error_class & CAN_ERR_RESTARTED) != 0) state = BusState::Active;
}

}  // namespace ace::can
