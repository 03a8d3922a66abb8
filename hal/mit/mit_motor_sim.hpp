#pragma once
// A bus of simulated MIT-mode motors on the far end of a CAN transport: the mock behind the
// H1-class arm backend and `ace emu can-arm`. Each motor answers every frame addressed to it
// with a state reply, obeys the enter/exit/zero special frames, runs the MIT control law on a
// rigid joint (inertia and viscous friction) while in motor mode, and leaves motor mode by
// itself when commands stop for longer than its timeout, as the original firmware can.

#include <array>
#include <cstdint>

#include "hal/can/can_transport.hpp"
#include "hal/mit/mit_codec.hpp"

namespace ace::mit {

using can::Frame;
using can::ReceiveResult;
using can::Transport;

struct SimMotorConfig {
  std::uint8_t id = 1;  // CAN identifier of the motor (11-bit)
  MitRanges ranges;
  double inertia = 0.02;        // kg·m² at the output
  double friction = 0.05;       // N·m·s/rad viscous
  double initial_position = 0;  // rad
  double timeout_s = 0.1;       // leave motor mode after this long without a command; 0 = never
};

struct SimMotorState {
  bool motor_mode = false;
  double position = 0;
  double velocity = 0;
  double torque = 0;
  Command last_command{};
  double since_command_s = 0;
  std::uint64_t commands = 0;
  bool silent = false;  // fault injection: the motor stops answering
};

class MitMotorBusSim {
 public:
  static constexpr std::size_t kMaxMotors = 12;
  static constexpr std::uint32_t kReplyId = 0;  // the host's identifier, as in the firmware

  // Set-up; returns false when there are too many motors or two share an id.
  bool add_motor(const SimMotorConfig& config) noexcept;
  // Handles every frame waiting on `bus`, then advances the physics by dt seconds.
  void step(Transport& bus, double dt) noexcept;

  std::size_t motor_count() const noexcept { return count_; }
  const SimMotorState& motor(std::size_t i) const noexcept { return states_[i]; }
  SimMotorState& motor(std::size_t i) noexcept { return states_[i]; }
  const SimMotorConfig& config(std::size_t i) const noexcept { return configs_[i]; }

 private:
  void handle(Transport& bus, const Frame& frame) noexcept;
  void reply(Transport& bus, std::size_t i) noexcept;

  std::array<SimMotorConfig, kMaxMotors> configs_{};
  std::array<SimMotorState, kMaxMotors> states_{};
  std::size_t count_ = 0;
};

}  // namespace ace::mit
