#pragma once
// The camera interface shared by the V4L2 backend and the file source: configure (allocates
// every buffer), start/stop, and a non-blocking poll() or a deadline-bounded wait() that hand
// out a Frame view. poll() and wait() never allocate.

#include <cstdint>
#include <string>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/camera/frame.hpp"

namespace ace::camera {

struct CameraConfig {
  std::string device;  // /dev/videoN, a video file, or a folder of images
  int width = 640;     // 0: keep the source's size
  int height = 480;
  int fps = 30;                            // requested rate; for image folders the playback rate
  PixelFormat format = PixelFormat::Yuyv;  // V4L2: Yuyv or Mjpeg; files always give Bgr24
  int buffer_count = 4;                    // V4L2 mmap buffers requested
  bool native_rate = true;  // files: pace at the native rate, else as fast as possible
  bool loop = false;        // files: start again at the end
  Nanos reconnect_interval = kNanosPerSecond;  // V4L2: time between reopen attempts
};

// What the source actually applied after negotiation.
struct Negotiated {
  int width = 0;
  int height = 0;
  int stride = 0;
  std::uint32_t frame_bytes = 0;  // sizeimage
  PixelFormat format = PixelFormat::Unknown;
  std::uint32_t interval_num = 0;  // seconds per frame = num / den
  std::uint32_t interval_den = 0;
  int buffer_count = 0;
  std::string adjustments;  // empty when everything was applied as requested
};

enum class CaptureResult : std::uint8_t {
  Frame,         // `frame` holds a new frame
  None,          // nothing ready yet (poll) or the deadline passed (wait)
  NotStreaming,  // start() has not been called, or stop() was
  EndOfStream,   // a file source reached its end (loop off)
  Disconnected,  // the device vanished; later calls try to reopen it
  Error,         // an unexpected failure; see last_error()
};

const char* to_string(CaptureResult result) noexcept;

// Why the last call did not deliver a frame (hot-path code reports these, never strings).
enum class CameraError : std::uint8_t {
  None,
  DeviceLost,     // ENODEV/POLLERR: unplugged or the driver went away
  ReopenFailed,   // a reconnect attempt failed; it is retried later
  DequeueFailed,  // VIDIOC_DQBUF failed with another errno
  RequeueFailed,  // VIDIOC_QBUF failed
  PollFailed,     // poll() itself failed
  ReadFailed,     // a file source could not decode the next frame
};

const char* to_string(CameraError error) noexcept;

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  virtual Status configure(const CameraConfig& config) = 0;
  virtual Status start() = 0;
  virtual void stop() noexcept = 0;
  // Any result but Frame empties `frame`: a view kept from an earlier call may point into a
  // buffer that a lost device has since unmapped, so it must not survive a failed call.
  virtual CaptureResult poll(Frame& frame) noexcept = 0;
  // Blocks until a frame arrives or CLOCK_MONOTONIC reaches `deadline`.
  virtual CaptureResult wait(Frame& frame, Nanos deadline) noexcept = 0;
  virtual const Negotiated& negotiated() const noexcept = 0;
  virtual CameraError last_error() const noexcept = 0;
};

}  // namespace ace::camera
