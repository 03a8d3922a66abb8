#include "hal/unitree/sims.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ace::unitree {

Status B1Sim::open(const net::Endpoint& listen) {
  counters_ = {};
  state_ = {};
  cmd_ = {};
  return socket_.open(listen);
}

void B1Sim::step(double dt) noexcept {
  std::array<std::uint8_t, b1::kHighCmdLength + 64> buf;
  std::array<std::uint8_t, b1::kHighStateLength> out;
  for (;;) {
    std::size_t size = 0;
    net::Endpoint from;
    if (socket_.receive(buf, size, from) != net::UdpResult::Ok) break;
    b1::HighCmd c;
    const b1::DecodeResult r =
        size > buf.size() ? b1::DecodeResult::WrongLength
                          : b1::decode_high_cmd(std::span<const std::uint8_t>(buf.data(), size), c);
    if (r == b1::DecodeResult::WrongLength || r == b1::DecodeResult::WrongLevel) {
      ++counters_.malformed;
      continue;
    }
    if (r == b1::DecodeResult::CrcMismatch) ++counters_.crc_mismatches;
    cmd_ = c;
    ++counters_.commands;
    if (!silent) {
      b1::encode_high_state(state_, out);
      if (corrupt_crc) out[out.size() - 1] ^= 0x5A;
      (void)socket_.send_to(
          from, std::span<const std::uint8_t>(out).first(truncate ? out.size() - 1 : out.size()));
    }
  }
  state_.mode = cmd_.mode;
  std::array<float, 3> target{0, 0, 0};  // forward, side, yaw rate
  if (cmd_.mode == b1::Mode::Walk) {
    target = {cmd_.velocity[0], cmd_.velocity[1], cmd_.yaw_speed};
  }
  const auto k = static_cast<float>(std::min(1.0, dt / 0.2));
  state_.velocity[0] += k * (target[0] - state_.velocity[0]);
  state_.velocity[1] += k * (target[1] - state_.velocity[1]);
  state_.yaw_speed += k * (target[2] - state_.yaw_speed);
  const float yaw = state_.rpy[2];
  const auto fdt = static_cast<float>(dt);
  state_.position[0] +=
      fdt * (std::cos(yaw) * state_.velocity[0] - std::sin(yaw) * state_.velocity[1]);
  state_.position[1] +=
      fdt * (std::sin(yaw) * state_.velocity[0] + std::cos(yaw) * state_.velocity[1]);
  state_.rpy[2] = yaw + fdt * state_.yaw_speed;
  state_.body_height = cmd_.mode == b1::Mode::StandDown ? -0.3f : cmd_.body_height;
}

Status Z1Sim::open(const net::Endpoint& listen) {
  counters_ = {};
  state_ = {};
  cmd_ = {};
  return socket_.open(listen);
}

void Z1Sim::place(const std::array<float, z1::kJoints>& positions) noexcept {
  for (std::size_t j = 0; j < z1::kJoints; ++j) {
    state_.joints[j].position = positions[j];
    state_.joints[j].velocity = 0;
    cmd_.joints[j].position = positions[j];
  }
}

void Z1Sim::step(double dt) noexcept {
  std::array<std::uint8_t, z1::kSendCmdLength + 64> buf;
  std::array<std::uint8_t, z1::kRecvStateLength> out;
  for (;;) {
    std::size_t size = 0;
    net::Endpoint from;
    if (socket_.receive(buf, size, from) != net::UdpResult::Ok) break;
    z1::SendCmd c;
    if (size > buf.size() ||
        !z1::decode_send_cmd(std::span<const std::uint8_t>(buf.data(), size), c)) {
      ++counters_.malformed;
      continue;
    }
    ++counters_.commands;
    const bool supported = c.state == z1::FsmState::Passive || c.state == z1::FsmState::JointCtrl ||
                           c.state == z1::FsmState::LowCmd;
    // The controller passes through PASSIVE between control modes.
    const bool allowed = supported && !(refuse_joint_ctrl && c.state == z1::FsmState::JointCtrl) &&
                         (c.state == state_.state || c.state == z1::FsmState::Passive ||
                          state_.state == z1::FsmState::Passive);
    if (allowed) {
      state_.state = c.state;
    } else {
      ++counters_.refused_transitions;
    }
    cmd_ = c;
    if (!silent) {
      for (std::size_t j = 0; j < z1::kJoints; ++j) {
        state_.joints[j].motors[0].error = j == motor_error_joint ? motor_error : 0;
      }
      z1::encode_recv_state(state_, out);
      (void)socket_.send_to(
          from, std::span<const std::uint8_t>(out).first(truncate ? out.size() - 1 : out.size()));
    }
  }
  for (std::size_t j = 0; j < z1::kJoints; ++j) {
    z1::JointState& js = state_.joints[j];
    const z1::JointCmd& jc = cmd_.joints[j];
    double v = 0;
    if (state_.state == z1::FsmState::JointCtrl && std::isfinite(jc.position)) {
      const double err = jc.position - js.position;
      v = std::clamp(err / dt, -kJointSpeed, kJointSpeed);
    } else if (state_.state == z1::FsmState::LowCmd && std::isfinite(jc.position)) {
      // First-order response of a stiff PD-held joint: the gains set the bandwidth.
      const double bandwidth = std::clamp(static_cast<double>(jc.kp) / 10.0, 0.0, 1.0 / dt);
      v = bandwidth * (jc.position - js.position);
    }
    js.velocity = static_cast<float>(v);
    js.position += static_cast<float>(v * dt);
  }
}

}  // namespace ace::unitree
