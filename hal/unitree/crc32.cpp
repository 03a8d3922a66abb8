#include "hal/unitree/crc32.hpp"

namespace ace::unitree {

namespace {
constexpr std::uint32_t kPoly = 0x04C11DB7;

std::uint32_t feed_word(std::uint32_t crc, std::uint32_t word) noexcept {
  for (int bit = 31; bit >= 0; --bit) {
    const bool top = (crc & 0x80000000u) != 0;
    const bool in = ((word >> bit) & 1u) != 0;
    crc <<= 1;
    if (top != in) crc ^= kPoly;
  }
  return crc;
}
}  // namespace

std::uint32_t crc32_words(std::span<const std::uint32_t> words) noexcept {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint32_t w : words) crc = feed_word(crc, w);
  return crc;
}

std::uint32_t crc32_le_words(std::span<const std::uint8_t> bytes, std::size_t words) noexcept {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < words && 4 * i + 3 < bytes.size(); ++i) {
    const std::uint32_t w = std::uint32_t{bytes[4 * i]} | (std::uint32_t{bytes[4 * i + 1]} << 8) |
                            (std::uint32_t{bytes[4 * i + 2]} << 16) |
                            (std::uint32_t{bytes[4 * i + 3]} << 24);
    crc = feed_word(crc, w);
  }
  return crc;
}

std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) {
    crc ^= std::uint32_t{b} << 24;
    for (int i = 0; i < 8; ++i) crc = (crc & 0x80000000u) ? (crc << 1) ^ kPoly : crc << 1;
  }
  return crc;
}

}  // namespace ace::unitree
