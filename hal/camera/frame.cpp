#include "hal/camera/frame.hpp"

namespace ace::camera {

const char* to_string(PixelFormat format) noexcept {
  switch (format) {
    case PixelFormat::Yuyv:
      return "YUYV";
    case PixelFormat::Mjpeg:
      return "MJPEG";
    case PixelFormat::Rgb24:
      return "RGB24";
    case PixelFormat::Bgr24:
      return "BGR24";
    case PixelFormat::Unknown:
      break;
  }
  return "unknown";
}

PixelFormat format_from_fourcc(std::uint32_t code) noexcept {
  if (code == kFourccYuyv) return PixelFormat::Yuyv;
  if (code == kFourccMjpeg) return PixelFormat::Mjpeg;
  return PixelFormat::Unknown;
}

std::uint32_t fourcc_of(PixelFormat format) noexcept {
  switch (format) {
    case PixelFormat::Yuyv:
      return kFourccYuyv;
    case PixelFormat::Mjpeg:
      return kFourccMjpeg;
    default:
      return 0;
  }
}

}  // namespace ace::camera
