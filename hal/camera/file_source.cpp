#include "hal/camera/file_source.hpp"

#if __has_include(<opencv2/videoio.hpp>)
#define ACE_CAMERA_HAVE_OPENCV 1
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#endif

#include <time.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace ace::camera {

#ifdef ACE_CAMERA_HAVE_OPENCV

namespace {

bool is_image_name(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp" || ext == ".ppm" ||
         ext == ".pgm";
}

void sleep_until(Nanos deadline) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline / kNanosPerSecond);
  ts.tv_nsec = static_cast<long>(deadline % kNanosPerSecond);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace

struct FileSource::Impl {
  CameraConfig config;
  cv::VideoCapture video;
  std::vector<std::string> images;  // sorted by name; empty for a video
  std::size_t next_image = 0;
  long count = 0;
  Nanos period = 0;
  cv::Mat decoded;  // what the decoder hands back
  cv::Mat out;      // the frame buffer handed out, allocated at configure
  bool streaming = false;
  Nanos start_time = 0;
  Nanos last_stamp = 0;
  std::uint32_t sequence = 0;

  bool is_video() const { return images.empty(); }

  bool rewind() {
    next_image = 0;
    if (is_video()) return video.set(cv::CAP_PROP_POS_FRAMES, 0);
    return true;
  }

  // Reads the next decoded frame into `decoded`; false at the end.
  bool read_next() {
    if (is_video()) return video.read(decoded) && !decoded.empty();
    while (next_image < images.size()) {
      decoded = cv::imread(images[next_image++], cv::IMREAD_COLOR);
      if (!decoded.empty()) return true;
    }
    return false;
  }
};

FileSource::FileSource() : impl_(std::make_unique<Impl>()) {}
FileSource::~FileSource() = default;

bool FileSource::available() noexcept {
  return true;
}

Status FileSource::configure(const CameraConfig& config) {
  impl_ = std::make_unique<Impl>();
  Impl& m = *impl_;
  m.config = config;
  negotiated_ = Negotiated{};
  error_ = CameraError::None;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path path(config.device);
  double fps = config.fps;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.is_regular_file(ec) && is_image_name(entry.path())) {
        m.images.push_back(entry.path().string());
      }
    }
    std::sort(m.images.begin(), m.images.end());
    if (m.images.empty()) {
      return Status::error("file source " + config.device +
                           ": folder holds no images (.jpg .jpeg .png .bmp .ppm .pgm)");
    }
    if (config.fps <= 0) return Status::error("file source: fps must be positive for a folder");
    m.count = static_cast<long>(m.images.size());
  } else if (fs::is_regular_file(path, ec)) {
    if (!m.video.open(config.device, cv::CAP_FFMPEG)) {
      return Status::error("file source " + config.device +
                           ": OpenCV cannot open it as a video (unknown container or codec)");
    }
    fps = m.video.get(cv::CAP_PROP_FPS);
    if (!(fps > 0.5 && fps < 1000.0)) fps = config.fps > 0 ? config.fps : 30.0;
    m.count = static_cast<long>(m.video.get(cv::CAP_PROP_FRAME_COUNT));
  } else {
    return Status::error("file source " + config.device + ": no such file or folder");
  }
  if (!m.read_next()) {
    return Status::error("file source " + config.device + ": cannot decode the first frame");
  }
  const int native_w = m.decoded.cols;
  const int native_h = m.decoded.rows;
  const int w = config.width > 0 ? config.width : native_w;
  const int h = config.height > 0 ? config.height : native_h;
  if (w != native_w || h != native_h) {
    negotiated_.adjustments = "resized from " + std::to_string(native_w) + "x" +
                              std::to_string(native_h) + " to " + std::to_string(w) + "x" +
                              std::to_string(h);
  }
  m.out.create(h, w, CV_8UC3);
  m.period = static_cast<Nanos>(static_cast<double>(kNanosPerSecond) / fps + 0.5);
  if (!m.rewind()) {
    return Status::error("file source " + config.device + ": cannot seek back to the start");
  }
  negotiated_.width = w;
  negotiated_.height = h;
  negotiated_.stride = w * 3;
  negotiated_.frame_bytes = static_cast<std::uint32_t>(w * h * 3);
  negotiated_.format = PixelFormat::Bgr24;
  // The native period in microseconds over a million keeps fractional rates (29.97) exact enough.
  negotiated_.interval_num = static_cast<std::uint32_t>(m.period / kNanosPerMicro);
  negotiated_.interval_den = 1'000'000;
  negotiated_.buffer_count = 1;
  return Status::ok();
}

Status FileSource::start() {
  Impl& m = *impl_;
  if (m.out.empty()) return Status::error("file source: start() before a successful configure()");
  if (!m.rewind()) return Status::error("file source " + m.config.device + ": cannot rewind");
  m.sequence = 0;
  m.start_time = monotonic_now();
  m.streaming = true;
  return Status::ok();
}

void FileSource::stop() noexcept {
  impl_->streaming = false;
}

CaptureResult FileSource::poll(Frame& frame) noexcept {
  const CaptureResult r = poll_frame(frame);
  if (r != CaptureResult::Frame) frame = {};
  return r;
}

CaptureResult FileSource::poll_frame(Frame& frame) noexcept {
  Impl& m = *impl_;
  if (!m.streaming) return CaptureResult::NotStreaming;
  Nanos now = monotonic_now();
  if (m.config.native_rate && now < m.start_time + static_cast<Nanos>(m.sequence) * m.period) {
    return CaptureResult::None;
  }
  try {
    if (!m.read_next()) {
      if (!m.config.loop) return CaptureResult::EndOfStream;
      if (!m.rewind() || !m.read_next()) {
        error_ = CameraError::ReadFailed;
        return CaptureResult::Error;
      }
    }
    if (m.decoded.size() == m.out.size() && m.decoded.type() == CV_8UC3) {
      m.decoded.copyTo(m.out);
    } else if (m.decoded.type() == CV_8UC3) {
      cv::resize(m.decoded, m.out, m.out.size(), 0, 0, cv::INTER_AREA);
    } else {
      error_ = CameraError::ReadFailed;
      return CaptureResult::Error;
    }
  } catch (...) {
    error_ = CameraError::ReadFailed;
    return CaptureResult::Error;
  }
  now = monotonic_now();
  m.last_stamp = now > m.last_stamp ? now : m.last_stamp + 1;
  frame.format = PixelFormat::Bgr24;
  frame.width = m.out.cols;
  frame.height = m.out.rows;
  frame.stride = static_cast<int>(m.out.step[0]);
  frame.bytes = m.out.total() * m.out.elemSize();
  frame.data = m.out.data;
  frame.timestamp = m.last_stamp;
  frame.timestamp_source = TimestampSource::Dequeue;
  frame.sequence = m.sequence++;
  frame.dropped = 0;
  frame.dropped_total = 0;
  frame.corrupt = false;
  error_ = CameraError::None;
  return CaptureResult::Frame;
}

CaptureResult FileSource::wait(Frame& frame, Nanos deadline) noexcept {
  Impl& m = *impl_;
  for (;;) {
    const CaptureResult r = poll(frame);  // empties `frame` unless it is one
    if (r != CaptureResult::None) return r;
    const Nanos due = m.start_time + static_cast<Nanos>(m.sequence) * m.period;
    if (monotonic_now() >= deadline) return CaptureResult::None;
    sleep_until(due < deadline ? due : deadline);
  }
}

long FileSource::frame_count() const noexcept {
  return impl_->count;
}

double FileSource::native_period() const noexcept {
  return static_cast<double>(impl_->period) / static_cast<double>(kNanosPerSecond);
}

#else

struct FileSource::Impl {};

FileSource::FileSource() = default;
FileSource::~FileSource() = default;

bool FileSource::available() noexcept {
  return false;
}

Status FileSource::configure(const CameraConfig& config) {
  return Status::error("file source " + config.device +
                       ": not built in (this build has no OpenCV: pkg-config opencv4)");
}
Status FileSource::start() {
  return Status::error("file source: not built in (no OpenCV)");
}
void FileSource::stop() noexcept {}
CaptureResult FileSource::poll(Frame& frame) noexcept {
  frame = {};
  return CaptureResult::NotStreaming;
}
CaptureResult FileSource::wait(Frame& frame, Nanos) noexcept {
  frame = {};
  return CaptureResult::NotStreaming;
}
long FileSource::frame_count() const noexcept {
  return 0;
}
double FileSource::native_period() const noexcept {
  return 0.0;
}

#endif

}  // namespace ace::camera
