#include "hal/camera/camera_source.hpp"

namespace ace::camera {

const char* to_string(CaptureResult result) noexcept {
  switch (result) {
    case CaptureResult::Frame:
      return "frame";
    case CaptureResult::None:
      return "none";
    case CaptureResult::NotStreaming:
      return "not streaming";
    case CaptureResult::EndOfStream:
      return "end of stream";
    case CaptureResult::Disconnected:
      return "disconnected";
    case CaptureResult::Error:
      return "error";
  }
  return "?";
}

const char* to_string(CameraError error) noexcept {
  switch (error) {
    case CameraError::None:
      return "none";
    case CameraError::DeviceLost:
      return "device lost (unplugged or driver gone)";
    case CameraError::ReopenFailed:
      return "reopen failed (retrying)";
    case CameraError::DequeueFailed:
      return "VIDIOC_DQBUF failed";
    case CameraError::RequeueFailed:
      return "VIDIOC_QBUF failed";
    case CameraError::PollFailed:
      return "poll() failed";
    case CameraError::ReadFailed:
      return "could not read the next frame";
  }
  return "?";
}

}  // namespace ace::camera
