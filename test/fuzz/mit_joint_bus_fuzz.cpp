// libFuzzer target: the host side of the MIT joint bus (what the H1 arm backend reads) on
// arbitrary CAN frames: reply decoding, motor-id matching, the sign/offset mapping to the joint
// frame and staleness. Every measurement must stay finite whatever arrives.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "hal/can/loopback_can.hpp"
#include "hal/mit/mit_joint_bus.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ace;
  static can::LoopbackBus bus;
  static mit::MitJointBus joints;
  static const bool configured = [] {
    std::array<mit::JointConfig, 4> cfg{};
    for (std::size_t i = 0; i < cfg.size(); ++i) {
      cfg[i].motor_id = static_cast<std::uint8_t>(i + 1);
      cfg[i].sign = i % 2 == 0 ? 1.0 : -1.0;
      cfg[i].offset = 0.1 * static_cast<double>(i);
    }
    return joints.configure(bus.a(), cfg, 20 * kNanosPerMilli).is_ok();
  }();
  if (!configured) std::abort();
  // Each 10-byte chunk becomes a frame from the far end: 2 bytes of id (11 bits), the length
  // from the first byte, 8 data bytes.
  for (std::size_t at = 0; at + 10 <= size; at += 10) {
    can::Frame f;
    f.id = static_cast<std::uint32_t>((data[at] << 8 | data[at + 1]) & 0x7FF);
    f.len = static_cast<std::uint8_t>(data[at] % 9);
    std::memcpy(f.data.data(), &data[at + 2], 8);
    (void)bus.b().send(f);
  }
  const Nanos now = static_cast<Nanos>(size) * kNanosPerMilli;
  joints.poll(now);
  for (std::size_t i = 0; i < joints.joint_count(); ++i) {
    const mit::JointMeasurement& m = joints.measurement(i);
    if (!std::isfinite(m.position) || !std::isfinite(m.velocity) || !std::isfinite(m.torque)) {
      std::abort();
    }
    (void)joints.stale(i, now);
  }
  can::Frame drain;
  while (bus.b().receive(drain) == can::ReceiveResult::Frame) {
  }
  return 0;
}
