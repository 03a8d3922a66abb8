#pragma once
// SocketCAN backend: a CAN_RAW socket on one interface (can0, vcan0, ...), non-blocking, with
// acceptance filters, optional CAN FD, and the controller's error frames turned into a bus
// state (error-warning, error-passive, bus-off) and counters.

#include <string>

#include "hal/can/can_transport.hpp"

namespace ace::can {

struct SocketCanOptions {
  std::string interface = "can0";
  bool fd = false;  // exchange CAN FD frames (the interface must have the FD MTU)
};

class SocketCan final : public Transport {
 public:
  SocketCan() = default;
  ~SocketCan() override;
  SocketCan(const SocketCan&) = delete;
  SocketCan& operator=(const SocketCan&) = delete;

  // Opens and binds the socket. Fails with a message that names the interface and the fix:
  // no SocketCAN in the kernel, no such interface, interface down, no FD support.
  Status open(const SocketCanOptions& options);
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

  Status set_filters(std::span<const Filter> filters) override;
  SendResult send(const Frame& frame) noexcept override;
  // Reads at most a bounded number of queued error frames per call before giving up.
  ReceiveResult receive(Frame& out) noexcept override;
  BusState bus_state() const noexcept override { return state_; }
  const BusCounters& counters() const noexcept override { return counters_; }
  // errno of the last failed system call (0 when none).
  int last_errno() const noexcept { return last_errno_; }

 private:
  int fd_ = -1;
  bool fd_mode_ = false;
  std::string interface_;
  BusState state_ = BusState::Active;
  BusCounters counters_;
  int last_errno_ = 0;
};

}  // namespace ace::can
