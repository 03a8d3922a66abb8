#pragma once
// Modbus RTU framing for the Inspire hand's "protocol B" over RS485: read holding registers
// (0x03), write single register (0x06), write multiple registers (0x10), exceptions
// (function | 0x80). Words are big-endian on the wire; the CRC is CRC-16/MODBUS (reflected
// polynomial 0xA001, initial 0xFFFF), sent low byte first.

#include <cstddef>
#include <cstdint>
#include <span>

namespace ace::inspire::modbus {

inline constexpr std::uint8_t kReadHolding = 0x03;
inline constexpr std::uint8_t kWriteSingle = 0x06;
inline constexpr std::uint8_t kWriteMultiple = 0x10;
inline constexpr std::size_t kMaxRegisters = 32;
inline constexpr std::size_t kMaxFrame = 9 + 2 * kMaxRegisters;

std::uint16_t crc16(std::span<const std::uint8_t> bytes) noexcept;

// Requests (host to hand). Each returns the frame length, or 0 when it does not fit.
std::size_t encode_read(std::uint8_t slave, std::uint16_t address, std::uint16_t count,
                        std::span<std::uint8_t> out) noexcept;
std::size_t encode_write_single(std::uint8_t slave, std::uint16_t address, std::uint16_t value,
                                std::span<std::uint8_t> out) noexcept;
std::size_t encode_write_multiple(std::uint8_t slave, std::uint16_t address,
                                  std::span<const std::uint16_t> values,
                                  std::span<std::uint8_t> out) noexcept;

// A decoded request or response. RTU has no length field, so the decoder must be told which
// direction it is reading: a request's and a response's layouts differ for the same function.
struct Pdu {
  std::uint8_t slave = 0;
  std::uint8_t function = 0;   // with 0x80 set for an exception response
  std::uint8_t exception = 0;  // exception code when function & 0x80
  std::uint16_t address = 0;   // requests, and write echoes
  std::uint16_t count = 0;     // registers
  std::uint16_t values[kMaxRegisters] = {};
};

enum class Decode : std::uint8_t { Ok, NeedMore, BadCrc, Malformed };

// How many bytes the frame starting at `in` has, once enough of it is there to tell
// (0 = need more bytes, SIZE_MAX = not a frame this decoder understands).
std::size_t request_length(std::span<const std::uint8_t> in) noexcept;
std::size_t response_length(std::span<const std::uint8_t> in) noexcept;

Decode decode_request(std::span<const std::uint8_t> in, Pdu& out) noexcept;
Decode decode_response(std::span<const std::uint8_t> in, Pdu& out) noexcept;

// Responses (hand to host), for the mock.
std::size_t encode_read_response(std::uint8_t slave, std::span<const std::uint16_t> values,
                                 std::span<std::uint8_t> out) noexcept;
std::size_t encode_write_response(std::uint8_t slave, std::uint8_t function, std::uint16_t address,
                                  std::uint16_t count_or_value,
                                  std::span<std::uint8_t> out) noexcept;
std::size_t encode_exception(std::uint8_t slave, std::uint8_t function, std::uint8_t code,
                             std::span<std::uint8_t> out) noexcept;

}  // namespace ace::inspire::modbus
