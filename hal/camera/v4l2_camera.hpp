#pragma once
// V4L2 capture backend: QUERYCAP checks, S_FMT/G_FMT and S_PARM negotiation with the applied
// values read back, mmap streaming with poll(), driver timestamps checked for CLOCK_MONOTONIC,
// sequence-gap accounting, and reconnect after the device vanishes.
//
// The frame handed out by poll()/wait() points into a driver buffer that the camera holds until
// a newer frame is dequeued (a poll that finds nothing leaves it valid) or stop(); every other
// buffer stays queued so the driver keeps capturing.

#include <cstddef>
#include <cstdint>

#include "hal/camera/camera_source.hpp"
#include "hal/camera/sequence_tracker.hpp"

namespace ace::camera {

// Capability bits (the kernel's V4L2_CAP_*) a capture device must have.
Status check_capabilities(const char* device, std::uint32_t device_caps);

class V4l2Camera final : public CameraSource {
 public:
  static constexpr int kMaxBuffers = 16;

  V4l2Camera() = default;
  ~V4l2Camera() override;
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  Status configure(const CameraConfig& config) override;
  Status start() override;
  void stop() noexcept override;
  CaptureResult poll(Frame& frame) noexcept override;
  CaptureResult wait(Frame& frame, Nanos deadline) noexcept override;
  const Negotiated& negotiated() const noexcept override { return negotiated_; }
  CameraError last_error() const noexcept override { return error_; }

  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }
  bool is_streaming() const noexcept { return streaming_; }
  // errno of the last failed system call (0 when none).
  int last_errno() const noexcept { return last_errno_; }
  std::uint64_t reconnects() const noexcept { return reconnects_; }
  // Frames whose timestamp was not CLOCK_MONOTONIC and was replaced at dequeue.
  std::uint64_t non_monotonic_stamps() const noexcept { return non_monotonic_; }

 private:
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };

  Status open_device();
  Status negotiate_format();
  Status negotiate_rate();
  Status map_buffers();
  Status queue_all_and_stream_on();
  void unmap_buffers() noexcept;
  void lose_device() noexcept;
  bool try_reconnect() noexcept;
  bool requeue_held() noexcept;
  CaptureResult dequeue(Frame& frame, int timeout_ms) noexcept;

  CameraConfig config_;
  Negotiated negotiated_;
  SequenceTracker sequence_;
  Buffer buffers_[kMaxBuffers];
  int buffer_count_ = 0;
  int held_ = -1;  // index of the buffer the last frame points into
  int fd_ = -1;
  bool configured_ = false;
  bool streaming_ = false;
  bool want_streaming_ = false;  // start() was called and stop() was not
  bool lost_ = false;
  Nanos next_reconnect_ = 0;
  CameraError error_ = CameraError::None;
  int last_errno_ = 0;
  std::uint64_t reconnects_ = 0;
  std::uint64_t non_monotonic_ = 0;
};

}  // namespace ace::camera
