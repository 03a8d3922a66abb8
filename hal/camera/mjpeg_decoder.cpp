#include "hal/camera/mjpeg_decoder.hpp"

#if __has_include(<opencv2/imgcodecs.hpp>)
#define ACE_CAMERA_HAVE_OPENCV 1
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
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
  cv::Mat decoded;  // BGR, reused by imdecode while the size stays the same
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
  impl_->decoded.create(height, width, CV_8UC3);
  return Status::ok();
}

DecodeResult MjpegDecoder::decode(const std::uint8_t* jpeg, std::size_t bytes, MutablePlaneView dst,
                                  bool bgr) noexcept {
  if (impl_->width == 0 || jpeg == nullptr || bytes < 4) return DecodeResult::Corrupt;
  // Reject non-JPEG data before libjpeg sees it: SOI marker first.
  if (jpeg[0] != 0xFF || jpeg[1] != 0xD8) return DecodeResult::Corrupt;
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 3;
  if (dst.stride < static_cast<int>(row) ||
      static_cast<std::size_t>(dst.stride) * static_cast<std::size_t>(impl_->height - 1) + row >
          dst.bytes) {
    return DecodeResult::WrongSize;
  }
  try {
    const cv::Mat in(1, static_cast<int>(bytes), CV_8UC1, const_cast<std::uint8_t*>(jpeg));
    cv::Mat& out = impl_->decoded;
    cv::imdecode(in, cv::IMREAD_COLOR, &out);
    if (out.empty()) return DecodeResult::Corrupt;
    if (out.cols != impl_->width || out.rows != impl_->height || out.type() != CV_8UC3) {
      impl_->decoded.create(impl_->height, impl_->width, CV_8UC3);
      return DecodeResult::WrongSize;
    }
    cv::Mat target(impl_->height, impl_->width, CV_8UC3, dst.data,
                   static_cast<std::size_t>(dst.stride));
    if (bgr) {
      out.copyTo(target);
    } else {
      cv::cvtColor(out, target, cv::COLOR_BGR2RGB);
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
