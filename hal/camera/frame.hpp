#pragma once
// One captured frame as handed out by a camera source: a view into a buffer the source
// allocated at configure time. The view stays valid until the same source hands out its next
// frame, or stop().

#include <cstddef>
#include <cstdint>

#include "firmware_like/clock.hpp"

namespace ace::camera {

enum class PixelFormat : std::uint8_t {
  Unknown,
  Yuyv,   // packed 4:2:2, Y0 U Y1 V, 2 bytes per pixel
  Mjpeg,  // one JPEG image per frame, variable size (bytes)
  Rgb24,  // 3 bytes per pixel, R G B
  Bgr24,  // 3 bytes per pixel, B G R (OpenCV's order)
};

const char* to_string(PixelFormat format) noexcept;

// Four ASCII bytes packed little-endian, as the kernel's v4l2_fourcc().
constexpr std::uint32_t fourcc(char a, char b, char c, char d) noexcept {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24;
}
constexpr std::uint32_t kFourccYuyv = fourcc('Y', 'U', 'Y', 'V');
constexpr std::uint32_t kFourccMjpeg = fourcc('M', 'J', 'P', 'G');

PixelFormat format_from_fourcc(std::uint32_t code) noexcept;
std::uint32_t fourcc_of(PixelFormat format) noexcept;

// Where the timestamp came from: the driver's CLOCK_MONOTONIC stamp, or (when the driver
// stamps with another clock) CLOCK_MONOTONIC read at dequeue.
enum class TimestampSource : std::uint8_t { Driver, Dequeue };

struct Frame {
  PixelFormat format = PixelFormat::Unknown;
  int width = 0;
  int height = 0;
  int stride = 0;         // bytes per row (0 for compressed formats)
  std::size_t bytes = 0;  // valid bytes at data (bytesused for MJPEG)
  const std::uint8_t* data = nullptr;
  Nanos timestamp = 0;  // CLOCK_MONOTONIC, ns
  TimestampSource timestamp_source = TimestampSource::Driver;
  std::uint32_t sequence = 0;       // source's frame counter
  std::uint32_t dropped = 0;        // frames lost just before this one (sequence gap)
  std::uint64_t dropped_total = 0;  // frames lost since start()
  bool corrupt = false;             // the driver flagged the data (V4L2_BUF_FLAG_ERROR)
};

}  // namespace ace::camera
