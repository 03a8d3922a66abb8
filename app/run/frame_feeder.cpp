#include "app/run/frame_feeder.hpp"

#include "firmware_like/thread_plan.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>

#include "app/run/frame_scaler.hpp"
#include "hal/camera/file_source.hpp"
#include "hal/camera/frame_converter.hpp"
#include "hal/camera/v4l2_camera.hpp"

namespace ace::app {

namespace {

// A live camera that delivers nothing for this long counts as lost (a stalled driver or a
// cable that still enumerates).
constexpr Nanos kSilentCamera = kNanosPerSecond;

std::string describe_camera(const std::string& path, const camera::Negotiated& n) {
  char buf[160];
  const double fps =
      n.interval_num != 0 ? static_cast<double>(n.interval_den) / n.interval_num : 0.0;
  std::snprintf(buf, sizeof buf, "%s: %s %dx%d, %.4g fps", path.c_str(),
                camera::to_string(n.format), n.width, n.height, fps);
  return buf;
}

}  // namespace

struct FrameFeeder::Source {
  std::unique_ptr<camera::CameraSource> camera;
  camera::FileSource* file = nullptr;  // the same object, when it is a video
  camera::V4l2Camera* v4l2 = nullptr;  // the same object, when it is live
  camera::FrameConverter converter;    // to RGB into its own buffer
};

FrameFeeder::FrameFeeder() = default;

FrameFeeder::~FrameFeeder() {
  stop();
}

Status FrameFeeder::configure(const FrameFeederConfig& config) {
  stop();
  if (config.capacity < 2 || config.capacity > 64) {
    return Status::error("frame ring: capacity must be 2..64 frames");
  }
  const bool record = config.record_width > 0 || config.record_height > 0;
  if (record && (config.record_width <= 0 || config.record_height <= 0 ||
                 config.record_width > static_cast<int>(recorder::kMaxImageWidth) ||
                 config.record_height > static_cast<int>(recorder::kMaxImageHeight) ||
                 config.record_sink == nullptr)) {
    return Status::error("frame ring: the recording size must be 1x1 .. " +
                         std::to_string(recorder::kMaxImageWidth) + "x" +
                         std::to_string(recorder::kMaxImageHeight) + ", with a record sink");
  }
  source_ = std::make_unique<Source>();
  live_ = config.live;
  name_ = config.name;
  camera::CameraConfig c;
  c.device = config.path;
  if (live_) {
    c.width = config.width;
    c.height = config.height;
    c.fps = config.fps;
    c.format = config.format;
    auto v4l2 = std::make_unique<camera::V4l2Camera>();
    source_->v4l2 = v4l2.get();
    source_->camera = std::move(v4l2);
  } else {
    if (!camera::FileSource::available()) {
      return Status::error("video " + config.path +
                           ": this build has no OpenCV video decoding (pkg-config opencv4)");
    }
    c.width = 0;  // native size: the tracker letterboxes any size itself
    c.height = 0;
    c.fps = static_cast<int>(config.folder_fps + 0.5);
    c.native_rate = true;
    c.loop = true;
    auto file = std::make_unique<camera::FileSource>();
    source_->file = file.get();
    source_->camera = std::move(file);
  }
  if (Status s = source_->camera->configure(c); !s) return s;
  const camera::Negotiated& n = source_->camera->negotiated();
  const char* what = live_ ? "camera " : "video ";
  if (n.width > config.max_width || n.height > config.max_height) {
    return Status::error(what + config.path + ": frames are " + std::to_string(n.width) + "x" +
                         std::to_string(n.height) + ", larger than the frame ring's " +
                         std::to_string(config.max_width) + "x" +
                         std::to_string(config.max_height));
  }
  if (Status s =
          source_->converter.configure(n.width, n.height, n.format, camera::PixelFormat::Rgb24);
      !s) {
    return std::move(s).context(what + config.path);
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
  if (live_) {
    period_s_ = n.interval_den != 0 ? static_cast<double>(n.interval_num) / n.interval_den
                                    : 1.0 / config.fps;
    frame_count_ = 0;
    description_ = describe_camera(config.path, n);
  } else {
    period_s_ = source_->file->native_period();
    frame_count_ = source_->file->frame_count();
    description_ = config.path;
  }
  slot_bytes_ = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3;
  storage_.assign(slot_bytes_ * static_cast<std::size_t>(config.capacity), 0);
  slots_.assign(static_cast<std::size_t>(config.capacity), FeedFrame{});
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    slots_[i].rgb = {storage_.data() + i * slot_bytes_, width_, height_,
                     3 * static_cast<std::size_t>(width_)};
  }
  return Status::ok();
}

Status FrameFeeder::start() {
  if (!source_ || slots_.empty()) return Status::error("frame feeder: start() before configure()");
  stop();
  head_.store(0, std::memory_order_relaxed);
  tail_.store(0, std::memory_order_relaxed);
  offered_ = 0;
  dropped_ = 0;
  superseded_ = 0;
  driver_dropped_ = 0;
  corrupt_ = 0;
  lost_ = 0;
  failed_ = false;
  lost_now_ = false;
  anchored_ = false;
  if (live_) {
    if (Status s = source_->camera->start(); !s) return std::move(s).context(description_);
  }
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] {
    // "feed_hand_left": the camera's capture and decoding, beside its vision loop.
    const std::string thread_name = "feed_" + name_;
    (void)rt::apply_thread_class(rt::ThreadClass::kVision, thread_name.c_str());
    live_ ? run_live() : run();
  });
  return Status::ok();
}

void FrameFeeder::stop() noexcept {
  running_.store(false, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  if (source_) source_->camera->stop();
}

void FrameFeeder::run() noexcept {
  camera::Frame frame;
  while (running_.load(std::memory_order_acquire) && !anchored_.load(std::memory_order_acquire)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!running_.load(std::memory_order_acquire)) return;
  MonotonicClock().sleep_until(anchor_.load(std::memory_order_relaxed));
  if (!source_->camera->start()) {
    failed_.store(true, std::memory_order_relaxed);
    return;
  }
  while (running_.load(std::memory_order_acquire)) {
    // A bounded wait, so stop() is honoured within 50 ms whatever the video's rate.
    const camera::CaptureResult r = source_->camera->wait(frame, monotonic_now() + 50'000'000);
    if (r == camera::CaptureResult::None) continue;
    if (r != camera::CaptureResult::Frame || frame.format != camera::PixelFormat::Bgr24 ||
        frame.width != width_ || frame.height != height_) {
      failed_.store(true, std::memory_order_relaxed);
      return;
    }
    offer(frame);
  }
}

void FrameFeeder::run_live() noexcept {
  camera::Frame frame;
  Nanos last_frame = monotonic_now();
  while (running_.load(std::memory_order_acquire)) {
    // A bounded wait, so stop() is honoured within 50 ms whatever the camera does.
    const camera::CaptureResult r = source_->camera->wait(frame, monotonic_now() + 50'000'000);
    const Nanos now = monotonic_now();
    if (r == camera::CaptureResult::Frame) {
      last_frame = now;
      set_lost(false);
      driver_dropped_.fetch_add(frame.dropped, std::memory_order_relaxed);
      offer(frame);
      continue;
    }
    if (r == camera::CaptureResult::None) {
      if (now - last_frame > kSilentCamera) set_lost(true);
      continue;
    }
    // Disconnected (or an error the HAL answers by reopening): every later wait() tries to
    // reopen the device, at most once per reconnect interval; do not spin meanwhile.
    set_lost(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void FrameFeeder::set_lost(bool lost) noexcept {
  if (lost == lost_now_.load(std::memory_order_relaxed)) return;
  lost_now_.store(lost, std::memory_order_relaxed);
  if (lost) {
    lost_.fetch_add(1, std::memory_order_relaxed);
    const camera::CameraError e = source_->camera->last_error();
    std::fprintf(stderr,
                 "\n%s: camera %s lost (%s): no new frames, the hand holds; reopening it about "
                 "once a second\n",
                 name_.c_str(), description_.c_str(),
                 e != camera::CameraError::None ? camera::to_string(e) : "no frame for 1 s");
  } else {
    std::fprintf(stderr, "\n%s: camera %s is back, capturing again\n", name_.c_str(),
                 description_.c_str());
  }
}

void FrameFeeder::offer(const camera::Frame& frame) noexcept {
  camera::Frame rgb;
  if (source_->converter.convert(frame, rgb) != camera::ConvertResult::Ok || rgb.width != width_ ||
      rgb.height != height_) {
    // A corrupt MJPEG frame (or a mode the reopened camera changed): count it, take the next.
    corrupt_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const std::uint64_t capacity = slots_.size();
  offered_.fetch_add(1, std::memory_order_relaxed);
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  // The slot of frame tail - 1 is the one the vision loop may still be reading.
  if (head - tail_.load(std::memory_order_acquire) >= capacity - 1) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  FeedFrame& slot = slots_[head % capacity];
  std::uint8_t* dst = const_cast<std::uint8_t*>(slot.rgb.data);
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(dst + static_cast<std::size_t>(y) * slot.rgb.stride,
                rgb.data + static_cast<std::size_t>(y) * static_cast<std::size_t>(rgb.stride),
                row_bytes);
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

bool FrameFeeder::take_newest(FeedFrame& out) noexcept {
  const std::uint64_t head = head_.load(std::memory_order_acquire);
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (head == tail) return false;
  superseded_.fetch_add(head - tail - 1, std::memory_order_relaxed);
  out = slots_[(head - 1) % slots_.size()];
  tail_.store(head, std::memory_order_release);
  return true;
}

FrameFeederCounters FrameFeeder::counters() const noexcept {
  FrameFeederCounters c;
  c.offered = offered_.load(std::memory_order_relaxed);
  c.dropped = dropped_.load(std::memory_order_relaxed);
  c.written = c.offered - c.dropped;
  c.superseded = superseded_.load(std::memory_order_relaxed);
  c.loops = frame_count_ > 0 ? c.offered / static_cast<std::uint64_t>(frame_count_) : 0;
  c.failed = failed_.load(std::memory_order_relaxed);
  c.driver_dropped = driver_dropped_.load(std::memory_order_relaxed);
  c.corrupt = corrupt_.load(std::memory_order_relaxed);
  c.lost = lost_.load(std::memory_order_relaxed);
  c.reconnects = source_ && source_->v4l2 != nullptr ? source_->v4l2->reconnects() : 0;
  return c;
}

}  // namespace ace::app
