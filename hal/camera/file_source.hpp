#pragma once
// A camera source that plays a video file or a folder of images (OpenCV videoio/imgcodecs),
// at the native rate or as fast as possible, through the same Frame interface as V4L2:
// BGR24 frames in a buffer allocated at configure(), CLOCK_MONOTONIC timestamps, sequence
// numbers. It feeds tests and the simulated rig. The decoder (FFmpeg or libjpeg/libpng inside
// OpenCV) allocates internally per frame, so the file source is not for a hard real-time loop.
// Without OpenCV in the build configure() fails with a message.

#include <memory>

#include "hal/camera/camera_source.hpp"

namespace ace::camera {

class FileSource final : public CameraSource {
 public:
  FileSource();
  ~FileSource() override;
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  static bool available() noexcept;

  // config.device is the file or folder; width/height 0 keep the native size, otherwise
  // frames are resized; config.fps sets the rate of image folders (videos use their own).
  Status configure(const CameraConfig& config) override;
  Status start() override;
  void stop() noexcept override;
  CaptureResult poll(Frame& frame) noexcept override;
  CaptureResult wait(Frame& frame, Nanos deadline) noexcept override;
  const Negotiated& negotiated() const noexcept override { return negotiated_; }
  CameraError last_error() const noexcept override { return error_; }

  // Frames in the file or folder (a video's count is the container's estimate).
  long frame_count() const noexcept;
  // Seconds per frame at the native rate.
  double native_period() const noexcept;

 private:
  CaptureResult poll_frame(Frame& frame) noexcept;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Negotiated negotiated_;
  CameraError error_ = CameraError::None;
};

}  // namespace ace::camera
