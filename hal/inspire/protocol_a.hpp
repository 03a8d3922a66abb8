#pragma once
// Inspire's own serial framing ("protocol A"):
//   request  EB 90 | id | len | cmd | addr_lo | addr_hi | data… | checksum
//   reply    90 EB | id | len | cmd | addr_lo | addr_hi | data… | checksum
// len counts cmd, the two address bytes and the data; the checksum is the low byte of the sum
// of every byte from id through the last data byte. cmd 0x12 writes registers (data = the
// bytes, 16-bit values little-endian), 0x11 reads (data = one byte: how many bytes to read).

#include <cstddef>
#include <cstdint>
#include <span>

namespace ace::inspire::proto_a {

inline constexpr std::uint8_t kWrite = 0x12;
inline constexpr std::uint8_t kRead = 0x11;
inline constexpr std::size_t kMaxData = 64;
inline constexpr std::size_t kMaxFrame = 2 + 2 + 3 + kMaxData + 1;

// Encoders return the frame length, or 0 when it does not fit `out` or the data is too long.
std::size_t encode_write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data,
                         std::span<std::uint8_t> out) noexcept;
std::size_t encode_write_u16(std::uint8_t id, std::uint16_t address,
                             std::span<const std::uint16_t> values,
                             std::span<std::uint8_t> out) noexcept;
std::size_t encode_read(std::uint8_t id, std::uint16_t address, std::uint8_t bytes,
                        std::span<std::uint8_t> out) noexcept;

struct Frame {
  bool reply = false;  // 90 EB (from the hand) rather than EB 90 (to the hand)
  std::uint8_t id = 0;
  std::uint8_t cmd = 0;
  std::uint16_t address = 0;
  std::uint8_t data_len = 0;
  std::uint8_t data[kMaxData] = {};
};

// Replies to a write echo the command with no data on most firmware, or one status byte;
// replies to a read carry the bytes read.
std::size_t encode_reply(std::uint8_t id, std::uint8_t cmd, std::uint16_t address,
                         std::span<const std::uint8_t> data, std::span<std::uint8_t> out) noexcept;

// Streaming parser for one direction (a host reads replies, a hand reads requests): the two
// headers are each other's reverse, so a parser accepting both would lock onto "EB 90" inside
// "…EB 90 EB…". Feed bytes as they arrive; it resynchronises on the next header after garbage
// or a bad checksum, and never reads past what it was given.
class Parser {
 public:
  explicit Parser(bool replies) : reply_(replies) {}
  enum class Result : std::uint8_t { NeedMore, Frame, BadChecksum, BadLength };
  // Consumes bytes from `in` until a frame completes or the input ends; `consumed` says how
  // many. Call again with the rest after a Frame/Bad* result.
  Result feed(std::span<const std::uint8_t> in, std::size_t& consumed, Frame& out) noexcept;
  void reset() noexcept { state_ = 0; }
  std::uint64_t bad_checksums() const noexcept { return bad_checksums_; }

 private:
  std::uint8_t buf_[kMaxFrame] = {};
  std::size_t have_ = 0;
  int state_ = 0;  // 0: hunting the first header byte, 1: second, 2: body
  bool reply_;
  std::uint64_t bad_checksums_ = 0;
};

}  // namespace ace::inspire::proto_a
