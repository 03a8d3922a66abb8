#include "hal/h1/h1_arm_backend.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/h1/hand_mapping.hpp"
#include "hal/h1/hand_probe.hpp"

namespace ace::h1 {

using robot::RobotError;

namespace {
constexpr Nanos kSetupPoll = kNanosPerMilli;
}

RobotError H1ArmBackend::raise(H1Fault f, RobotError e) noexcept {
  fault_ = f;
  // The backend is about to enter Error and send nothing more: brake the joints now (a bus that
  // is off cannot carry it, so it is not tried).
  if (f != H1Fault::BusOff && joints_.transport() != nullptr) (void)joints_.send_damping();
  return e;
}

void H1ArmBackend::note_requests(Nanos now) noexcept {
  for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
    if (unanswered_since_[i] == 0) unanswered_since_[i] = now;
  }
}

void H1ArmBackend::note_replies() noexcept {
  for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
    const std::uint64_t r = joints_.measurement(i).replies;
    if (r != replies_seen_[i]) {
      replies_seen_[i] = r;
      unanswered_since_[i] = 0;
    }
  }
}

bool H1ArmBackend::any_joint_silent(Nanos now) const noexcept {
  for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
    if (unanswered_since_[i] != 0 && now - unanswered_since_[i] > config_.joint_stale_after) {
      return true;
    }
  }
  return false;
}

Status H1ArmBackend::fail_setup(H1Fault f, RobotError e, std::string message) {
  fault_ = f;
  note_error(e);
  return Status::error("h1: " + std::move(message));
}

std::array<std::uint64_t, mit::MitJointBus::kMaxJoints> H1ArmBackend::reply_counts()
    const noexcept {
  std::array<std::uint64_t, mit::MitJointBus::kMaxJoints> c{};
  for (std::size_t i = 0; i < joints_.joint_count(); ++i) c[i] = joints_.measurement(i).replies;
  return c;
}

bool H1ArmBackend::wait_for_replies(
    const std::array<std::uint64_t, mit::MitJointBus::kMaxJoints>& before) {
  const Nanos deadline = clock().now() + config_.setup_timeout;
  for (;;) {
    joints_.poll(clock().now());
    bool all = true;
    for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
      all = all && joints_.measurement(i).replies > before[i];
    }
    if (all) return true;
    const Nanos now = clock().now();
    if (now >= deadline) return false;
    clock().sleep_until(std::min(deadline, now + kSetupPoll));
  }
}

Status H1ArmBackend::on_configure() {
  fault_ = H1Fault::None;
  motor_mode_ = false;
  sequence_ = 0;
  if (Status s = config_.validate(); !s) return s;
  if (bus_.bus_state() == can::BusState::BusOff) {
    return fail_setup(H1Fault::BusOff, RobotError::SocketError,
                      "CAN bus is off (restart the interface, then configure again)");
  }
  if (Status s = joints_.configure(bus_, config_.joints, config_.joint_stale_after); !s) {
    return std::move(s).context("h1");
  }
  const auto before = reply_counts();
  if (const int refused = joints_.exit_motor_mode(); refused > 0) {
    return fail_setup(H1Fault::BusError, RobotError::SocketError,
                      std::to_string(refused) + " exit-motor-mode frames refused by the CAN bus");
  }
  if (!wait_for_replies(before)) {
    std::string silent;
    for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
      if (joints_.measurement(i).replies == before[i]) {
        silent += (silent.empty() ? "" : ", ") + std::to_string(config_.joints[i].motor_id);
      }
    }
    return fail_setup(H1Fault::MotorSilent, RobotError::ReportTimeout,
                      "no reply from motor id(s) " + silent);
  }
  seen_replies_ = 0;
  for (std::size_t i = 0; i < joints_.joint_count(); ++i) {
    seen_replies_ += joints_.measurement(i).replies;
  }
  unanswered_since_ = {};
  note_replies();
  if (config_.has_hand()) {
    serial::SerialOptions opt;
    opt.baud = config_.hand_baud;
    if (Status s = port_.open(config_.hand_device, opt); !s) {
      return fail_setup(H1Fault::HandPortLost, RobotError::ConnectFailed, "hand: " + s.message());
    }
    const ProbeResult r = probe_hand_angles(port_, config_.hand, clock(),
                                            clock().now() + config_.setup_timeout, hand_targets_);
    if (r == ProbeResult::Silent) {
      return fail_setup(H1Fault::HandSilent, RobotError::ReplyTimeout,
                        "hand on " + config_.hand_device + " did not answer");
    }
    if (r == ProbeResult::Corrupt) {
      return fail_setup(H1Fault::HandCorrupt, RobotError::MalformedReply,
                        "hand on " + config_.hand_device + " answered with corrupt frames");
    }
    if (r == ProbeResult::PortError) {
      return fail_setup(H1Fault::HandPortLost, RobotError::SocketError,
                        "hand port " + config_.hand_device + " failed");
    }
    if (Status s = hand_.configure(port_, config_.hand); !s) return std::move(s).context("h1");
    hand_.set_targets(hand_targets_);  // hold: the first write repeats the measured angles
    seen_hand_updates_ = 0;
    bad_replies_at_good_ = 0;
    port_lost_seen_ = 0;
    hand_started_at_ = clock().now();
  }
  return Status::ok();
}

Status H1ArmBackend::on_activate() {
  if (bus_.bus_state() == can::BusState::BusOff) {
    return fail_setup(H1Fault::BusOff, RobotError::SocketError, "activate: CAN bus is off");
  }
  const auto before = reply_counts();
  if (const int refused = joints_.enter_motor_mode(); refused > 0) {
    return fail_setup(H1Fault::BusError, RobotError::SocketError,
                      "activate: " + std::to_string(refused) + " enter-motor-mode frames refused");
  }
  motor_mode_ = true;
  if (!wait_for_replies(before)) {
    joints_.send_damping();
    return fail_setup(H1Fault::MotorSilent, RobotError::ReportTimeout,
                      "activate: a motor did not answer the enter-motor-mode frame");
  }
  // Safe enable: the first target is where each joint is now, at rest.
  const std::size_t n = joints_.joint_count();
  for (std::size_t i = 0; i < n; ++i) position_[i] = joints_.measurement(i).position;
  const std::span<const double> q(position_.data(), n);
  const std::span<const double> z(zeros_.data(), n);
  if (const int refused = joints_.send_targets(q, z, z); refused > 0) {
    joints_.send_damping();
    return fail_setup(H1Fault::BusError, RobotError::SocketError,
                      "activate: first target refused by the CAN bus");
  }
  note_replies();
  note_requests(clock().now());
  if (config_.has_hand()) {
    const auto& m = hand_.measurement();
    if (m.updates > 0) hand_targets_ = m.angle;
    hand_.set_targets(hand_targets_);
  }
  return Status::ok();
}

Status H1ArmBackend::on_deactivate() {
  joints_.send_damping();
  return Status::ok();
}

void H1ArmBackend::on_cleanup() noexcept {
  if (joints_.transport() != nullptr && motor_mode_) (void)joints_.send_damping();
  motor_mode_ = false;
  port_.close();
}

RobotError H1ArmBackend::bus_off_check() noexcept {
  if (bus_.bus_state() == can::BusState::BusOff) {
    return raise(H1Fault::BusOff, RobotError::SocketError);
  }
  return RobotError::None;
}

RobotError H1ArmBackend::check_refused(int refused, std::uint64_t tx_full_before) noexcept {
  if (refused <= 0) return RobotError::None;
  if (RobotError e = bus_off_check(); e != RobotError::None) return e;
  if (bus_.counters().tx_full - tx_full_before == static_cast<std::uint64_t>(refused)) {
    return raise(H1Fault::TxFull, RobotError::SendBlocked);
  }
  return raise(H1Fault::BusError, RobotError::SocketError);
}

RobotError H1ArmBackend::on_send(const robot::RobotCommand& command) noexcept {
  const std::size_t n = joints_.joint_count();
  if (command.arm_count != n || command.hand_count != hand_joints()) {
    return RobotError::BadCommand;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(command.arm[i])) return RobotError::BadCommand;
  }
  for (std::size_t i = 0; i < hand_joints(); ++i) {
    if (!std::isfinite(command.hand[i])) return RobotError::BadCommand;
  }
  if (RobotError e = bus_off_check(); e != RobotError::None) return e;
  std::copy_n(command.arm.begin(), n, position_.begin());
  const std::uint64_t tx_full = bus_.counters().tx_full;
  const std::span<const double> z(zeros_.data(), n);
  const int refused = joints_.send_targets(std::span<const double>(position_.data(), n), z, z);
  if (RobotError e = check_refused(refused, tx_full); e != RobotError::None) return e;
  note_requests(clock().now());
  if (config_.has_hand()) {
    for (std::size_t i = 0; i < hand_targets_.size(); ++i) {
      hand_targets_[i] = hand_unit_to_angle(command.hand[i]);
    }
    hand_.set_targets(hand_targets_);
  }
  return RobotError::None;
}

RobotError H1ArmBackend::check_hand(Nanos now) noexcept {
  const inspire::ClientCounters& c = hand_.counters();
  if (c.port_lost > port_lost_seen_) return raise(H1Fault::HandPortLost, RobotError::SocketError);
  const inspire::HandMeasurement& m = hand_.measurement();
  if (m.updates != seen_hand_updates_) bad_replies_at_good_ = c.bad_replies;
  if (c.bad_replies - bad_replies_at_good_ >=
      static_cast<std::uint64_t>(config_.hand_bad_reply_limit)) {
    return raise(H1Fault::HandCorrupt, RobotError::MalformedReply);
  }
  // Before the client's first read, the probe at configure stands in for it.
  const bool silent =
      m.updates == 0 ? now - hand_started_at_ > config_.hand.stale_after : hand_.stale(now);
  if (silent) return raise(H1Fault::HandSilent, RobotError::ReportTimeout);
  hand_error_code_ = 0;
  for (std::size_t i = 0; i < m.error.size() && hand_error_code_ == 0; ++i) {
    if (m.error[i] != 0) hand_error_code_ = static_cast<std::int32_t>(i << 8 | m.error[i]);
  }
  if (hand_error_code_ != 0) return raise(H1Fault::HandError, RobotError::ControllerError);
  return RobotError::None;
}

Status H1ArmBackend::clear_hand_errors() {
  if (lifecycle() != robot::Lifecycle::Inactive) {
    return Status::error("h1: clear_hand_errors: the backend must be inactive");
  }
  if (!config_.has_hand()) return Status::error("h1: clear_hand_errors: no hand configured");
  hand_.request_clear_errors();
  return Status::ok();
}

RobotError H1ArmBackend::on_poll(robot::RobotState& out) noexcept {
  const Nanos now = clock().now();
  if (RobotError e = bus_off_check(); e != RobotError::None) return e;
  joints_.poll(now);
  note_replies();
  if (any_joint_silent(now)) return raise(H1Fault::MotorSilent, RobotError::ReportTimeout);
  if (lifecycle() == robot::Lifecycle::Inactive) {
    const std::uint64_t tx_full = bus_.counters().tx_full;
    if (RobotError e = check_refused(joints_.send_damping(), tx_full); e != RobotError::None) {
      return e;
    }
    note_requests(now);
  }
  std::uint64_t replies = 0;
  const std::size_t n = joints_.joint_count();
  for (std::size_t i = 0; i < n; ++i) replies += joints_.measurement(i).replies;
  std::uint64_t hand_updates = seen_hand_updates_;
  if (config_.has_hand()) {
    hand_.step(now);
    if (RobotError e = check_hand(now); e != RobotError::None) {
      out.robot_error = hand_error_code_;
      return e;
    }
    hand_updates = hand_.measurement().updates;
  }
  if (replies == seen_replies_ && hand_updates == seen_hand_updates_) return RobotError::None;
  seen_replies_ = replies;
  seen_hand_updates_ = hand_updates;
  out.stamp = now;
  out.arm_count = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < n; ++i) out.arm[i] = joints_.measurement(i).position;
  out.hand_count = static_cast<std::uint8_t>(hand_joints());
  const inspire::HandMeasurement& hm = hand_.measurement();
  for (std::size_t i = 0; i < hand_joints(); ++i) {
    // Until the client's first read, the configure-time probe is the measurement.
    out.hand[i] = hand_angle_to_unit(hm.updates > 0 ? hm.angle[i] : hand_targets_[i]);
  }
  out.robot_error = 0;
  out.robot_warning = 0;
  out.robot_state = motor_mode_ ? 1 : 0;
  out.robot_mode = -1;
  out.sequence = ++sequence_;
  return RobotError::None;
}

RobotError H1ArmBackend::on_safe_stop() noexcept {
  const std::uint64_t tx_full = bus_.counters().tx_full;
  const int refused = joints_.transport() != nullptr ? joints_.send_damping() : 0;
  if (config_.has_hand() && hand_.measurement().updates > 0) {
    hand_targets_ = hand_.measurement().angle;
    hand_.set_targets(hand_targets_);
  }
  if (lifecycle() == robot::Lifecycle::Error) return RobotError::None;  // best effort
  return check_refused(refused, tx_full);
}

}  // namespace ace::h1
