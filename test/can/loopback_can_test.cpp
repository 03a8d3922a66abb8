#include "hal/can/loopback_can.hpp"

#include <CppUTest/TestHarness.h>

#include <memory>

#include "firmware_like/alloc_guard.hpp"

using namespace ace::can;

namespace {
Frame frame(std::uint32_t id, std::uint8_t len, std::uint8_t fill) {
  Frame f;
  f.id = id;
  f.len = len;
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(fill + i);
  return f;
}
}  // namespace

// The bus holds cache-line-aligned rings. CppUTest allocates fixtures with its own operator
// new, which ignores over-alignment (and then frees them with the aligned delete, corrupting the
// heap), so the bus is made by an ordinary new-expression in setup() instead.
TEST_GROUP(LoopbackCan) {
  std::unique_ptr<LoopbackBus> owner;
  void setup() override {
    owner = std::make_unique<LoopbackBus>();
  }
  void teardown() override {
    owner.reset();
  }
};

TEST(LoopbackCan, FramesCrossInBothDirections) {
  LoopbackBus& bus = *owner;
  CHECK_TRUE(bus.a().send(frame(0x101, 3, 10)) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(bus.b().receive(got) == ReceiveResult::Frame);
  CHECK_EQUAL(0x101u, got.id);
  CHECK_EQUAL(3, got.len);
  CHECK_EQUAL(12, got.data[2]);
  CHECK_TRUE(bus.a().receive(got) == ReceiveResult::None);  // no echo to the sender
  CHECK_TRUE(bus.b().send(frame(0x202, 1, 7)) == SendResult::Sent);
  CHECK_TRUE(bus.a().receive(got) == ReceiveResult::Frame);
  CHECK_EQUAL(0x202u, got.id);
}

TEST(LoopbackCan, FiltersDropWhatTheyDoNotMatch) {
  LoopbackBus& bus = *owner;
  const Filter only[] = {{0x140, 0x7F0, false}};
  CHECK_TRUE(bus.b().set_filters(only).is_ok());
  CHECK_TRUE(bus.a().send(frame(0x100, 0, 0)) == SendResult::Sent);
  CHECK_TRUE(bus.a().send(frame(0x141, 0, 0)) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(bus.b().receive(got) == ReceiveResult::Frame);
  CHECK_EQUAL(0x141u, got.id);
  CHECK_TRUE(bus.b().receive(got) == ReceiveResult::None);
}

TEST(LoopbackCan, FullQueueAndBusOffAreReported) {
  LoopbackBus& bus = *owner;
  int sent = 0;
  while (bus.a().send(frame(0x1, 0, 0)) == SendResult::Sent) ++sent;
  CHECK_EQUAL(256, sent);
  CHECK_EQUAL(1u, bus.a().counters().tx_full);
  bus.a().set_bus_state(BusState::BusOff);
  CHECK_TRUE(bus.a().send(frame(0x1, 0, 0)) == SendResult::BusOff);
  CHECK_TRUE(bus.a().send(frame(0x800, 0, 0)) == SendResult::InvalidFrame);
}

TEST(LoopbackCan, SendAndReceiveAllocateNothing) {
  LoopbackBus& bus = *owner;
  ace::alloc::Scope scope;
  Frame got;
  for (int i = 0; i < 10000; ++i) {
    (void)bus.a().send(frame(0x10, 8, 1));
    (void)bus.b().receive(got);
  }
  CHECK_EQUAL(0u, scope.allocations());
}
