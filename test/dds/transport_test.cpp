// The DDS transport on Cyclone: the participant's XML, exact type names, a round trip on
// loopback, silence, and no allocation per cycle in write and take.

#include "hal/dds/dds.hpp"

#include <unistd.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "firmware_like/alloc_guard.hpp"
#include "hal/dds/unitree_types.hpp"
#include "hal/h1_dds/h1_dds_link.hpp"
#include "hal/h1_dds/message_crc.hpp"
#include "test/common/skip.hpp"
#include "test/dds/emu_child.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

namespace {
int own_domain() {
  return 40 + static_cast<int>(::getpid() % 180);
}
dds::ParticipantConfig loopback() {
  dds::ParticipantConfig c;
  c.domain = own_domain();
  c.loopback_only = true;
  return c;
}
template <class F>
bool within_ms(int ms, F&& f) {
  const Nanos end = monotonic_now() + static_cast<Nanos>(ms) * kNanosPerMilli;
  while (monotonic_now() < end) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return f();
}
}  // namespace

TEST_GROUP(DdsTransport){};

TEST(DdsTransport, TypeNamesAreUnitreesRegisteredOnes) {
  STRCMP_EQUAL("unitree_go::msg::dds_::LowCmd_", dds::type_name(dds::TypeId::GoLowCmd));
  STRCMP_EQUAL("unitree_go::msg::dds_::LowState_", dds::type_name(dds::TypeId::GoLowState));
  STRCMP_EQUAL("unitree_go::msg::dds_::MotorCmds_", dds::type_name(dds::TypeId::GoMotorCmds));
  STRCMP_EQUAL("unitree_hg::msg::dds_::LowCmd_", dds::type_name(dds::TypeId::HgLowCmd));
}

TEST(DdsTransport, ParticipantXmlForLoopbackInterfaceAndDefaults) {
  dds::ParticipantConfig c;
  STRCMP_EQUAL("", dds::participant_xml(c).c_str());  // Cyclone's own choice / CYCLONEDDS_URI
  c.interface = "eth0";
  const std::string named = dds::participant_xml(c);
  CHECK(named.find("<NetworkInterface name=\"eth0\"") != std::string::npos);
  c.interface = "192.168.123.99";
  CHECK(dds::participant_xml(c).find("address=\"192.168.123.99\"") != std::string::npos);
  c.loopback_only = true;
  const std::string lo = dds::participant_xml(c);
  CHECK(lo.find("name=\"lo\"") != std::string::npos);
  CHECK(lo.find("<AllowMulticast>false</AllowMulticast>") != std::string::npos);
  CHECK(lo.find("<Peer address=\"127.0.0.1\"/>") != std::string::npos);
}

TEST(DdsTransport, LowCmdRoundTripOnLoopbackKeepsEveryByteAndTheCrc) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  dds::Participant a, b;
  CHECK(a.open(loopback()).is_ok());
  CHECK(b.open(loopback()).is_ok());
  dds::Writer w;
  dds::Reader r;
  dds::go::LowCmd any{};
  // With a sample: the writer's preallocated path (its serialized samples are reused).
  CHECK(w.open(a, "rt/test_lowcmd", dds::TypeId::GoLowCmd, dds::kWriterDefaults, &any).is_ok());
  CHECK(r.open(b, "rt/test_lowcmd", dds::TypeId::GoLowCmd, dds::kReaderDefaults).is_ok());
  CHECK(w.wait_matched(1, 2 * kNanosPerSecond));
  dds::go::LowCmd out{};
  out.head[0] = 0xFE;
  out.head[1] = 0xEF;
  out.level_flag = 0xFF;
  out.motor_cmd[16] = {0x01, 0.5f, 0.0f, 0.0f, 60.0f, 1.5f, {0, 0, 0}};
  h1dds::seal(out);
  CHECK_EQUAL(0xD700A59Du, out.crc);  // the fact sheet's worked example
  dds::go::LowCmd in{};
  CHECK(within_ms(1000, [&] {
    (void)w.write(&out);
    return r.take(&in, monotonic_now()) == 1;
  }));
  CHECK_EQUAL(0xD700A59Du, in.crc);
  CHECK(h1dds::crc_ok(in));
  DOUBLES_EQUAL(60.0, in.motor_cmd[16].kp, 0.0);
  CHECK(r.last_sample_at() > 0);
  CHECK_FALSE(r.silent(r.last_sample_at() + 50 * kNanosPerMilli, 100 * kNanosPerMilli, 0));
  CHECK(r.silent(r.last_sample_at() + 150 * kNanosPerMilli, 100 * kNanosPerMilli, 0));
  // Reused serialized samples carry each new content, never a stale one.
  for (int k = 1; k <= 20; ++k) {
    out.motor_cmd[12].q = 0.01f * static_cast<float>(k);
    h1dds::seal(out);
    CHECK(w.write(&out));
    CHECK(within_ms(1000, [&] { return r.take(&in, monotonic_now()) == 1; }));
    DOUBLES_EQUAL(0.01 * k, in.motor_cmd[12].q, 1e-6);
    CHECK(h1dds::crc_ok(in));
  }
  CHECK(w.pool_size() > 0);
}

TEST(DdsTransport, SecondConfigurationOfOneDomainIsRefused) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  dds::Participant a, b;
  CHECK(a.open(loopback()).is_ok());
  dds::ParticipantConfig other = loopback();
  other.loopback_only = false;
  other.interface = "lo";
  const Status s = b.open(other);
  CHECK_FALSE(s.is_ok());
  CHECK(s.message().find("another configuration") != std::string::npos);
}

// The writer thread's whole cycle (take rt/lowstate and rt/inspire/state, check, ramp, write
// rt/arm_sdk and rt/inspire/cmd) against `ace emu h1` in another process, as a robot is: no
// allocation once Cyclone's free lists are warm. (With the far end in the same process,
// Cyclone delivers locally in the writer's thread and allocates the reader's history there.)
TEST(DdsTransport, LinkCycleAllocatesNothing) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  if (!alloc::guard_active()) {
    test_support::report_skip("the allocation guard is not active in this build");
    return;
  }
  dds_test::EmuChild emu;
  if (!emu.start({"emu", "h1", "--domain", std::to_string(own_domain())})) {
    test_support::report_skip("no ace binary to run `ace emu h1` from (ARM64 under qemu)");
    return;
  }
  h1dds::H1DdsConfig lc = h1dds::default_h1_dds_config(h1dds::Family::Go);
  lc.participant = loopback();
  lc.hands = true;
  h1dds::H1DdsLink link(lc);
  CHECK(link.open().is_ok());
  Nanos now = monotonic_now();
  auto tick = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    now = monotonic_now();
  };
  // Discovery, the first state of the body and of the hands (they come on separate topics, in
  // either order), then an active arm so that every path runs.
  for (int k = 0; k < 2000 && (link.counters().states == 0 || link.counters().hand_states == 0);
       ++k) {
    tick();
    link.cycle(now);
  }
  CHECK(link.counters().states > 0);
  CHECK(link.counters().hand_states > 0);
  link.set_active(1, true);
  h1dds::ArmTargets t;
  t.arm_count = 4;
  t.hand_count = 6;
  for (int k = 0; k < 300; ++k) {  // warm-up: the weight ramp and Cyclone's free lists
    tick();
    link.set_targets(1, t);
    link.cycle(now);
  }
  std::uint64_t allocations = 0;
  const std::uint64_t commands_before = link.counters().commands;
  const std::uint64_t states_before = link.counters().states;
  for (int k = 0; k < 500; ++k) {
    tick();
    t.arm[0] = 0.001 * k;
    link.set_targets(1, t);
    alloc::Scope scope;
    link.cycle(now);
    allocations += scope.allocations();
  }
  CHECK_EQUAL(0u, allocations);
  CHECK_EQUAL(500u, link.counters().commands - commands_before);
  CHECK(link.counters().states - states_before > 100);
  CHECK(link.counters().hand_commands > 0);
  CHECK_EQUAL(0u, link.counters().bad_state_crc);
  link.stop();
}

// Unitree's CRC covers the struct image, padding included. Found when the DDS suites first ran
// under ASan (a clang build): value-initialised messages there kept stack garbage in their
// padding, so the link rejected every rt/lowstate as a bad CRC (its receive buffer's padding was
// not zero) and would have sealed its commands over garbage. A link placed in memory full of
// 0xAB must still accept the emulator's states and seal commands the emulator accepts.
TEST(DdsTransport, MessagesAreClearedWhateverMemoryTheLinkLivesIn) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  dds::go::LowState dirty;
  std::memset(static_cast<void*>(&dirty), 0xAB, sizeof dirty);
  dds::clear(dirty);
  const auto* bytes = reinterpret_cast<const unsigned char*>(&dirty);
  for (std::size_t i = 0; i < sizeof dirty; ++i) CHECK_EQUAL(0, bytes[i]);

  dds_test::EmuChild emu;
  if (!emu.start({"emu", "h1", "--domain", std::to_string(own_domain()), "--no-hands"})) {
    test_support::report_skip("no ace binary to run `ace emu h1` from (ARM64 under qemu)");
    return;
  }
  h1dds::H1DdsConfig lc = h1dds::default_h1_dds_config(h1dds::Family::Go);
  lc.participant = loopback();
  alignas(h1dds::H1DdsLink) unsigned char storage[sizeof(h1dds::H1DdsLink)];
  std::memset(storage, 0xAB, sizeof storage);
  h1dds::H1DdsLink* link = std::construct_at(reinterpret_cast<h1dds::H1DdsLink*>(storage), lc);
  CHECK(link->open().is_ok());
  for (int k = 0; k < 2000 && link->counters().states < 5; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    link->cycle(monotonic_now());
  }
  const std::uint64_t states = link->counters().states;
  const std::uint64_t bad = link->counters().bad_state_crc;
  std::destroy_at(link);
  CHECK_TEXT(states >= 5, std::to_string(states).c_str());
  CHECK_EQUAL(0u, bad);
}
