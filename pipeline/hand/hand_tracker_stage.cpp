#include "pipeline/hand/hand_tracker_stage.hpp"

#include <utility>

namespace ace::hand {

HandTrackerStage::HandTrackerStage(const camera::CameraStage& camera,
                                   LatestValue<HandKeypointsMessage>& out, HandStageConfig config)
    : camera_(camera), out_(out), config_(std::move(config)) {}

Status HandTrackerStage::configure() {
  return std::move(
             tracker_.configure(config_.model_dir, config_.variant, config_.side, config_.tracker))
      .context("stage 'hand'");
}

Status HandTrackerStage::activate() {
  tracker_.reset();
  counters_ = HandStageCounters{};
  faults_ = hand_fault_bit(HandFault::Lost);
  latched_ = faults_;
  had_hand_ = false;
  return Status::ok();
}

void HandTrackerStage::set_fault(HandFault f, bool on) noexcept {
  const std::uint32_t bit = hand_fault_bit(f);
  if (on) {
    faults_ |= bit;
    latched_ |= bit;
  } else {
    faults_ &= ~bit;
  }
}

void HandTrackerStage::step(const CycleInfo& /*cycle*/) noexcept {
  if (!camera_.fresh()) return;
  const camera::Frame& frame = camera_.frame();
  const RgbImageView view{frame.data, frame.width, frame.height,
                          static_cast<std::size_t>(frame.stride > 0 ? frame.stride : 0)};
  const Nanos t0 = monotonic_now();
  const bool ok = frame.format == camera::PixelFormat::Rgb24 &&
                  tracker_.process(view, frame.timestamp, result_);
  const Nanos took = monotonic_now() - t0;
  counters_.last_process = took;
  if (took > counters_.max_process) counters_.max_process = took;
  ++counters_.frames;
  if (result_.ran_detection) ++counters_.detections;

  const bool hand = ok && result_.hand_present;
  const bool usable = hand && result_.side_matches && result_.wrist_valid;
  set_fault(HandFault::NoFrame, !ok);
  set_fault(HandFault::Lost, ok && !hand);
  set_fault(HandFault::WrongSide, hand && !result_.side_matches);
  if (had_hand_ && !hand) ++counters_.lost_events;
  had_hand_ = hand;
  if (usable) ++counters_.with_hand;

  HandKeypoints& k = message_.payload;
  k.hold = !usable;
  k.present = usable;
  k.presence = result_.presence;
  k.handedness = result_.handedness;
  k.faults = faults_;
  k.camera_sequence = frame.sequence;
  if (usable) {
    k.wrist = result_.wrist;
    k.world = result_.world;
    k.image = result_.image;
  }
  // On hold the last good keypoints stay in the message, so a consumer that ignores `hold`
  // still sees the last pose instead of zeros.
  message_.header = sequence_.next(frame.timestamp);
  out_.write(message_);
}

}  // namespace ace::hand
