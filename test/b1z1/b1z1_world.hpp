#pragma once
// The simulated B1 and Z1 behind a Clock, on real loopback UDP sockets: sleeping (the backend's
// set-up waits) or advance() moves simulated time in 1 ms ticks, and every tick lets both sims
// answer what arrived and move.

#include <memory>

#include "firmware_like/clock.hpp"
#include "hal/unitree/sims.hpp"
#include "hal/unitree_backend/b1z1_backend.hpp"

#include <CppUTest/TestHarness.h>

namespace ace::unitree::test {

inline net::Endpoint loopback(std::uint16_t port) {
  net::Endpoint e;
  CHECK_TRUE(net::parse_endpoint("127.0.0.1", port, e).is_ok());
  return e;
}

class B1Z1World final : public Clock {
 public:
  static constexpr Nanos kTick = kNanosPerMilli;

  B1Z1World() {
    CHECK_TRUE(b1.open(loopback(0)).is_ok());
    CHECK_TRUE(z1.open(loopback(0)).is_ok());
  }

  B1Z1Config config() {
    B1Z1Config c;
    c.b1.local = loopback(0);
    c.b1.robot = b1.socket().local();
    c.z1.local = loopback(0);
    c.z1.robot = z1.socket().local();
    c.clock = this;
    return c;
  }

  Nanos now() noexcept override { return t; }
  void sleep_until(Nanos deadline) noexcept override {
    while (t < deadline) tick();
  }
  void advance(Nanos d) noexcept { sleep_until(t + d); }
  void tick() noexcept {
    b1.step(1e-3);
    z1.step(1e-3);
    t += kTick;
  }

  B1Sim b1;
  Z1Sim z1;
  Nanos t = kNanosPerSecond;
};

}  // namespace ace::unitree::test
