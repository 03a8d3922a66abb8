// libFuzzer target: MIT-mode frame decoding on arbitrary payloads, and the simulated motor bus
// handling arbitrary CAN frames (what `ace emu can-arm` sees from an unknown host).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "hal/can/loopback_can.hpp"
#include "hal/mit/mit_motor_sim.hpp"

using namespace ace;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  const mit::MitRanges ranges;
  mit::Reply r;
  if (mit::decode_reply(ranges, in, r) && !std::isfinite(r.position)) std::abort();
  mit::Command c;
  if (mit::decode_command(ranges, in, c) && !std::isfinite(c.kp)) std::abort();
  mit::Special s{};
  (void)mit::decode_special(in, s);

  static can::LoopbackBus bus;
  static mit::MitMotorBusSim sim;
  if (sim.motor_count() == 0) {
    for (std::uint8_t id = 1; id <= 4; ++id) {
      mit::SimMotorConfig cfg;
      cfg.id = id;
      (void)sim.add_motor(cfg);
    }
  }
  // Each 10-byte chunk becomes a frame: 2 bytes of id, 8 of data (length from the first byte).
  for (std::size_t at = 0; at + 10 <= size; at += 10) {
    can::Frame f;
    f.id = static_cast<std::uint32_t>((data[at] << 8 | data[at + 1]) & 0x7FF);
    f.len = static_cast<std::uint8_t>(data[at] % 9);
    std::memcpy(f.data.data(), &data[at + 2], 8);
    (void)bus.a().send(f);
  }
  sim.step(bus.b(), 0.001);
  can::Frame drain;
  while (bus.a().receive(drain) == can::ReceiveResult::Frame) {
  }
  for (std::size_t i = 0; i < sim.motor_count(); ++i) {
    if (!std::isfinite(sim.motor(i).position)) std::abort();
  }
  return 0;
}
