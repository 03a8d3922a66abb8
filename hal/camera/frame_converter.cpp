#include "hal/camera/frame_converter.hpp"

#include <string>

#include "hal/camera/yuyv_to_rgb.hpp"

namespace ace::camera {

const char* to_string(ConvertResult result) noexcept {
  switch (result) {
    case ConvertResult::Ok:
      return "ok";
    case ConvertResult::WrongInput:
      return "frame does not match the configured format or size";
    case ConvertResult::Corrupt:
      return "corrupt frame data";
    case ConvertResult::Unavailable:
      return "conversion not built in";
  }
  return "?";
}

Status FrameConverter::configure(int width, int height, PixelFormat input, PixelFormat output) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    return Status::error("frame converter: size " + std::to_string(width) + "x" +
                         std::to_string(height) + " out of range");
  }
  if (output != PixelFormat::Rgb24 && output != PixelFormat::Bgr24) {
    return Status::error("frame converter: output must be RGB24 or BGR24");
  }
  if (input == PixelFormat::Yuyv && (width & 1) != 0) {
    return Status::error("frame converter: YUYV needs an even width");
  }
  if (input == PixelFormat::Mjpeg) {
    Status s = mjpeg_.open(width, height);
    if (!s) return s;
  } else if (input == PixelFormat::Unknown) {
    return Status::error("frame converter: unknown input format");
  }
  width_ = width;
  height_ = height;
  input_ = input;
  output_ = output;
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0);
  return Status::ok();
}

ConvertResult FrameConverter::convert(const Frame& in, Frame& out) noexcept {
  if (buffer_.empty() || in.format != input_ || in.width != width_ || in.height != height_ ||
      in.data == nullptr) {
    return ConvertResult::WrongInput;
  }
  const int dst_stride = width_ * 3;
  const MutablePlaneView dst{buffer_.data(), buffer_.size(), dst_stride};
  const bool bgr = output_ == PixelFormat::Bgr24;
  switch (input_) {
    case PixelFormat::Yuyv:
      if (!yuyv_to_rgb24(PlaneView{in.data, in.bytes, in.stride}, width_, height_, dst, bgr)) {
        return ConvertResult::WrongInput;
      }
      break;
    case PixelFormat::Mjpeg:
      switch (mjpeg_.decode(in.data, in.bytes, dst, bgr)) {
        case DecodeResult::Ok:
          break;
        case DecodeResult::Corrupt:
          return ConvertResult::Corrupt;
        case DecodeResult::WrongSize:
          return ConvertResult::WrongInput;
        case DecodeResult::Unavailable:
          return ConvertResult::Unavailable;
      }
      break;
    case PixelFormat::Rgb24:
    case PixelFormat::Bgr24: {
      const std::size_t row = static_cast<std::size_t>(dst_stride);
      if (in.stride < dst_stride ||
          static_cast<std::size_t>(in.stride) * static_cast<std::size_t>(height_ - 1) + row >
              in.bytes) {
        return ConvertResult::WrongInput;
      }
      const bool swap = input_ != output_;
      for (int y = 0; y < height_; ++y) {
        const std::uint8_t* s = in.data + static_cast<std::size_t>(y) * in.stride;
        std::uint8_t* d = buffer_.data() + static_cast<std::size_t>(y) * row;
        for (int x = 0; x < width_; ++x, s += 3, d += 3) {
          d[0] = swap ? s[2] : s[0];
          d[1] = s[1];
          d[2] = swap ? s[0] : s[2];
        }
      }
      break;
    }
    case PixelFormat::Unknown:
      return ConvertResult::WrongInput;
  }
  out = in;
  out.format = output_;
  out.stride = dst_stride;
  out.bytes = buffer_.size();
  out.data = buffer_.data();
  return ConvertResult::Ok;
}

}  // namespace ace::camera
