// SocketCAN against the kernel's vcan driver, inside the test VM (scripts/vm-run): real sockets,
// real filters, real CAN FD, and error frames decoded into the bus state.

#include <CppUTest/TestHarness.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "firmware_like/alloc_guard.hpp"
#include "hal/can/socketcan.hpp"
#include "test/vm_socketcan/vcan_setup.hpp"

using namespace ace::can;

namespace {

void ensure_vcan(const char* name, int mtu) {
  if (if_nametoindex(name) == 0) {
    const std::string err = ace::test::add_vcan(name);
    if (!err.empty()) FAIL(("cannot create " + std::string(name) + ": " + err).c_str());
  }
  const std::string err = ace::test::set_link(name, true, mtu);
  if (!err.empty()) FAIL(("cannot bring up " + std::string(name) + ": " + err).c_str());
}

Frame data_frame(std::uint32_t id, std::uint8_t len) {
  Frame f;
  f.id = id;
  f.len = len;
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  return f;
}

// Waits (bounded) for a frame: vcan delivers through a softirq, not synchronously.
ReceiveResult receive_within(SocketCan& can, Frame& out, int tries = 200) {
  for (int i = 0; i < tries; ++i) {
    const ReceiveResult r = can.receive(out);
    if (r != ReceiveResult::None) return r;
    usleep(500);
  }
  return ReceiveResult::None;
}

// Writes an error-class frame as a controller driver would; vcan echoes it to every socket
// that subscribed to that error class.
void inject_error_frame(const char* ifname, canid_t error_class, std::uint8_t ctrl = 0) {
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  CHECK_TRUE(fd >= 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(if_nametoindex(ifname));
  CHECK_EQUAL(0, bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr));
  can_frame f{};
  f.can_id = CAN_ERR_FLAG | error_class;
  f.len = CAN_ERR_DLC;
  f.data[1] = ctrl;
  CHECK_EQUAL(static_cast<ssize_t>(sizeof f), write(fd, &f, sizeof f));
  close(fd);
}

}  // namespace

TEST_GROUP(SocketCanVcan){void setup() override{ensure_vcan("vcan0", CAN_MTU);
}
}
;

TEST(SocketCanVcan, ClassicFrameArrivesIntactAndIsNotEchoedToTheSender) {
  SocketCan tx, rx;
  CHECK_TRUE(tx.open({"vcan0", false}).is_ok());
  CHECK_TRUE(rx.open({"vcan0", false}).is_ok());
  CHECK_TRUE(tx.send(data_frame(0x123, 8)) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(receive_within(rx, got) == ReceiveResult::Frame);
  CHECK_EQUAL(0x123u, got.id);
  CHECK_EQUAL(8, got.len);
  CHECK_FALSE(got.extended);
  CHECK_FALSE(got.fd);
  for (int i = 0; i < 8; ++i) CHECK_EQUAL(0xA0 + i, got.data[static_cast<std::size_t>(i)]);
  CHECK_TRUE(receive_within(tx, got, 10) == ReceiveResult::None);
}

TEST(SocketCanVcan, FiltersPassOnlyMatchingIdentifiers) {
  SocketCan tx, rx;
  CHECK_TRUE(tx.open({"vcan0", false}).is_ok());
  CHECK_TRUE(rx.open({"vcan0", false}).is_ok());
  const Filter only[] = {{0x123, 0x7FF, false}};
  CHECK_TRUE(rx.set_filters(only).is_ok());
  CHECK_TRUE(tx.send(data_frame(0x321, 2)) == SendResult::Sent);
  CHECK_TRUE(tx.send(data_frame(0x123, 2)) == SendResult::Sent);
  Frame ext = data_frame(0x123, 2);
  ext.extended = true;  // same number, extended format: must not pass a standard filter
  CHECK_TRUE(tx.send(ext) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(receive_within(rx, got) == ReceiveResult::Frame);
  CHECK_EQUAL(0x123u, got.id);
  CHECK_FALSE(got.extended);
  CHECK_TRUE(receive_within(rx, got, 20) == ReceiveResult::None);
}

TEST(SocketCanVcan, ExtendedAndRemoteFramesRoundTrip) {
  SocketCan tx, rx;
  CHECK_TRUE(tx.open({"vcan0", false}).is_ok());
  CHECK_TRUE(rx.open({"vcan0", false}).is_ok());
  Frame f = data_frame(0x1ABCDE01, 4);
  f.extended = true;
  CHECK_TRUE(tx.send(f) == SendResult::Sent);
  Frame rtr;
  rtr.id = 0x55;
  rtr.remote = true;
  CHECK_TRUE(tx.send(rtr) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(receive_within(rx, got) == ReceiveResult::Frame);
  CHECK_TRUE(got.extended);
  CHECK_EQUAL(0x1ABCDE01u, got.id);
  CHECK_TRUE(receive_within(rx, got) == ReceiveResult::Frame);
  CHECK_TRUE(got.remote);
  CHECK_EQUAL(0x55u, got.id);
}

TEST(SocketCanVcan, CanFdFrameWithBitRateSwitchRoundTrips) {
  ensure_vcan("vcanfd0", CANFD_MTU);
  SocketCan tx, rx;
  CHECK_TRUE(tx.open({"vcanfd0", true}).is_ok());
  CHECK_TRUE(rx.open({"vcanfd0", true}).is_ok());
  Frame f = data_frame(0x42, 64);
  f.fd = true;
  f.bit_rate_switch = true;
  CHECK_TRUE(tx.send(f) == SendResult::Sent);
  Frame got;
  CHECK_TRUE(receive_within(rx, got) == ReceiveResult::Frame);
  CHECK_TRUE(got.fd);
  CHECK_TRUE(got.bit_rate_switch);
  CHECK_EQUAL(64, got.len);
  CHECK_EQUAL(0xA0 + 63, got.data[63]);
}

TEST(SocketCanVcan, FdOnAClassicInterfaceIsRefusedWithTheFix) {
  SocketCan can;
  ace::Status s = can.open({"vcan0", true});
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("not the CAN FD MTU 72") != std::string::npos);
  SocketCan classic;
  CHECK_TRUE(classic.open({"vcan0", false}).is_ok());
  Frame fd = data_frame(0x1, 12);
  fd.fd = true;
  CHECK_TRUE(classic.send(fd) == SendResult::InvalidFrame);
}

TEST(SocketCanVcan, InterfaceDownAndMissingInterfaceAreExplained) {
  ensure_vcan("vcan9", CAN_MTU);
  CHECK_TRUE(ace::test::set_link("vcan9", false).empty());
  SocketCan can;
  ace::Status down = can.open({"vcan9", false});
  CHECK_FALSE(down.is_ok());
  CHECK_TRUE(down.message().find("is down") != std::string::npos);
  ace::Status missing = can.open({"vcan77", false});
  CHECK_FALSE(missing.is_ok());
  CHECK_TRUE(missing.message().find("does not exist") != std::string::npos);
}

TEST(SocketCanVcan, ErrorFramesDriveTheBusStateAndBusOffBlocksSending) {
  SocketCan can;
  CHECK_TRUE(can.open({"vcan0", false}).is_ok());
  Frame got;
  inject_error_frame("vcan0", CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING);
  (void)receive_within(can, got, 20);
  CHECK_TRUE(can.bus_state() == BusState::Warning);
  inject_error_frame("vcan0", CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE);
  (void)receive_within(can, got, 20);
  CHECK_TRUE(can.bus_state() == BusState::Passive);
  inject_error_frame("vcan0", CAN_ERR_BUSOFF);
  (void)receive_within(can, got, 20);
  CHECK_TRUE(can.bus_state() == BusState::BusOff);
  CHECK_EQUAL(1u, can.counters().bus_off_events);
  CHECK_TRUE(can.send(data_frame(0x10, 1)) == SendResult::BusOff);
  inject_error_frame("vcan0", CAN_ERR_RESTARTED);
  (void)receive_within(can, got, 20);
  CHECK_TRUE(can.bus_state() == BusState::Active);
  CHECK_TRUE(can.send(data_frame(0x10, 1)) == SendResult::Sent);
  inject_error_frame("vcan0", CAN_ERR_ACK);
  (void)receive_within(can, got, 20);
  CHECK_EQUAL(1u, can.counters().no_ack);
  CHECK_EQUAL(5u, can.counters().error_frames);
}

TEST(SocketCanVcan, SendAndReceiveAllocateNothing) {
  SocketCan tx, rx;
  CHECK_TRUE(tx.open({"vcan0", false}).is_ok());
  CHECK_TRUE(rx.open({"vcan0", false}).is_ok());
  const Frame f = data_frame(0x200, 8);
  Frame got;
  int received = 0;
  ace::alloc::Scope scope;
  for (int i = 0; i < 1000; ++i) {
    (void)tx.send(f);
    if (receive_within(rx, got) == ReceiveResult::Frame) ++received;
  }
  CHECK_EQUAL(0u, scope.allocations());
  CHECK_EQUAL(1000, received);
}
