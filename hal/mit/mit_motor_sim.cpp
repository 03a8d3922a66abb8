#include "hal/mit/mit_motor_sim.hpp"

#include <algorithm>

namespace ace::mit {

bool MitMotorBusSim::add_motor(const SimMotorConfig& config) noexcept {
  if (count_ == kMaxMotors) return false;
  for (std::size_t i = 0; i < count_; ++i) {
    if (configs_[i].id == config.id) return false;
  }
  configs_[count_] = config;
  states_[count_] = SimMotorState{};
  states_[count_].position = config.initial_position;
  ++count_;
  return true;
}

void MitMotorBusSim::reply(Transport& bus, std::size_t i) noexcept {
  const SimMotorState& s = states_[i];
  if (s.silent) return;
  Frame f;
  f.id = kReplyId;
  f.len = 6;
  const Payload p =
      encode_reply(configs_[i].ranges, Reply{configs_[i].id, s.position, s.velocity, s.torque});
  std::copy(p.begin(), p.begin() + 6, f.data.begin());
  (void)bus.send(f);
}

void MitMotorBusSim::handle(Transport& bus, const Frame& frame) noexcept {
  if (frame.extended || frame.fd || frame.remote || frame.len != 8) return;
  for (std::size_t i = 0; i < count_; ++i) {
    if (configs_[i].id != frame.id) continue;
    SimMotorState& s = states_[i];
    const std::span<const std::uint8_t> data(frame.data.data(), 8);
    Special special{};
    if (decode_special(data, special)) {
      if (special == Special::EnterMotorMode) s.motor_mode = true;
      if (special == Special::ExitMotorMode) s.motor_mode = false;
      if (special == Special::SetZero) s.position = 0;
      s.since_command_s = 0;
    } else if (decode_command(configs_[i].ranges, data, s.last_command)) {
      s.since_command_s = 0;
      ++s.commands;
    }
    reply(bus, i);
    return;
  }
}

void MitMotorBusSim::step(Transport& bus, double dt) noexcept {
  Frame frame;
  while (bus.receive(frame) == ReceiveResult::Frame) handle(bus, frame);
  for (std::size_t i = 0; i < count_; ++i) {
    const SimMotorConfig& c = configs_[i];
    SimMotorState& s = states_[i];
    s.since_command_s += dt;
    if (s.motor_mode && c.timeout_s > 0 && s.since_command_s > c.timeout_s) s.motor_mode = false;
    double torque = 0;
    if (s.motor_mode) {
      const Command& k = s.last_command;
      torque = k.kp * (k.position - s.position) + k.kd * (k.velocity - s.velocity) + k.torque;
      torque = std::clamp(torque, c.ranges.torque.min, c.ranges.torque.max);
    }
    s.torque = torque;
    // Semi-implicit Euler: stable for the stiff gains a position servo uses at 1 kHz.
    const double accel = (torque - c.friction * s.velocity) / c.inertia;
    s.velocity += accel * dt;
    s.position += s.velocity * dt;
  }
}

}  // namespace ace::mit
