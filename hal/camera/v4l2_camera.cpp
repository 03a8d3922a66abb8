#include "hal/camera/v4l2_camera.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "hal/camera/v4l2_ioctl.hpp"
#include "hal/camera/v4l2_probe.hpp"

namespace ace::camera {
namespace {

std::string errno_text(int err) {
  return std::string(std::strerror(err));
}

// What a failed ioctl's errno means for the user, beyond strerror.
std::string errno_hint(int err) {
  if (err == EBUSY) {
    return " (device busy: another program is streaming from it; find it with fuser " +
           std::string("or lsof on the device node)");
  }
  if (err == ENODEV) return " (the device went away)";
  return "";
}

// The capture formats a node offers, as "YUYV, NV12, …", for error messages.
std::string offered_formats(int fd) {
  std::string list;
  v4l2_fmtdesc desc{};
  desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  for (desc.index = 0; desc.index < 512 && xioctl(fd, VIDIOC_ENUM_FMT, &desc) == 0; ++desc.index) {
    if (!list.empty()) list += ", ";
    if (desc.index >= 12) {
      list += "…";
      break;
    }
    list += fourcc_text(desc.pixelformat);
  }
  return list.empty() ? "none" : list;
}

Nanos timeval_nanos(const timeval& tv) noexcept {
  return static_cast<Nanos>(tv.tv_sec) * kNanosPerSecond +
         static_cast<Nanos>(tv.tv_usec) * kNanosPerMicro;
}

void append(std::string& notes, const std::string& what) {
  if (!notes.empty()) notes += "; ";
  notes += what;
}

}  // namespace

Status check_capabilities(const char* device, std::uint32_t device_caps) {
  if ((device_caps & V4L2_CAP_VIDEO_CAPTURE) == 0) {
    return Status::error(std::string(device) +
                         " is not a video capture device (no V4L2_CAP_VIDEO_CAPTURE; it may be an "
                         "output or metadata node: list nodes with v4l2-ctl --list-devices)");
  }
  if ((device_caps & V4L2_CAP_STREAMING) == 0) {
    return Status::error(std::string(device) +
                         " cannot stream (no V4L2_CAP_STREAMING); only read() I/O is offered, "
                         "which this backend does not use");
  }
  return Status::ok();
}

V4l2Camera::~V4l2Camera() {
  close();
}

Status V4l2Camera::configure(const CameraConfig& config) {
  close();
  config_ = config;
  configured_ = false;
  lost_ = false;
  want_streaming_ = false;
  if (config_.format != PixelFormat::Yuyv && config_.format != PixelFormat::Mjpeg) {
    return Status::error(std::string("camera format ") + to_string(config_.format) +
                         " is not a capture format; request YUYV or MJPEG");
  }
  if (config_.buffer_count < 2 || config_.buffer_count > kMaxBuffers) {
    return Status::error("camera buffer_count must be 2.." + std::to_string(kMaxBuffers));
  }
  negotiated_ = Negotiated{};
  Status s = open_device();
  if (s) s = negotiate_format();
  if (s) s = negotiate_rate();
  if (s) s = map_buffers();
  if (!s) {
    close();
    return std::move(s).context("camera " + config_.device);
  }
  configured_ = true;
  return Status::ok();
}

Status V4l2Camera::open_device() {
  fd_ = ::open(config_.device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    last_errno_ = errno;
    std::string hint;
    if (last_errno_ == ENOENT) hint = " (no such device: is the camera plugged in? ls /dev/video*)";
    if (last_errno_ == EACCES) hint = " (permission denied: add the user to the 'video' group)";
    return Status::error("cannot open: " + errno_text(last_errno_) + hint);
  }
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && !S_ISCHR(st.st_mode)) {
    return Status::error("not a V4L2 device (not a character device)");
  }
  v4l2_capability cap{};
  if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) < 0) {
    last_errno_ = errno;
    return Status::error("not a V4L2 device (VIDIOC_QUERYCAP: " + errno_text(last_errno_) + ")");
  }
  const std::uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  return check_capabilities(config_.device.c_str(), caps);
}

Status V4l2Camera::negotiate_format() {
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<std::uint32_t>(config_.width);
  fmt.fmt.pix.height = static_cast<std::uint32_t>(config_.height);
  fmt.fmt.pix.pixelformat = fourcc_of(config_.format);
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(fd_, VIDIOC_S_FMT, &fmt) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_S_FMT failed: " + errno_text(last_errno_) +
                         errno_hint(last_errno_));
  }
  // Read back what the driver really holds: S_FMT's answer and G_FMT must agree, G_FMT wins.
  if (xioctl(fd_, VIDIOC_G_FMT, &fmt) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_G_FMT failed: " + errno_text(last_errno_));
  }
  const v4l2_pix_format& pix = fmt.fmt.pix;
  const PixelFormat applied = format_from_fourcc(pix.pixelformat);
  // A driver answers an unsupported request with a format of its choice; the consumer was set
  // up for the requested one, so anything else is refused rather than passed on.
  if (applied != config_.format) {
    return Status::error(std::string("the device does not offer ") + to_string(config_.format) +
                         " (it answered with " + fourcc_text(pix.pixelformat) +
                         "; it offers: " + offered_formats(fd_) +
                         "); request YUYV or MJPEG as listed by 'ace camera probe'");
  }
  if (static_cast<int>(pix.width) != config_.width ||
      static_cast<int>(pix.height) != config_.height) {
    append(negotiated_.adjustments,
           "size " + std::to_string(config_.width) + "x" + std::to_string(config_.height) + " -> " +
               std::to_string(pix.width) + "x" + std::to_string(pix.height));
  }
  if (applied == PixelFormat::Yuyv &&
      (pix.bytesperline < pix.width * 2 || pix.sizeimage < pix.bytesperline * pix.height)) {
    return Status::error("driver reported an inconsistent YUYV layout (bytesperline " +
                         std::to_string(pix.bytesperline) + ", sizeimage " +
                         std::to_string(pix.sizeimage) + ")");
  }
  negotiated_.width = static_cast<int>(pix.width);
  negotiated_.height = static_cast<int>(pix.height);
  negotiated_.stride = applied == PixelFormat::Yuyv ? static_cast<int>(pix.bytesperline) : 0;
  negotiated_.frame_bytes = pix.sizeimage;
  negotiated_.format = applied;
  return Status::ok();
}

Status V4l2Camera::negotiate_rate() {
  if (config_.fps <= 0) return Status::error("camera fps must be positive");
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_G_PARM, &parm) < 0 ||
      (parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME) == 0) {
    append(negotiated_.adjustments, "the driver does not let the frame rate be set");
    return Status::ok();
  }
  parm.parm.capture.timeperframe.numerator = 1;
  parm.parm.capture.timeperframe.denominator = static_cast<std::uint32_t>(config_.fps);
  if (xioctl(fd_, VIDIOC_S_PARM, &parm) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_S_PARM failed: " + errno_text(last_errno_) +
                         errno_hint(last_errno_));
  }
  if (xioctl(fd_, VIDIOC_G_PARM, &parm) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_G_PARM failed: " + errno_text(last_errno_));
  }
  const v4l2_fract& tpf = parm.parm.capture.timeperframe;
  negotiated_.interval_num = tpf.numerator;
  negotiated_.interval_den = tpf.denominator;
  // Compare 1/fps with num/den exactly (cross-multiplied).
  if (static_cast<std::uint64_t>(tpf.numerator) * static_cast<std::uint64_t>(config_.fps) !=
      tpf.denominator) {
    append(negotiated_.adjustments, "frame interval 1/" + std::to_string(config_.fps) + " s -> " +
                                        std::to_string(tpf.numerator) + "/" +
                                        std::to_string(tpf.denominator) + " s");
  }
  return Status::ok();
}

Status V4l2Camera::map_buffers() {
  v4l2_requestbuffers req{};
  req.count = static_cast<std::uint32_t>(config_.buffer_count);
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &req) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_REQBUFS (mmap) failed: " + errno_text(last_errno_) +
                         errno_hint(last_errno_));
  }
  if (req.count < 2) {
    return Status::error("the driver granted " + std::to_string(req.count) +
                         " buffer(s); streaming needs at least 2");
  }
  const int granted = req.count > static_cast<std::uint32_t>(kMaxBuffers)
                          ? kMaxBuffers
                          : static_cast<int>(req.count);
  for (int i = 0; i < granted; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = static_cast<std::uint32_t>(i);
    if (xioctl(fd_, VIDIOC_QUERYBUF, &buf) < 0) {
      last_errno_ = errno;
      return Status::error("VIDIOC_QUERYBUF failed: " + errno_text(last_errno_));
    }
    void* p = ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buf.m.offset);
    if (p == MAP_FAILED) {
      last_errno_ = errno;
      return Status::error("mmap of buffer " + std::to_string(i) +
                           " failed: " + errno_text(last_errno_));
    }
    buffers_[i].start = p;
    buffers_[i].length = buf.length;
    buffer_count_ = i + 1;
  }
  if (static_cast<int>(req.count) != config_.buffer_count) {
    append(negotiated_.adjustments,
           "buffers " + std::to_string(config_.buffer_count) + " -> " + std::to_string(granted));
  }
  negotiated_.buffer_count = granted;
  return Status::ok();
}

Status V4l2Camera::queue_all_and_stream_on() {
  for (int i = 0; i < buffer_count_; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = static_cast<std::uint32_t>(i);
    if (xioctl(fd_, VIDIOC_QBUF, &buf) < 0) {
      last_errno_ = errno;
      return Status::error("VIDIOC_QBUF failed: " + errno_text(last_errno_));
    }
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_STREAMON, &type) < 0) {
    last_errno_ = errno;
    return Status::error("VIDIOC_STREAMON failed: " + errno_text(last_errno_) +
                         errno_hint(last_errno_));
  }
  held_ = -1;
  sequence_.reset();
  streaming_ = true;
  return Status::ok();
}

Status V4l2Camera::start() {
  if (!configured_) return Status::error("camera: start() before a successful configure()");
  want_streaming_ = true;
  if (streaming_) return Status::ok();
  if (lost_) return Status::ok();  // poll() reopens and restarts the stream
  return queue_all_and_stream_on().context("camera " + config_.device);
}

void V4l2Camera::stop() noexcept {
  want_streaming_ = false;
  if (streaming_ && fd_ >= 0) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    // STREAMOFF returns every buffer to the dequeued state, including the held one.
    (void)xioctl(fd_, VIDIOC_STREAMOFF, &type);
  }
  streaming_ = false;
  held_ = -1;
}

void V4l2Camera::unmap_buffers() noexcept {
  for (int i = 0; i < buffer_count_; ++i) {
    if (buffers_[i].start != nullptr) ::munmap(buffers_[i].start, buffers_[i].length);
    buffers_[i] = Buffer{};
  }
  buffer_count_ = 0;
}

void V4l2Camera::close() noexcept {
  const bool keep_wanting = want_streaming_;
  stop();
  want_streaming_ = keep_wanting;
  unmap_buffers();
  if (fd_ >= 0) {
    // Buffers are unmapped, so the driver may free them now.
    v4l2_requestbuffers req{};
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    (void)xioctl(fd_, VIDIOC_REQBUFS, &req);
    ::close(fd_);
    fd_ = -1;
  }
}

void V4l2Camera::lose_device() noexcept {
  close();
  lost_ = true;
  error_ = CameraError::DeviceLost;
  next_reconnect_ = monotonic_now() + config_.reconnect_interval;
}

// Reopening runs the configure path, which allocates (messages, mmap bookkeeping); it happens
// at most once per reconnect_interval and only while the device is gone.
bool V4l2Camera::try_reconnect() noexcept {
  const Nanos now = monotonic_now();
  if (now < next_reconnect_) return false;
  next_reconnect_ = now + config_.reconnect_interval;
  try {
    const bool wanted = want_streaming_;
    const CameraConfig config = config_;
    Status s = configure(config);
    if (s && wanted) s = start();
    want_streaming_ = wanted;
    if (!s) {
      close();
      lost_ = true;
      configured_ = true;  // keep the settings for the next attempt
      error_ = CameraError::ReopenFailed;
      return false;
    }
  } catch (...) {
    lost_ = true;
    error_ = CameraError::ReopenFailed;
    return false;
  }
  ++reconnects_;
  error_ = CameraError::None;
  return true;
}

bool V4l2Camera::requeue_held() noexcept {
  if (held_ < 0) return true;
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  buf.index = static_cast<std::uint32_t>(held_);
  held_ = -1;
  if (xioctl(fd_, VIDIOC_QBUF, &buf) < 0) {
    last_errno_ = errno;
    if (last_errno_ == ENODEV) {
      lose_device();
    } else {
      error_ = CameraError::RequeueFailed;
    }
    return false;
  }
  return true;
}

CaptureResult V4l2Camera::dequeue(Frame& frame, int timeout_ms) noexcept {
  if (lost_ && !try_reconnect()) return CaptureResult::Disconnected;
  if (!streaming_) return CaptureResult::NotStreaming;

  pollfd pfd{fd_, POLLIN, 0};
  int r;
  do {
    r = ::poll(&pfd, 1, timeout_ms);
  } while (r < 0 && errno == EINTR);
  if (r < 0) {
    last_errno_ = errno;
    error_ = CameraError::PollFailed;
    return CaptureResult::Error;
  }
  if (r == 0) return CaptureResult::None;
  if ((pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 && (pfd.revents & POLLIN) == 0) {
    lose_device();
    return CaptureResult::Disconnected;
  }

  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_DQBUF, &buf) < 0) {
    last_errno_ = errno;
    if (last_errno_ == EAGAIN) return CaptureResult::None;
    if (last_errno_ == ENODEV) {
      lose_device();
      return CaptureResult::Disconnected;
    }
    error_ = CameraError::DequeueFailed;
    return CaptureResult::Error;
  }
  if (buf.index >= static_cast<std::uint32_t>(buffer_count_)) {
    error_ = CameraError::DequeueFailed;
    return CaptureResult::Error;
  }
  // The previous frame stays valid until a newer one is in hand (a poll that finds nothing
  // leaves it alone); now its buffer goes back to the driver.
  if (held_ != static_cast<int>(buf.index) && !requeue_held()) {
    v4l2_buffer back = buf;
    if (!lost_) (void)xioctl(fd_, VIDIOC_QBUF, &back);
    return lost_ ? CaptureResult::Disconnected : CaptureResult::Error;
  }
  held_ = static_cast<int>(buf.index);
  const Buffer& b = buffers_[held_];

  frame.format = negotiated_.format;
  frame.width = negotiated_.width;
  frame.height = negotiated_.height;
  frame.stride = negotiated_.stride;
  frame.data = static_cast<const std::uint8_t*>(b.start);
  // bytesused is what the driver filled (variable for MJPEG); never trust it beyond the mapping.
  frame.bytes = buf.bytesused <= b.length ? buf.bytesused : b.length;
  if ((buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
    frame.timestamp = timeval_nanos(buf.timestamp);
    frame.timestamp_source = TimestampSource::Driver;
  } else {
    frame.timestamp = monotonic_now();
    frame.timestamp_source = TimestampSource::Dequeue;
    ++non_monotonic_;
  }
  frame.sequence = buf.sequence;
  frame.dropped = sequence_.observe(buf.sequence);
  frame.dropped_total = sequence_.total();
  frame.corrupt = (buf.flags & V4L2_BUF_FLAG_ERROR) != 0;
  error_ = CameraError::None;
  return CaptureResult::Frame;
}

CaptureResult V4l2Camera::poll(Frame& frame) noexcept {
  const CaptureResult r = dequeue(frame, 0);
  if (r != CaptureResult::Frame) frame = {};
  return r;
}

CaptureResult V4l2Camera::wait(Frame& frame, Nanos deadline) noexcept {
  for (;;) {
    const Nanos left = deadline - monotonic_now();
    const int timeout_ms =
        left <= 0 ? 0 : static_cast<int>((left + kNanosPerMilli - 1) / kNanosPerMilli);
    const CaptureResult r = dequeue(frame, timeout_ms);
    if (r != CaptureResult::Frame) frame = {};
    // EAGAIN after a wake-up (another reader, spurious) retries until the deadline.
    if (r != CaptureResult::None || left <= 0) return r;
    if (lost_) return CaptureResult::Disconnected;
  }
}

}  // namespace ace::camera
