#include "hal/xarm/mock_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "hal/xarm/wire.hpp"

namespace ace::xarm {

MockController::MockController(const MockControllerOptions& options)
    : options_(options), q_(options.initial_joints), target_(options.initial_joints) {}

bool MockController::can_move() const noexcept {
  return error_ == 0 && motion_enabled() &&
         (state_ == ControllerState::Moving || state_ == ControllerState::Ready);
}

std::uint8_t MockController::status_bits() const noexcept {
  std::uint8_t s = 0;
  if (error_ != 0) s |= kStatusError;
  if (warning_ != 0) s |= kStatusWarning;
  if (!can_move()) s |= kStatusNotReady;
  return s;
}

void MockController::inject_error(std::uint8_t code) noexcept {
  if (code == 0) return;
  error_ = code;
  enable_bits_ = 0;
  state_ = ControllerState::Stopped;
  target_ = q_;
}

std::uint8_t MockController::handle_motion_enable(std::span<const std::uint8_t> p) noexcept {
  if (p.size() < 2 || p[0] < 1 || p[0] > kAxisAll || p[1] > 1) return kStatusInvalid;
  if (error_ != 0) return 0;  // ignored; the reply carries the error bit
  const std::uint8_t bits =
      p[0] == kAxisAll ? kAllJoints : static_cast<std::uint8_t>(1u << (p[0] - 1));
  enable_bits_ = p[1] != 0 ? (enable_bits_ | bits) : (enable_bits_ & ~bits);
  if (!motion_enabled()) state_ = ControllerState::Stopped;
  return 0;
}

std::uint8_t MockController::handle_set_mode(std::span<const std::uint8_t> p) noexcept {
  if (p.empty() || p[0] > 7) return kStatusInvalid;
  if (error_ != 0) return 0;
  mode_ = p[0];
  state_ = ControllerState::Stopped;
  target_ = q_;
  return 0;
}

std::uint8_t MockController::handle_set_state(std::span<const std::uint8_t> p) noexcept {
  if (p.empty()) return kStatusInvalid;
  switch (static_cast<StateRequest>(p[0])) {
    case StateRequest::Start:
      if (error_ != 0 || !motion_enabled()) return 0;  // reply shows not-ready
      state_ = ControllerState::Ready;
      target_ = q_;
      return 0;
    case StateRequest::Pause:
      if (can_move()) state_ = ControllerState::Paused;
      return 0;
    case StateRequest::Stop:
    case StateRequest::DecelerateStop:
      state_ = ControllerState::Stopped;
      target_ = q_;
      return 0;
  }
  return kStatusInvalid;
}

std::uint8_t MockController::handle_servo_j(std::span<const std::uint8_t> p) noexcept {
  if (p.size() < 4 * kJoints) return kStatusInvalid;
  if (error_ != 0) return 0;
  if (mode_ != kModeServo) return kStatusInvalid;
  if (!can_move()) return 0;  // reply shows not-ready
  std::array<double, kJoints> t{};
  for (std::size_t i = 0; i < kJoints; ++i) {
    t[i] = read_f32_le(p.data() + 4 * i);
    if (!std::isfinite(t[i])) return kStatusInvalid;
  }
  for (std::size_t i = 0; i < kJoints; ++i) {
    // fp32 on the wire: a target sent exactly at a limit may round a hair past it.
    constexpr double kWireTolerance = 1e-6;
    if (t[i] < options_.limits[i].lower - kWireTolerance ||
        t[i] > options_.limits[i].upper + kWireTolerance) {
      inject_error(kErrorJointLimit);
      return 0;
    }
    if (std::fabs(t[i] - q_[i]) > options_.max_servo_step) {
      inject_error(kErrorSpeedLimit);
      return 0;
    }
  }
  target_ = t;
  ++servo_commands_;
  return 0;
}

std::size_t MockController::handle(const Request& request, std::span<std::uint8_t> out) noexcept {
  if (request.protocol != kProtocolPrivate) {
    if (request.protocol == kProtocolHeartbeat) ++heartbeats_;
    return 0;
  }
  std::uint8_t extra = 0;
  std::array<std::uint8_t, 40> data{};
  std::size_t data_size = 0;
  switch (static_cast<Register>(request.reg)) {
    case Register::GetVersion: {
      static constexpr char kVersion[] = "ace-rt xarm mock";
      std::memcpy(data.data(), kVersion, sizeof kVersion - 1);
      data_size = 40;
      break;
    }
    case Register::MotionEnable:
      extra = handle_motion_enable(request.params);
      break;
    case Register::SetState:
      extra = handle_set_state(request.params);
      break;
    case Register::GetState:
      data[0] = static_cast<std::uint8_t>(state_);
      data_size = 1;
      break;
    case Register::GetError:
      data[0] = error_;
      data[1] = warning_;
      data_size = 2;
      break;
    case Register::CleanError:
      error_ = 0;
      break;
    case Register::CleanWarning:
      warning_ = 0;
      break;
    case Register::SetMode:
      extra = handle_set_mode(request.params);
      break;
    case Register::ServoJoint:
      extra = handle_servo_j(request.params);
      break;
    case Register::GetJointPos:
      for (std::size_t i = 0; i < kJoints; ++i) {
        write_f32_le(data.data() + 4 * i, static_cast<float>(q_[i]));
      }
      data_size = 4 * kJoints;
      break;
    default:
      extra = kStatusInvalid;
      break;
  }
  return encode_reply(request.tid, request.reg, static_cast<std::uint8_t>(status_bits() | extra),
                      std::span(data).first(data_size), out);
}

void MockController::advance(double dt) noexcept {
  if (!can_move() || mode_ != kModeServo) return;
  const double step = options_.max_joint_speed * dt;
  bool moving = false;
  for (std::size_t i = 0; i < kJoints; ++i) {
    const double d = std::clamp(target_[i] - q_[i], -step, step);
    if (d != 0.0) moving = true;
    q_[i] += d;
  }
  state_ = moving ? ControllerState::Moving : ControllerState::Ready;
}

Report MockController::report() const noexcept {
  Report r;
  r.length = kRealReportSize;
  r.state = static_cast<std::uint8_t>(state_);
  r.mode = mode_;
  r.joints = q_;
  return r;
}

}  // namespace ace::xarm
