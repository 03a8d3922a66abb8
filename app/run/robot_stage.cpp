#include "app/run/robot_stage.hpp"

#include <algorithm>
#include <cmath>

#include <chrono>
#include <thread>

namespace ace::app {

using robot::ChainAction;
using robot::ChainReason;
using robot::RobotError;

Status RobotStage::configure() {
  if (Status s = chain_.configure(config_.chain); !s) return std::move(s).context("safety chain");
  constexpr Nanos kTrackingTime = 250 * kNanosPerMilli;
  backend_.set_state_check(robot::state_check_from_chain(
      config_.chain, 0.1, 0.5, std::max(kTrackingTime, 2 * config_.backend_stale_after)));
  if (backend_.lifecycle() == robot::Lifecycle::Unconfigured) {
    if (Status s = backend_.configure(); !s) return s;
  }
  // The first state: the IK seed and the safe-enable reference.
  const Nanos deadline = monotonic_now() + config_.setup_timeout;
  while (state_.sequence == 0) {
    const RobotError e = backend_.poll(state_);
    if (e != RobotError::None) {
      return Status::error(std::string("robot state: ") + robot::robot_error_name(e) + ": " +
                           robot::robot_error_message(e));
    }
    if (state_.sequence != 0) break;
    if (monotonic_now() > deadline) return Status::error("robot state: none arrived in time");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (state_.arm_count != config_.chain.arm_count) {
    return Status::error("the robot reports " + std::to_string(state_.arm_count) +
                         " arm joints, the arm model has " +
                         std::to_string(config_.chain.arm_count));
  }
  initial_ = state_;
  return Status::ok();
}

Status RobotStage::activate() {
  if (Status s = backend_.activate(); !s) return s;
  have_command_ = false;
  link_lost_.store(false, std::memory_order_relaxed);
  stopped_.store(false, std::memory_order_relaxed);
  return Status::ok();
}

void RobotStage::lose_link(RobotError e) noexcept {
  if (link_lost_.load(std::memory_order_relaxed)) return;
  link_error_.store(e, std::memory_order_relaxed);
  (void)backend_.safe_stop();
  chain_.disable();
  // Release: a thread that sees the link lost also sees why (link_error()).
  link_lost_.store(true, std::memory_order_release);
  stopped_.store(true, std::memory_order_relaxed);
  const bool bad_state = e == RobotError::StateNonFinite || e == RobotError::StateOutOfRange ||
                         e == RobotError::TrackingError;
  faults_.raise(bad_state ? AppFault::RobotState : AppFault::RobotLinkLost);
}

void RobotStage::publish_state() noexcept {
  if (states_ == nullptr && console_states_ == nullptr) return;
  robot::RobotState s = state_;
  // Backends without hand feedback (the xArm's Ability hands): show what was commanded.
  if (s.hand_count == 0 && out_.hand_count > 0) {
    s.hand_count = out_.hand_count;
    s.hand = out_.hand;
  }
  if (states_ != nullptr) states_->write(s);
  if (console_states_ != nullptr) console_states_->write(s);
}

void RobotStage::step(const CycleInfo& cycle) noexcept {
  CommandMsg m;
  while (in_.try_pop(m)) {
    latest_ = m;
    have_command_ = true;
  }
  if (link_lost_.load(std::memory_order_relaxed)) return;
  if (const RobotError e = backend_.poll(state_); e != RobotError::None) {
    lose_link(e);
    return;
  }
  publish_state();
  if (config_.send_every > 1 && cycle.cycle % static_cast<std::uint64_t>(config_.send_every) != 0) {
    return;
  }
  if (stopped_.load(std::memory_order_relaxed) && !chain_.estop_latched()) return;
  const Nanos now = monotonic_now();
  robot::ChainResult r;
  robot::RobotCommand request = latest_.payload.command;
  if (!have_command_) {
    // Nothing mapped yet: no command (the robot stays where it is).
    return;
  }
  if (!chain_.enabled() && !chain_.estop_latched()) {
    r = chain_.enable(state_, request, now, out_);
    faults_.set(AppFault::EnableRefused, r.action != ChainAction::Send);
    if (r.action != ChainAction::Send) {
      int worst = -1;
      double distance = 0.0;
      const std::size_t n = std::min<std::size_t>(request.arm_count, state_.arm_count);
      for (std::size_t j = 0; j < n; ++j) {
        const double d = std::fabs(request.arm[j] - state_.arm[j]);
        if (d > distance) {
          distance = d;
          worst = static_cast<int>(j);
        }
      }
      refused_target_ = request;
      refused_joint_.store(worst, std::memory_order_relaxed);
      refused_distance_.store(distance, std::memory_order_relaxed);
      refusals_.store(refusals_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    }
  } else {
    r = chain_.step(request, now, out_);
  }
  reasons_seen_ |= r.reasons;
  faults_.set(AppFault::WatchdogHold, robot::has_reason(r.reasons, ChainReason::WatchdogHold));
  if (robot::has_reason(r.reasons, ChainReason::WatchdogHold))
    holds_.store(holds_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  switch (r.action) {
    case ChainAction::Send: {
      if (base_ != nullptr) {
        const bool held = robot::has_reason(r.reasons, ChainReason::WatchdogHold);
        // A refused velocity (non-finite) is not sent: the base stands once its last one ages.
        (void)base_->drive_base(held ? BaseVelocity{} : latest_.payload.base,
                                held ? now : request.stamp);
      }
      const RobotError e = backend_.send(out_);
      const Nanos sent = monotonic_now();
      if (e != RobotError::None && e != RobotError::BadCommand) {
        lose_link(e);
        return;
      }
      sent_.fetch_add(1, std::memory_order_relaxed);
      telemetry_[Latency::command].record(now, sent - now);
      if (latest_.header.seq != last_sent_seq_ &&
          !robot::has_reason(r.reasons, ChainReason::WatchdogHold)) {
        last_sent_seq_ = latest_.header.seq;
        telemetry_[Latency::encoder_to_command].record(now, sent - request.stamp);
        live_e2e_.store(sent - request.stamp, std::memory_order_relaxed);
      }
      const ArmCommand& a = latest_.payload;
      if (a.hand_seq != 0 && a.hand_seq != last_hand_seq_ && out_.hand_count > 0) {
        last_hand_seq_ = a.hand_seq;
        telemetry_[Latency::camera_to_hand_command].record(now, sent - a.hand_capture);
        live_hand_.store(sent - a.hand_capture, std::memory_order_relaxed);
      }
      if (record_ != nullptr) {
        SentCommandMsg rec;
        rec.header = record_seq_.next(request.stamp);
        rec.payload.arm = config_.side;
        rec.payload.sent = sent;
        rec.payload.command = out_;
        rec.payload.requested = a;
        rec.payload.measured = state_;
        if (!record_->try_push(rec)) faults_.raise(AppFault::RingDrop);
      }
      break;
    }
    case ChainAction::Stop:
      (void)backend_.safe_stop();
      stopped_.store(true, std::memory_order_relaxed);
      if (chain_.estop_latched()) faults_.raise(AppFault::EStop);
      break;
    case ChainAction::Block:
      if (chain_.estop_latched()) faults_.raise(AppFault::EStop);
      break;
  }
}

void RobotStage::deactivate() noexcept {
  if (backend_.lifecycle() == robot::Lifecycle::Active) {
    (void)backend_.safe_stop();
    (void)backend_.deactivate();
  } else if (backend_.lifecycle() == robot::Lifecycle::Error) {
    (void)backend_.safe_stop();
  }
  stopped_.store(true, std::memory_order_relaxed);
}

void RobotStage::shutdown() noexcept {}

}  // namespace ace::app
