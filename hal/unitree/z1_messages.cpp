#include "hal/unitree/z1_messages.hpp"

#include <algorithm>

#include "hal/unitree/wire.hpp"

namespace ace::unitree::z1 {

namespace {
using wire::get;
using wire::put;
constexpr std::size_t kCmdState = 2, kCmdTrack = 6, kCmdJoints = 7, kCmdJointSize = 20;
constexpr std::size_t kStState = 2, kStJoints = 6, kStJointSize = 22, kStCartesian = 160;
}  // namespace

void encode_send_cmd(const SendCmd& c, std::span<std::uint8_t, kSendCmdLength> out) noexcept {
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  out[0] = 0xFE;
  out[1] = 0xEF;
  put(out, kCmdState, static_cast<std::uint32_t>(c.state));
  out[kCmdTrack] = c.track ? 1 : 0;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const std::size_t at = kCmdJoints + kCmdJointSize * j;
    put(out, at + 0, c.joints[j].torque);
    put(out, at + 4, c.joints[j].velocity);
    put(out, at + 8, c.joints[j].position);
    put(out, at + 12, c.joints[j].kp);
    put(out, at + 16, c.joints[j].kd);
  }
}

bool decode_send_cmd(std::span<const std::uint8_t> in, SendCmd& c) noexcept {
  if (in.size() != kSendCmdLength) return false;
  c.state = static_cast<FsmState>(get<std::uint32_t>(in, kCmdState));
  c.track = in[kCmdTrack] != 0;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const std::size_t at = kCmdJoints + kCmdJointSize * j;
    c.joints[j] = JointCmd{get<float>(in, at), get<float>(in, at + 4), get<float>(in, at + 8),
                           get<float>(in, at + 12), get<float>(in, at + 16)};
  }
  return true;
}

void encode_recv_state(const RecvState& s, std::span<std::uint8_t, kRecvStateLength> out) noexcept {
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  out[0] = 0xFE;
  out[1] = 0xEF;
  put(out, kStState, static_cast<std::uint32_t>(s.state));
  for (std::size_t j = 0; j < kJoints; ++j) {
    const std::size_t at = kStJoints + kStJointSize * j;
    const JointState& js = s.joints[j];
    put(out, at + 0, js.torque);
    put(out, at + 4, js.velocity);
    put(out, at + 8, js.acceleration);
    put(out, at + 12, js.position);
    for (std::size_t m = 0; m < 2; ++m) {
      out[at + 16 + 3 * m] = static_cast<std::uint8_t>(js.motors[m].temperature);
      out[at + 17 + 3 * m] = js.motors[m].error;
      out[at + 18 + 3 * m] = js.motors[m].connected;
    }
  }
  for (std::size_t i = 0; i < 6; ++i) put(out, kStCartesian + 8 * i, s.cartesian[i]);
}

bool decode_recv_state(std::span<const std::uint8_t> in, RecvState& s) noexcept {
  if (in.size() != kRecvStateLength) return false;
  s.state = static_cast<FsmState>(get<std::uint32_t>(in, kStState));
  for (std::size_t j = 0; j < kJoints; ++j) {
    const std::size_t at = kStJoints + kStJointSize * j;
    JointState& js = s.joints[j];
    js.torque = get<float>(in, at);
    js.velocity = get<float>(in, at + 4);
    js.acceleration = get<float>(in, at + 8);
    js.position = get<float>(in, at + 12);
    for (std::size_t m = 0; m < 2; ++m) {
      js.motors[m].temperature = static_cast<std::int8_t>(in[at + 16 + 3 * m]);
      js.motors[m].error = in[at + 17 + 3 * m];
      js.motors[m].connected = in[at + 18 + 3 * m];
    }
  }
  for (std::size_t i = 0; i < 6; ++i) s.cartesian[i] = get<double>(in, kStCartesian + 8 * i);
  return true;
}

const char* to_string(FsmState s) noexcept {
  switch (s) {
    case FsmState::Invalid:
      return "INVALID";
    case FsmState::Passive:
      return "PASSIVE";
    case FsmState::JointCtrl:
      return "JOINTCTRL";
    case FsmState::Cartesian:
      return "CARTESIAN";
    case FsmState::MoveJ:
      return "MOVEJ";
    case FsmState::MoveL:
      return "MOVEL";
    case FsmState::MoveC:
      return "MOVEC";
    case FsmState::Trajectory:
      return "TRAJECTORY";
    case FsmState::ToState:
      return "TOSTATE";
    case FsmState::SaveState:
      return "SAVESTATE";
    case FsmState::Teach:
      return "TEACH";
    case FsmState::TeachRepeat:
      return "TEACHREPEAT";
    case FsmState::Calibration:
      return "CALIBRATION";
    case FsmState::SetTraj:
      return "SETTRAJ";
    case FsmState::BackToStart:
      return "BACKTOSTART";
    case FsmState::Next:
      return "NEXT";
    case FsmState::LowCmd:
      return "LOWCMD";
  }
  return "unknown";
}

}  // namespace ace::unitree::z1
