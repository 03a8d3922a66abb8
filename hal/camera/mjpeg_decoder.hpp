#pragma once
// MJPEG frame decoding (OpenCV imgcodecs, i.e. libjpeg-turbo, which supplies the standard
// Huffman tables that UVC cameras leave out). Decoding is not allocation-free inside libjpeg,
// so it belongs on the vision thread, never on the control loop. Without OpenCV in the build
// (ARM64 cross builds) open() fails with a message and decode() reports Unavailable.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "firmware_like/status.hpp"
#include "hal/camera/jpeg_header.hpp"
#include "hal/camera/yuyv_to_rgb.hpp"

namespace ace::camera {

enum class DecodeResult : std::uint8_t { Ok, Corrupt, WrongSize, Unavailable };

const char* to_string(DecodeResult result) noexcept;

class MjpegDecoder {
 public:
  MjpegDecoder();
  ~MjpegDecoder();
  MjpegDecoder(const MjpegDecoder&) = delete;
  MjpegDecoder& operator=(const MjpegDecoder&) = delete;

  static bool available() noexcept;
  // Prepares an output of width x height, 3 bytes per pixel.
  Status open(int width, int height);
  // Decodes one JPEG image; its size must be the opened one. The markers are checked first
  // (parse_jpeg_header), so a truncated, foreign or wrongly sized frame never reaches libjpeg.
  DecodeResult decode(const std::uint8_t* jpeg, std::size_t bytes, MutablePlaneView dst,
                      bool bgr) noexcept;
  // What the marker check of the last decode() found.
  JpegCheck last_check() const noexcept { return last_check_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  JpegCheck last_check_ = JpegCheck::Ok;
};

}  // namespace ace::camera
