#include "hal/unitree/crc32.hpp"

#include <array>

namespace ace::unitree {

namespace {
constexpr std::uint32_t kPoly = 0x04C11DB7;

// Unitree feeds each 32-bit word most significant bit first: the same as CRC-32/MPEG-2 over the
// word's bytes in big-endian order, so a byte table does it in four steps instead of 32 (the
// messages are 200 to 300 words, sealed and checked at 500 Hz to 1 kHz).
constexpr std::array<std::uint32_t, 256> make_table() noexcept {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t crc = b << 24;
    for (int i = 0; i < 8; ++i) crc = (crc & 0x80000000u) ? (crc << 1) ^ kPoly : crc << 1;
    t[b] = crc;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kTable = make_table();

std::uint32_t feed_byte(std::uint32_t crc, std::uint32_t byte) noexcept {
  return (crc << 8) ^ kTable[((crc >> 24) ^ byte) & 0xFFu];
}

std::uint32_t feed_word(std::uint32_t crc, std::uint32_t word) noexcept {
  crc = feed_byte(crc, word >> 24);
  crc = feed_byte(crc, word >> 16);
  crc = feed_byte(crc, word >> 8);
  return feed_byte(crc, word);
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
