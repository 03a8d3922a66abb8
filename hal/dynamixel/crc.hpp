#pragma once
// CRC-16 of Protocol 2.0: polynomial 0x8005, initial value 0, no reflection, no final XOR
// (the table-driven algorithm of the ROBOTIS e-manual).

#include <cstdint>
#include <span>

namespace ace::dxl {

// Continues `crc` over `bytes`; start with 0 for a whole packet.
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0) noexcept;

}  // namespace ace::dxl
