#include "app/run/hand_stage.hpp"

#include <algorithm>

#include "app/run/scripted_hand.hpp"

namespace ace::app {

Status HandStage::configure() {
  if (tracks_frames(config_.source)) {
    const bool live = config_.source == HandSource::camera;
    tracker_ = std::make_unique<hand::HandTracker>();
    if (preview_channel_ != nullptr && !preview_) preview_ = std::make_unique<CameraPreview>();
    // One inference thread by default: the vision loop's step should not depend on a thread
    // pool's wake-ups; hand.threads trades that for speed on a slow CPU.
    hand::HandTrackerOptions options;
    options.threads = config_.threads;
    options.precision = config_.precision;
    if (config_.detector) {
      options.detector = *config_.detector == HandModel::lite ? hand::ModelVariant::kLite
                                                              : hand::ModelVariant::kFull;
    }
    options.split_detection = config_.split_detection;
    options.verify_model_digests = !config_.custom_models;
    const hand::ModelVariant variant =
        config_.model == HandModel::lite ? hand::ModelVariant::kLite : hand::ModelVariant::kFull;
    if (Status s = tracker_->configure(config_.model_dir, variant, config_.tracked_side, options);
        !s) {
      // The tracker's messages name it already; a missing model file gets the way to fetch it.
      const bool missing = s.message().find("cannot open model file") != std::string::npos ||
                           s.message().find("No such file") != std::string::npos;
      return Status::error(
          s.message() +
          (missing ? " (scripts/fetch-models downloads the models into build/models)" : ""));
    }
    FrameFeederConfig vc;
    vc.path = live ? config_.input.device : config_.input.video;
    vc.live = live;
    vc.width = config_.input.width;
    vc.height = config_.input.height;
    vc.fps = config_.input.fps;
    vc.format = config_.input.format;
    vc.name = config_.name;
    vc.capacity = config_.ring_capacity;
    if (record_sink_ != nullptr) {
      vc.record_width = record_width_;
      vc.record_height = record_height_;
      vc.record_sink = record_sink_;
    }
    feeder_ = std::make_unique<FrameFeeder>();
    if (Status s = feeder_->configure(vc); !s) return std::move(s).context(config_.name);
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
  if (feeder_) {
    tracker_->reset();
    tracking_ = HandTrackingCounters{};
    losses_seen_ = 0;
    if (Status s = feeder_->start(); !s) return s;
  }
  return Status::ok();
}

void HandStage::deactivate() noexcept {
  if (feeder_) feeder_->stop();
}

void HandStage::shutdown() noexcept {
  if (feeder_) feeder_->stop();
}

void HandStage::fill(HandFrame& f) noexcept {
  for (std::size_t i = 0; i < keypoints_.size(); ++i) {
    f.keypoints[i] = {keypoints_[i].x, keypoints_[i].y, keypoints_[i].z};
  }
  if (!retargeter_) return;
  if (!retargeter_->retarget(keypoints_, q_)) {
    f.present = false;
    return;
  }
  f.joint_count = static_cast<std::uint8_t>(joints_);
  // Robot hands take each joint's opening: 1 at the straight (lower) end, 0 fully flexed.
  for (int j = 0; j < joints_; ++j) {
    const double lo = retargeter_->lower()[j], hi = retargeter_->upper()[j];
    f.joints[static_cast<std::size_t>(j)] =
        hi > lo ? std::clamp((hi - q_[j]) / (hi - lo), 0.0, 1.0) : 1.0;
  }
}

void HandStage::publish(HandMsg& msg, Nanos cycle_start, Nanos capture) noexcept {
  msg.payload.processed = monotonic_now();
  telemetry_[config_.latency].record(cycle_start, msg.payload.processed - capture);
  out_.write(msg);
}

void HandStage::step(const CycleInfo& cycle) noexcept {
  if (feeder_) {
    if (!started_) {
      // Frames fall due a third of a period before a cycle starts: decoding (a few ms) and its
      // jitter fit in that, and a frame waits little for the loop.
      feeder_->anchor(cycle.deadline + 2 * cycle.period - cycle.period / 3);
      started_ = true;
    }
    // Lost now, or lost and back since the last cycle: either way this cycle shows it.
    const std::uint64_t losses = feeder_->losses();
    const bool lost = feeder_->camera_lost() || losses != losses_seen_;
    if (config_.faults != nullptr && config_.lost_cameras != nullptr) {
      config_.lost_cameras->set(*config_.faults, AppFault::CameraLost, config_.camera_site, lost);
    } else if (config_.faults != nullptr) {
      config_.faults->set(AppFault::CameraLost, lost);
    }
    losses_seen_ = losses;
    step_tracked();
  } else {
    step_scripted(cycle);
  }
}

void HandStage::step_scripted(const CycleInfo& cycle) noexcept {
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
    fill(f);
  }
  publish(msg, cycle.start, capture);
}

void HandStage::step_tracked() noexcept {
  FeedFrame frame;
  // No new frame: the channel keeps the last message, whose age the control loop judges.
  if (!feeder_->take_newest(frame)) return;
  const Nanos t0 = monotonic_now();
  const bool ok = tracker_->process(frame.rgb, frame.capture, result_);
  const Nanos took = monotonic_now() - t0;
  ++tracking_.frames;
  tracking_.tracker_total += took;
  tracking_.tracker_max = std::max(tracking_.tracker_max, took);
  if (result_.ran_detection) ++tracking_.detections;

  HandMsg msg;
  msg.header = seq_.next(frame.capture);
  HandFrame& f = msg.payload;
  // The operator's hand may also be taken out of view by hand (the h key, tests).
  f.present = ok && result_.hand_present && result_.side_matches && result_.wrist_valid &&
              visible_.load(std::memory_order_relaxed);
  if (f.present) {
    keypoints_ = result_.wrist;
    fill(f);
  }
  if (f.present) ++tracking_.with_hand;
  publish(msg, t0, frame.capture);
  // After the hand is published, so the copy (up to 900 KB) adds nothing to its latency.
  if (record_sink_ != nullptr && frame.record != nullptr)
    (void)record_sink_->offer_image(record_camera_, *frame.record);
  publish_preview(frame);
}

void HandStage::publish_preview(const FeedFrame& frame) noexcept {
  if (preview_channel_ == nullptr || !preview_ || !frame.rgb.valid()) return;
  if (last_preview_ != 0 && frame.capture - last_preview_ < preview_interval_) return;
  last_preview_ = frame.capture;
  // Every step-th pixel in both directions (nearest neighbour): a few thousand copies, so the
  // preview costs the loop microseconds; the console thread compresses it.
  const int w = frame.rgb.width, h = frame.rgb.height;
  const int step = std::max((w + CameraPreview::kMaxWidth - 1) / CameraPreview::kMaxWidth,
                            (h + CameraPreview::kMaxHeight - 1) / CameraPreview::kMaxHeight);
  CameraPreview& p = *preview_;
  p.width = w / step;
  p.height = h / step;
  for (int y = 0; y < p.height; ++y) {
    const std::uint8_t* row =
        frame.rgb.data + static_cast<std::size_t>(y * step) * frame.rgb.stride;
    std::uint8_t* out = p.rgb.data() + static_cast<std::size_t>(3 * y * p.width);
    for (int x = 0; x < p.width; ++x) {
      const std::uint8_t* px = row + static_cast<std::size_t>(3 * x * step);
      out[3 * x] = px[0];
      out[3 * x + 1] = px[1];
      out[3 * x + 2] = px[2];
    }
  }
  p.capture = frame.capture;
  ++p.frame;
  p.present = result_.hand_present;
  for (std::size_t i = 0; i < 21; ++i) {
    p.landmarks[2 * i] = result_.image[i].x / static_cast<float>(w);
    p.landmarks[2 * i + 1] = result_.image[i].y / static_cast<float>(h);
  }
  preview_channel_->write(p);
}

void print_camera_summary(std::FILE* out, const HandStage& stage) {
  const HandTrackingCounters& t = stage.tracking();
  const FrameFeeder& feeder = *stage.feeder();
  const FrameFeederCounters r = feeder.counters();
  const double mean_ms =
      t.frames > 0 ? static_cast<double>(t.tracker_total) * 1e-6 / static_cast<double>(t.frames)
                   : 0.0;
  std::fprintf(
      out,
      "  %s %s: %llu frames tracked, %llu with the hand, %llu palm detections; "
      "tracker mean %.2f ms, max %.2f ms; ring offered %llu written %llu dropped %llu "
      "superseded %llu, video loops %llu%s\n",
      stage.name(), feeder.live() ? "camera" : "video", static_cast<unsigned long long>(t.frames),
      static_cast<unsigned long long>(t.with_hand), static_cast<unsigned long long>(t.detections),
      mean_ms, static_cast<double>(t.tracker_max) * 1e-6,
      static_cast<unsigned long long>(r.offered), static_cast<unsigned long long>(r.written),
      static_cast<unsigned long long>(r.dropped), static_cast<unsigned long long>(r.superseded),
      static_cast<unsigned long long>(r.loops), r.failed ? ", DECODING FAILED" : "");
  if (!feeder.live()) return;
  std::fprintf(out,
               "  %s camera %s: driver dropped %llu, corrupt %llu, lost %llu time(s), "
               "reconnected %llu time(s)%s\n",
               stage.name(), feeder.description().c_str(),
               static_cast<unsigned long long>(r.driver_dropped),
               static_cast<unsigned long long>(r.corrupt), static_cast<unsigned long long>(r.lost),
               static_cast<unsigned long long>(r.reconnects),
               feeder.camera_lost() ? ", LOST at the end" : "");
}

}  // namespace ace::app
