#include "hal/camera/mjpeg_decoder.hpp"

#if __has_include(<opencv2/imgcodecs.hpp>)
#define ACE_CAMERA_HAVE_OPENCV 1
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#endif

#include <string>

namespace ace::camera {

const char* to_string(DecodeResult result) noexcept {
  switch (result) {
    case DecodeResult::Ok:
      return "ok";
    case DecodeResult::Corrupt:
      return "corrupt JPEG data";
    case DecodeResult::WrongSize:
      return "JPEG size differs from the configured size";
    case DecodeResult::Unavailable:
      return "MJPEG decoding not built in";
  }
  return "?";
}

#ifdef ACE_CAMERA_HAVE_OPENCV

struct MjpegDecoder::Impl {
  int width = 0;
  int height = 0;
};

MjpegDecoder::MjpegDecoder() : impl_(std::make_unique<Impl>()) {}
MjpegDecoder::~MjpegDecoder() = default;

bool MjpegDecoder::available() noexcept {
  return true;
}

Status MjpegDecoder::open(int width, int height) {
  if (width <= 0 || height <= 0) return Status::error("MJPEG decoder: size must be positive");
  impl_->width = width;
  impl_->height = height;
  return Status::ok();
}

DecodeResult MjpegDecoder::decode(const std::uint8_t* jpeg, std::size_t bytes, MutablePlaneView dst,
                                  bool bgr) noexcept {
  if (impl_->width == 0) return DecodeResult::Corrupt;
  JpegInfo info;
  last_check_ = parse_jpeg_header(jpeg, bytes, info);
  if (last_check_ != JpegCheck::Ok) return DecodeResult::Corrupt;
  if (info.width != impl_->width || info.height != impl_->height) return DecodeResult::WrongSize;
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 3;
  if (dst.stride < static_cast<int>(row) ||
      static_cast<std::size_t>(dst.stride) * static_cast<std::size_t>(impl_->height - 1) + row >
          dst.bytes) {
    return DecodeResult::WrongSize;
  }
  try {
    // Padding after EOI (some cameras send whole transfer sizes) is left out.
    const cv::Mat in(1, static_cast<int>(info.end), CV_8UC1, const_cast<std::uint8_t*>(jpeg));
    // libjpeg decodes straight into the caller's buffer: imdecode keeps a destination whose
    // size and type already match (orientation tags are ignored, so nothing rotates).
    cv::Mat target(impl_->height, impl_->width, CV_8UC3, dst.data,
                   static_cast<std::size_t>(dst.stride));
    cv::imdecode(in, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION, &target);
    if (target.empty()) return DecodeResult::Corrupt;
    if (target.data != dst.data) return DecodeResult::WrongSize;  // it had to reallocate
    if (!bgr) {
      // In place, and a plain loop rather than cvtColor: no OpenCV worker threads here.
      for (int y = 0; y < impl_->height; ++y) {
        std::uint8_t* d = dst.data + static_cast<std::size_t>(y) * dst.stride;
        for (int x = 0; x < impl_->width; ++x, d += 3) {
          const std::uint8_t b = d[0];
          d[0] = d[2];
          d[2] = b;
        }
      }
    }
  } catch (...) {
    return DecodeResult::Corrupt;
  }
  return DecodeResult::Ok;
}

#else

struct MjpegDecoder::Impl {};

MjpegDecoder::MjpegDecoder() = default;
MjpegDecoder::~MjpegDecoder() = default;

bool MjpegDecoder::available() noexcept {
  return false;
}

Status MjpegDecoder::open(int, int) {
  return Status::error(
      "MJPEG decoding is not built in: this build has no OpenCV (pkg-config opencv4); use YUYV");
}

DecodeResult MjpegDecoder::decode(const std::uint8_t*, std::size_t, MutablePlaneView,
                                  bool) noexcept {
  return DecodeResult::Unavailable;
}

#endif

}  // namespace ace::camera
