#include "pipeline/app/hand_stage.hpp"

#include <algorithm>

#include "pipeline/app/scripted_hand.hpp"

namespace ace::app {

Status HandStage::configure() {
  if (config_.source == HandSource::video) {
    return Status::error(
        "hand.source video: the hand tracker is not wired into ace run in this build; use "
        "hand.source scripted (the default) or none");
  }
  if (config_.effector == EndEffector::ability_hand ||
      config_.effector == EndEffector::inspire_hand) {
    const retarget::Side side = config_.robot_left ? retarget::Side::kLeft : retarget::Side::kRight;
    const retarget::RetargetConfig rc = config_.effector == EndEffector::ability_hand
                                            ? retarget::ability_hand_config(side)
                                            : retarget::inspire_hand_config(side);
    retargeter_ = std::make_unique<retarget::VectorRetargeter>();
    if (Status s = retargeter_->configure(rc); !s) return std::move(s).context("retargeting");
    joints_ = retargeter_->dof();
    if (joints_ > static_cast<int>(robot::kMaxHandJoints)) {
      return Status::error("retargeting: the hand has too many joints");
    }
    q_ = retarget::HandConfig::Zero(joints_);
  }
  return Status::ok();
}

Status HandStage::activate() {
  started_ = false;
  if (retargeter_) retargeter_->reset();
  return Status::ok();
}

void HandStage::step(const CycleInfo& cycle) noexcept {
  if (!started_) {
    t0_ = cycle.start;
    started_ = true;
  }
  const Nanos capture = cycle.start;
  HandMsg msg;
  msg.header = seq_.next(capture);
  HandFrame& f = msg.payload;
  f.present = config_.source == HandSource::scripted && visible_.load(std::memory_order_relaxed);
  if (f.present) {
    const double t = static_cast<double>(capture - t0_) * 1e-9 + config_.script_offset_s;
    scripted_keypoints(t, config_.phase_s, keypoints_);
    for (std::size_t i = 0; i < keypoints_.size(); ++i) {
      f.keypoints[i] = {keypoints_[i].x, keypoints_[i].y, keypoints_[i].z};
    }
    if (retargeter_ && retargeter_->retarget(keypoints_, q_)) {
      f.joint_count = static_cast<std::uint8_t>(joints_);
      // Robot hands take each joint's opening: 1 at the straight (lower) end, 0 fully flexed.
      for (int j = 0; j < joints_; ++j) {
        const double lo = retargeter_->lower()[j], hi = retargeter_->upper()[j];
        f.joints[static_cast<std::size_t>(j)] =
            hi > lo ? std::clamp((hi - q_[j]) / (hi - lo), 0.0, 1.0) : 1.0;
      }
    } else if (retargeter_) {
      f.present = false;
    }
  }
  f.processed = monotonic_now();
  telemetry_[Latency::hand_stage].record(cycle.start, f.processed - capture);
  out_.write(msg);
}

}  // namespace ace::app
