// The Inspire client against the simulated hand over a real pseudo-terminal, in both framings.

#include "hal/inspire/inspire_client.hpp"

#include <CppUTest/TestHarness.h>
#include <poll.h>
#include <unistd.h>

#include "firmware_like/alloc_guard.hpp"
#include "hal/serial/pty.hpp"

using namespace ace;
using namespace ace::inspire;

namespace {
constexpr Nanos kCycle = 10 * kNanosPerMilli;  // a 100 Hz hand loop
}

TEST_GROUP(InspireClient) {
  serial::PtyMaster pty;
  serial::SerialPort port;
  HandSim* sim = nullptr;
  InspireClient client;
  Nanos now = 5 * kNanosPerSecond;

  void start(Framing framing, HandSimConfig cfg = {}) {
    cfg.framing = framing;
    sim = new HandSim(cfg);
    CHECK_TRUE(pty.open().is_ok());
    serial::SerialOptions opt;
    opt.baud = 115200;
    CHECK_TRUE(port.open(pty.slave_path(), opt).is_ok());
    ClientConfig cc;
    cc.framing = framing;
    CHECK_TRUE(client.configure(port, cc).is_ok());
  }
  void teardown() override {
    port.close();
    pty.close();
    delete sim;
  }
  // The far end: move what the host wrote into the hand and the hand's replies back.
  void pump() {
    std::uint8_t buf[512];
    for (;;) {
      const ssize_t n = read(pty.fd(), buf, sizeof buf);
      if (n <= 0) break;
      sim->receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
    }
    const std::size_t out = sim->take_output(buf);
    if (out > 0) CHECK_EQUAL(static_cast<ssize_t>(out), write(pty.fd(), buf, out));
  }
  // The pty hands bytes over through a kernel work queue: wait (bounded) until they are there,
  // so that a loaded machine cannot turn into spurious timeouts on the simulated clock.
  static void wait_readable(int fd) {
    pollfd p{fd, POLLIN, 0};
    (void)poll(&p, 1, 50);
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) {
      client.step(now);
      if (!sim->silent) wait_readable(pty.fd());
      pump();
      sim->step(1e-2);
      if (!sim->silent) wait_readable(port.fd());
      now += kCycle;
    }
  }
};

TEST(InspireClient, ProtocolAMovesTheFingersAndReadsThemBack) {
  start(Framing::ProtocolA);
  client.set_targets({500, 500, 500, 500, 500, 500});
  // 1000 -> 500 at speed 1000 with 0.8 s full travel: 0.4 s, so 60 cycles (0.6 s) is plenty.
  cycles(60);
  CHECK_FALSE(client.stale(now));
  for (int i = 0; i < kActuators; ++i) CHECK_EQUAL(500, client.measurement().angle[i]);
  CHECK_EQUAL(500, sim->u16(reg::kAngleSet));
  CHECK_EQUAL(0u, client.counters().timeouts);
  CHECK_EQUAL(0u, client.counters().bad_replies);
}

TEST(InspireClient, ModbusRtuMovesTheFingersAndReadsThemBack) {
  start(Framing::ModbusRtu);
  client.set_targets({0, 100, 200, 300, 400, 1000});
  cycles(120);
  CHECK_FALSE(client.stale(now));
  const std::uint16_t expect[kActuators] = {0, 100, 200, 300, 400, 1000};
  for (int i = 0; i < kActuators; ++i) CHECK_EQUAL(expect[i], client.measurement().angle[i]);
  CHECK_EQUAL(0u, client.counters().bad_replies);
}

TEST(InspireClient, ErrorBitsAreReadAndClearedOnRequestInBothFramings) {
  for (Framing framing : {Framing::ProtocolA, Framing::ModbusRtu}) {
    start(framing);
    cycles(20);
    CHECK(client.measurement().error_reads > 0);
    CHECK_EQUAL(0, client.measurement().error[4]);
    sim->set_u8(reg::kError + 4, 0x05);
    cycles(2 * (kErrorReadEvery + 2));
    CHECK_EQUAL(0x05, client.measurement().error[4]);
    CHECK_EQUAL(0, client.measurement().error[0]);
    client.request_clear_errors();
    cycles(2 * (kErrorReadEvery + 2));
    CHECK_EQUAL(0, sim->u8(reg::kError + 4));
    CHECK_EQUAL(0, client.measurement().error[4]);
    CHECK_EQUAL(0u, client.counters().bad_replies);
    teardown();
    sim = nullptr;
  }
}

TEST(InspireClient, AFingerStallsOnAnObjectAtTheForceLimit) {
  HandSimConfig cfg;
  cfg.object_at[3] = 600;  // the index finger meets an object at 600
  cfg.stiffness = 4.0;
  start(Framing::ProtocolA, cfg);
  client.set_targets({0, 0, 0, 0, 0, 0});
  cycles(120);
  // FORCE_SET 500 (the default) / stiffness 4 = 125 units of squeeze: it stops at 475.
  CHECK_EQUAL(475, client.measurement().angle[3]);
  CHECK_EQUAL(500, client.measurement().force[3]);
  CHECK_EQUAL(0, client.measurement().angle[0]);
}

TEST(InspireClient, ACorruptReplyIsCountedAndTheNextTransactionRecovers) {
  start(Framing::ProtocolA);
  cycles(4);
  sim->corrupt_next_reply = true;
  cycles(6);
  CHECK_TRUE(client.counters().bad_replies + client.counters().timeouts >= 1);
  const auto updates = client.measurement().updates;
  cycles(4);
  CHECK_TRUE(client.measurement().updates > updates);
  CHECK_FALSE(client.stale(now));
}

TEST(InspireClient, ASilentHandTimesOutAndGoesStale) {
  start(Framing::ModbusRtu);
  cycles(4);
  CHECK_FALSE(client.stale(now));
  sim->silent = true;
  cycles(30);  // 300 ms: past stale_after (200 ms)
  CHECK_TRUE(client.counters().timeouts >= 5);
  CHECK_TRUE(client.stale(now));
  sim->silent = false;
  cycles(6);
  CHECK_FALSE(client.stale(now));
}

TEST(InspireClient, StepsAllocateNothing) {
  start(Framing::ProtocolA);
  cycles(2);
  alloc::Scope scope;
  for (int i = 0; i < 200; ++i) {
    client.step(now);
    now += kCycle;
  }
  CHECK_EQUAL(0u, scope.allocations());
}

TEST(InspireClient, BadConfigurationIsRefused) {
  InspireClient c;
  serial::SerialPort closed;
  CHECK_FALSE(c.configure(closed, {}).is_ok());
}
