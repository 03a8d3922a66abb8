#pragma once
// The CAN transport interface: non-blocking send and receive of frames, acceptance filters,
// and the bus state the controller reports. Backends: SocketCAN (hal/can/socketcan.hpp) and an
// in-process loopback bus for host tests (hal/can/loopback_can.hpp). Codecs for actuators and
// hands sit on top and never see which one they use.

#include <cstdint>
#include <span>

#include "firmware_like/status.hpp"
#include "hal/can/can_frame.hpp"

namespace ace::can {

enum class SendResult : std::uint8_t {
  Sent,
  TxBufferFull,  // the controller's queue is full: the frame was not sent, try next cycle
  BusOff,        // the controller left the bus after too many errors; nothing is sent
  InvalidFrame,  // identifier or length out of range; refused before reaching the bus
  Error,         // any other failure (interface down, socket closed)
};

enum class ReceiveResult : std::uint8_t {
  Frame,  // a data frame was received
  None,   // nothing waiting
  Error,  // the socket failed; see last_error()
};

// What the controller has told us about the bus (through error frames on SocketCAN).
enum class BusState : std::uint8_t { Active, Warning, Passive, BusOff };

struct BusCounters {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t tx_full = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t bus_off_events = 0;
  std::uint64_t no_ack = 0;  // frames nobody acknowledged: no other node powered on the bus
  std::uint64_t rx_overflow = 0;
};

const char* to_string(SendResult r) noexcept;
const char* to_string(BusState s) noexcept;

class Transport {
 public:
  virtual ~Transport() = default;
  // Set-up: at most kMaxFilters filters; an empty list accepts every frame.
  static constexpr std::size_t kMaxFilters = 32;
  virtual Status set_filters(std::span<const Filter> filters) = 0;
  // Per-cycle calls: never block, never allocate.
  virtual SendResult send(const Frame& frame) noexcept = 0;
  virtual ReceiveResult receive(Frame& out) noexcept = 0;
  virtual BusState bus_state() const noexcept = 0;
  virtual const BusCounters& counters() const noexcept = 0;
};

}  // namespace ace::can
