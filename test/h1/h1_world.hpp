#pragma once
// The simulated far ends of an H1 arm backend, behind a Clock: sleeping (the backend's set-up
// waits) or advance() moves simulated time in 1 ms ticks, and every tick steps the MIT motors on
// the loopback CAN bus and moves bytes between the pty and the simulated Inspire hand.

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <memory>

#include "firmware_like/clock.hpp"
#include "hal/can/loopback_can.hpp"
#include "hal/inspire/hand_sim.hpp"
#include "hal/mit/mit_motor_sim.hpp"
#include "hal/serial/pty.hpp"

namespace ace::h1::test {

class H1World final : public Clock {
 public:
  static constexpr Nanos kTick = kNanosPerMilli;

  H1World()
      : bus(std::make_unique<can::LoopbackBus>()),
        motors(std::make_unique<mit::MitMotorBusSim>()) {}
  ~H1World() override {
    if (watch_fd >= 0) ::close(watch_fd);
  }

  // Opens the pty; false on failure.
  bool open_hand(const inspire::HandSimConfig& config = {}) {
    hand = std::make_unique<inspire::HandSim>(config);
    if (!pty.open().is_ok()) return false;
    // A second descriptor on the slave, only to wait until the hand's reply is readable there.
    watch_fd = ::open(pty.slave_path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    return watch_fd >= 0;
  }

  Nanos now() noexcept override { return t; }
  void sleep_until(Nanos deadline) noexcept override {
    while (t < deadline) tick();
  }
  void advance(Nanos d) noexcept { sleep_until(t + d); }

  void tick() noexcept {
    motors->step(bus->b(), 1e-3);
    if (hand) pump_hand();
    t += kTick;
  }

  std::unique_ptr<can::LoopbackBus> bus;
  std::unique_ptr<mit::MitMotorBusSim> motors;
  serial::PtyMaster pty;
  std::unique_ptr<inspire::HandSim> hand;
  int watch_fd = -1;
  Nanos t = kNanosPerSecond;

 private:
  // The pty hands bytes over through a kernel work queue: the waits are bounded, so a loaded
  // machine cannot turn into spurious timeouts on the simulated clock.
  void pump_hand() noexcept {
    pollfd p{pty.fd(), POLLIN, 0};
    (void)::poll(&p, 1, 2);
    std::uint8_t buf[512];
    for (;;) {
      const ssize_t n = ::read(pty.fd(), buf, sizeof buf);
      if (n <= 0) break;
      hand->receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
    }
    hand->step(1e-3);
    const std::size_t out = hand->take_output(buf);
    if (out > 0 && ::write(pty.fd(), buf, out) == static_cast<ssize_t>(out)) {
      pollfd q{watch_fd, POLLIN, 0};
      (void)::poll(&q, 1, 50);
    }
  }
};

}  // namespace ace::h1::test
