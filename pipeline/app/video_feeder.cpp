#include "pipeline/app/video_feeder.hpp"

#include <chrono>

#include "hal/camera/file_source.hpp"
#include "pipeline/app/frame_scaler.hpp"

namespace ace::app {

struct VideoFeeder::Source {
  camera::FileSource file;
};

VideoFeeder::VideoFeeder() = default;

VideoFeeder::~VideoFeeder() {
  stop();
}

Status VideoFeeder::configure(const VideoFeederConfig& config) {
  stop();
  if (config.capacity < 2 || config.capacity > 64) {
    return Status::error("video ring: capacity must be 2..64 frames");
  }
  const bool record = config.record_width > 0 || config.record_height > 0;
  if (record && (config.record_width <= 0 || config.record_height <= 0 ||
                 config.record_width > static_cast<int>(recorder::kMaxImageWidth) ||
                 config.record_height > static_cast<int>(recorder::kMaxImageHeight) ||
                 config.record_sink == nullptr)) {
    return Status::error("video ring: the recording size must be 1x1 .. " +
                         std::to_string(recorder::kMaxImageWidth) + "x" +
                         std::to_string(recorder::kMaxImageHeight) + ", with a record sink");
  }
  if (!camera::FileSource::available()) {
    return Status::error("video " + config.path +
                         ": this build has no OpenCV video decoding (pkg-config opencv4)");
  }
  source_ = std::make_unique<Source>();
  camera::CameraConfig c;
  c.device = config.path;
  c.width = 0;  // native size: the tracker letterboxes any size itself
  c.height = 0;
  c.fps = static_cast<int>(config.folder_fps + 0.5);
  c.native_rate = true;
  c.loop = true;
  if (Status s = source_->file.configure(c); !s) return s;
  const camera::Negotiated& n = source_->file.negotiated();
  if (n.width > config.max_width || n.height > config.max_height) {
    return Status::error("video " + config.path + ": frames are " + std::to_string(n.width) + "x" +
                         std::to_string(n.height) + ", larger than the frame ring's " +
                         std::to_string(config.max_width) + "x" +
                         std::to_string(config.max_height));
  }
  record_width_ = record ? config.record_width : 0;
  record_height_ = record ? config.record_height : 0;
  record_sink_ = record ? config.record_sink : nullptr;
  records_.clear();
  if (record) {
    for (int i = 0; i < config.capacity; ++i)
      records_.push_back(std::make_unique<recorder::ImageRecord>());
  }
  width_ = n.width;
  height_ = n.height;
  period_s_ = source_->file.native_period();
  frame_count_ = source_->file.frame_count();
  slot_bytes_ = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3;
  storage_.assign(slot_bytes_ * static_cast<std::size_t>(config.capacity), 0);
  slots_.assign(static_cast<std::size_t>(config.capacity), VideoFrame{});
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    slots_[i].rgb = {storage_.data() + i * slot_bytes_, width_, height_,
                     3 * static_cast<std::size_t>(width_)};
  }
  return Status::ok();
}

Status VideoFeeder::start() {
  if (!source_ || slots_.empty()) return Status::error("video feeder: start() before configure()");
  stop();
  head_.store(0, std::memory_order_relaxed);
  tail_.store(0, std::memory_order_relaxed);
  offered_ = 0;
  dropped_ = 0;
  superseded_ = 0;
  failed_ = false;
  anchored_ = false;
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
  return Status::ok();
}

void VideoFeeder::stop() noexcept {
  running_.store(false, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  if (source_) source_->file.stop();
}

void VideoFeeder::run() noexcept {
  const std::uint64_t capacity = slots_.size();
  camera::Frame frame;
  while (running_.load(std::memory_order_acquire) && !anchored_.load(std::memory_order_acquire)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!running_.load(std::memory_order_acquire)) return;
  MonotonicClock().sleep_until(anchor_.load(std::memory_order_relaxed));
  if (!source_->file.start()) {
    failed_.store(true, std::memory_order_relaxed);
    return;
  }
  while (running_.load(std::memory_order_acquire)) {
    // A bounded wait, so stop() is honoured within 50 ms whatever the video's rate.
    const camera::CaptureResult r = source_->file.wait(frame, monotonic_now() + 50'000'000);
    if (r == camera::CaptureResult::None) continue;
    if (r != camera::CaptureResult::Frame || frame.format != camera::PixelFormat::Bgr24 ||
        frame.width != width_ || frame.height != height_) {
      failed_.store(true, std::memory_order_relaxed);
      return;
    }
    offered_.fetch_add(1, std::memory_order_relaxed);
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    // The slot of frame tail - 1 is the one the vision loop may still be reading.
    if (head - tail_.load(std::memory_order_acquire) >= capacity - 1) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    VideoFrame& slot = slots_[head % capacity];
    std::uint8_t* dst = const_cast<std::uint8_t*>(slot.rgb.data);
    for (int y = 0; y < height_; ++y) {
      const std::uint8_t* src = frame.data + static_cast<std::size_t>(y) * frame.stride;
      std::uint8_t* row = dst + static_cast<std::size_t>(y) * slot.rgb.stride;
      for (int x = 0; x < width_; ++x) {
        row[3 * x] = src[3 * x + 2];
        row[3 * x + 1] = src[3 * x + 1];
        row[3 * x + 2] = src[3 * x];
      }
    }
    slot.capture = frame.timestamp;
    slot.sequence = frame.sequence;
    slot.record = nullptr;
    if (record_sink_ != nullptr && record_sink_->recording()) {
      recorder::ImageRecord& scaled = *records_[head % capacity];
      scale_rgb(slot.rgb, scaled.rgb, record_width_, record_height_);
      scaled.stamp_ns = frame.timestamp;
      slot.record = &scaled;
    }
    head_.store(head + 1, std::memory_order_release);
  }
}

bool VideoFeeder::take_newest(VideoFrame& out) noexcept {
  const std::uint64_t head = head_.load(std::memory_order_acquire);
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (head == tail) return false;
  superseded_.fetch_add(head - tail - 1, std::memory_order_relaxed);
  out = slots_[(head - 1) % slots_.size()];
  tail_.store(head, std::memory_order_release);
  return true;
}

VideoFeederCounters VideoFeeder::counters() const noexcept {
  VideoFeederCounters c;
  c.offered = offered_.load(std::memory_order_relaxed);
  c.dropped = dropped_.load(std::memory_order_relaxed);
  c.written = c.offered - c.dropped;
  c.superseded = superseded_.load(std::memory_order_relaxed);
  c.loops = frame_count_ > 0 ? c.offered / static_cast<std::uint64_t>(frame_count_) : 0;
  c.failed = failed_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace ace::app
