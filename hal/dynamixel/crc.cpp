#include "hal/dynamixel/crc.hpp"

#include <array>

namespace ace::dxl {
namespace {

// The e-manual prints this table; generating it at compile time from the polynomial is the same
// table without 256 hand-copied constants.
constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    std::uint16_t value = static_cast<std::uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit) {
      value = (value & 0x8000) ? static_cast<std::uint16_t>((value << 1) ^ 0x8005)
                               : static_cast<std::uint16_t>(value << 1);
    }
    table[i] = value;
  }
  return table;
}

constexpr auto kTable = make_table();
static_assert(kTable[1] == 0x8005 && kTable[2] == 0x800F && kTable[3] == 0x000A);

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) noexcept {
  for (std::uint8_t b : bytes) {
    const unsigned index = ((crc >> 8) ^ b) & 0xFF;
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[index]);
  }
  return crc;
}

}  // namespace ace::dxl
