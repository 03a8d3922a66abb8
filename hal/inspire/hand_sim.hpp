#pragma once
// A simulated Inspire hand on the far end of a serial line: the mock behind `ace emu inspire`
// and the client tests. It keeps the register file, answers protocol A or Modbus RTU requests
// byte for byte (frames with a bad checksum or CRC are dropped silently, as the hand does),
// moves each actuator toward ANGLE_SET at SPEED_SET, stalls a finger when its force reaches
// FORCE_SET against a simulated object, and clears errors on CLEAR_ERROR.

#include <array>
#include <cstdint>
#include <span>

#include "hal/inspire/modbus_rtu.hpp"
#include "hal/inspire/protocol_a.hpp"
#include "hal/inspire/registers.hpp"

namespace ace::inspire {

enum class Framing : std::uint8_t { ProtocolA, ModbusRtu };

struct HandSimConfig {
  std::uint8_t id = 1;
  Framing framing = Framing::ProtocolA;
  double full_travel_s = 0.8;  // time for 0..1000 at SPEED_SET 1000
  // Per actuator: the angle below which closing presses on an object (-1: no object), and how
  // fast the force rises with further closing (force units per angle unit).
  std::array<int, kActuators> object_at{-1, -1, -1, -1, -1, -1};
  double stiffness = 4.0;
};

class HandSim {
 public:
  explicit HandSim(const HandSimConfig& config = {});

  // Bytes from the host; replies queue up for take_output().
  void receive(std::span<const std::uint8_t> bytes) noexcept;
  std::size_t take_output(std::span<std::uint8_t> out) noexcept;
  // Advances the actuators by dt seconds.
  void step(double dt) noexcept;

  std::uint16_t u16(std::uint16_t address) const noexcept;
  void set_u16(std::uint16_t address, std::uint16_t value) noexcept;
  std::uint8_t u8(std::uint16_t address) const noexcept;
  void set_u8(std::uint16_t address, std::uint8_t value) noexcept;

  // Fault injection.
  bool silent = false;                 // answer nothing
  bool corrupt_next_reply = false;     // flip a bit in the next reply's checksum/CRC
  std::uint64_t requests_dropped = 0;  // bad checksum/CRC or malformed

 private:
  void handle_a(const proto_a::Frame& f) noexcept;
  void handle_modbus(const modbus::Pdu& p) noexcept;
  void queue(std::span<const std::uint8_t> bytes) noexcept;
  bool in_range(std::uint32_t address, std::uint32_t bytes) const noexcept;
  void write_bytes(std::uint16_t address, std::span<const std::uint8_t> bytes) noexcept;

  HandSimConfig config_;
  std::array<std::uint8_t, reg::kEnd - reg::kFirst> mem_{};
  std::array<double, kActuators> angle_{};  // continuous actuator state
  proto_a::Parser parser_{false};
  std::array<std::uint8_t, modbus::kMaxFrame> rtu_buf_{};
  std::size_t rtu_have_ = 0;
  std::array<std::uint8_t, 1024> out_{};
  std::size_t out_len_ = 0;
};

}  // namespace ace::inspire
