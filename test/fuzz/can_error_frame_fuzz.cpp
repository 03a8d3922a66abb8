// libFuzzer target: arbitrary SocketCAN error frames (what a misbehaving controller driver or a
// hostile node on a shared bus can make the kernel deliver) through the decoder behind
// SocketCan::receive. Every frame must be counted exactly once, the state must stay one of the
// four bus states, and bus-off / restart must win as the decoder documents.

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "hal/can/error_frame.hpp"

using namespace ace::can;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  BusState state = BusState::Active;
  BusCounters counters;
  std::uint64_t frames = 0, bus_off = 0, no_ack = 0;
  // Each 12-byte chunk is one frame: 4 bytes of error class (little-endian, masked as the
  // socket masks the identifier), 8 bytes of payload, of which the first (class byte % 9) count.
  for (std::size_t at = 0; at + 12 <= size; at += 12) {
    const std::uint32_t error_class =
        (static_cast<std::uint32_t>(data[at]) | static_cast<std::uint32_t>(data[at + 1]) << 8 |
         static_cast<std::uint32_t>(data[at + 2]) << 16 |
         static_cast<std::uint32_t>(data[at + 3]) << 24) &
        CAN_ERR_MASK;
    const std::size_t len = data[at] % 9;
    decode_error_frame(error_class, std::span<const std::uint8_t>(&data[at + 4], len), state,
                       counters);
    ++frames;
    if ((error_class & CAN_ERR_BUSOFF) != 0) ++bus_off;
    if ((error_class & CAN_ERR_ACK) != 0) ++no_ack;
    if ((error_class & CAN_ERR_RESTARTED) != 0 && state != BusState::Active) std::abort();
    if ((error_class & CAN_ERR_BUSOFF) != 0 && (error_class & CAN_ERR_RESTARTED) == 0 &&
        state != BusState::BusOff) {
      std::abort();
    }
    if (static_cast<int>(state) > static_cast<int>(BusState::BusOff)) std::abort();
  }
  if (counters.error_frames != frames || counters.bus_off_events != bus_off ||
      counters.no_ack != no_ack || counters.rx_overflow > frames) {
    std::abort();
  }
  if (counters.sent != 0 || counters.received != 0 || counters.tx_full != 0) std::abort();
  return 0;
}
