#include "pipeline/recorder/jpeg_header.hpp"

namespace ace::recorder {

namespace {

unsigned be16(const std::uint8_t* p) noexcept {
  return (static_cast<unsigned>(p[0]) << 8) | p[1];
}

// SOF0..SOF15, except DHT (C4), JPG (C8) and DAC (CC), which share the range.
bool start_of_frame(std::uint8_t marker) noexcept {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

}  // namespace

bool jpeg_frame_size(const std::uint8_t* data, std::size_t size, int& width, int& height) noexcept {
  if (data == nullptr || size < 4 || data[0] != 0xFF || data[1] != 0xD8) return false;
  std::size_t pos = 2;
  while (pos + 4 <= size) {
    if (data[pos] != 0xFF) return false;
    const std::uint8_t marker = data[pos + 1];
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) return false;  // scan or end before any frame header
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length field
      pos += 2;
      continue;
    }
    const std::size_t length = be16(data + pos + 2);
    if (length < 2 || pos + 2 + length > size) return false;
    if (start_of_frame(marker)) {
      if (length < 7) return false;
      height = static_cast<int>(be16(data + pos + 5));
      width = static_cast<int>(be16(data + pos + 7));
      return width > 0 && height > 0;
    }
    pos += 2 + length;
  }
  return false;
}

}  // namespace ace::recorder
