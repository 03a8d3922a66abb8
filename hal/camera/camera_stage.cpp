#include "hal/camera/camera_stage.hpp"

#include <utility>

namespace ace::camera {

CameraStage::CameraStage(CameraSource& source, CameraConfig config, CameraStageOptions options)
    : source_(source), config_(std::move(config)), options_(options) {}

Status CameraStage::configure() {
  if (options_.output != PixelFormat::Unknown && options_.output != PixelFormat::Rgb24 &&
      options_.output != PixelFormat::Bgr24) {
    return Status::error("camera stage: output must be RGB24, BGR24 or none");
  }
  if (options_.stale_after <= 0) return Status::error("camera stage: stale_after must be positive");
  if (Status s = source_.configure(config_); !s) return s;
  convert_ = options_.output != PixelFormat::Unknown;
  if (convert_) {
    const Negotiated& n = source_.negotiated();
    if (Status s = converter_.configure(n.width, n.height, n.format, options_.output); !s) {
      return std::move(s).context("camera " + config_.device);
    }
  }
  return Status::ok();
}

Status CameraStage::activate() {
  status_ = CameraStatus{};
  fresh_ = false;
  was_lost_ = false;
  last_frame_time_ = monotonic_now();
  return source_.start();
}

void CameraStage::set_fault(CameraFault f, bool on) noexcept {
  const std::uint32_t bit = camera_fault_bit(f);
  if (on) {
    status_.faults |= bit;
    status_.latched |= bit;
  } else {
    status_.faults &= ~bit;
  }
}

void CameraStage::step(const CycleInfo& cycle) noexcept {
  fresh_ = false;
  bool got = false;
  CaptureResult r = CaptureResult::None;
  // Drain what is ready and keep the newest: bounded by the buffers the source holds.
  const int polls = options_.drain ? 32 : 1;
  for (int i = 0; i < polls; ++i) {
    Frame next;
    r = source_.poll(next);
    if (r != CaptureResult::Frame) break;
    if (got) ++status_.skipped;
    raw_ = next;
    got = true;
  }
  const bool lost = r == CaptureResult::Disconnected;
  // A lost device takes its buffers with it, the one an earlier poll of this step handed out
  // included: that frame is gone, not merely old.
  if (lost) got = false;
  if (lost && !was_lost_) ++status_.lost_events;
  was_lost_ = lost;
  set_fault(CameraFault::Lost, lost);
  if (r == CaptureResult::EndOfStream) status_.end_of_stream = true;

  if (got) {
    bool usable = !raw_.corrupt;
    if (usable && convert_) usable = converter_.convert(raw_, frame_) == ConvertResult::Ok;
    if (usable && !convert_) frame_ = raw_;
    set_fault(CameraFault::Corrupt, !usable);
    set_fault(CameraFault::Dropped, raw_.dropped > 0);
    status_.dropped_total = raw_.dropped_total;
    if (usable) {
      fresh_ = true;
      last_frame_time_ = cycle.start;
      status_.last_stamp = frame_.timestamp;
      status_.last_sequence = frame_.sequence;
      ++status_.frames;
    }
  }
  set_fault(CameraFault::Stale, cycle.start - last_frame_time_ > options_.stale_after);
  if (channel_ != nullptr) channel_->write(status_);
}

void CameraStage::deactivate() noexcept {
  source_.stop();
  fresh_ = false;
}

void CameraStage::shutdown() noexcept {
  source_.stop();
  fresh_ = false;
}

}  // namespace ace::camera
