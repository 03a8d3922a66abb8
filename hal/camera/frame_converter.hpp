#pragma once
// Turns captured frames (YUYV or MJPEG) into the packed RGB/BGR the hand models take, into one
// buffer allocated at configure(). YUYV conversion is allocation-free; MJPEG decoding goes
// through MjpegDecoder (libjpeg inside OpenCV) and belongs on the vision thread.

#include <cstdint>
#include <vector>

#include "firmware_like/status.hpp"
#include "hal/camera/frame.hpp"
#include "hal/camera/mjpeg_decoder.hpp"

namespace ace::camera {

enum class ConvertResult : std::uint8_t { Ok, WrongInput, Corrupt, Unavailable };

const char* to_string(ConvertResult result) noexcept;

class FrameConverter {
 public:
  // input: Yuyv, Mjpeg, Rgb24 or Bgr24; output: Rgb24 or Bgr24.
  Status configure(int width, int height, PixelFormat input, PixelFormat output);
  // The output frame keeps the input's timestamp, sequence and drop counts; its data points
  // into this converter's buffer until the next convert().
  ConvertResult convert(const Frame& in, Frame& out) noexcept;

 private:
  int width_ = 0;
  int height_ = 0;
  PixelFormat input_ = PixelFormat::Unknown;
  PixelFormat output_ = PixelFormat::Unknown;
  std::vector<std::uint8_t> buffer_;
  MjpegDecoder mjpeg_;
};

}  // namespace ace::camera
