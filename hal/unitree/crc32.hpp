#pragma once
// Unitree's CRC-32: polynomial 0x04C11DB7, initial 0xFFFFFFFF, no reflection, no final XOR,
// over 32-bit words MSB first. On the wire the words are little-endian, so this equals
// CRC-32/MPEG-2 over each 4-byte group's bytes reversed.

#include <cstddef>
#include <cstdint>
#include <span>

namespace ace::unitree {

std::uint32_t crc32_words(std::span<const std::uint32_t> words) noexcept;
// The CRC of the first `words` little-endian words of `bytes` (bytes.size() >= 4 * words).
std::uint32_t crc32_le_words(std::span<const std::uint8_t> bytes, std::size_t words) noexcept;
// CRC-32/MPEG-2 over a byte string (the same register, fed bytewise): for checking the core.
std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept;

}  // namespace ace::unitree
