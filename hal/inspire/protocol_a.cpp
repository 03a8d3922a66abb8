#include "hal/inspire/protocol_a.hpp"

#include <cstring>

namespace ace::inspire::proto_a {

namespace {
std::uint8_t checksum(const std::uint8_t* from, std::size_t n) noexcept {
  unsigned sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += from[i];
  return static_cast<std::uint8_t>(sum & 0xFF);
}

std::size_t encode(std::uint8_t h0, std::uint8_t h1, std::uint8_t id, std::uint8_t cmd,
                   std::uint16_t address, std::span<const std::uint8_t> data,
                   std::span<std::uint8_t> out) noexcept {
  if (data.size() > kMaxData) return 0;
  const std::size_t n = 2 + 2 + 3 + data.size() + 1;
  if (out.size() < n) return 0;
  out[0] = h0;
  out[1] = h1;
  out[2] = id;
  out[3] = static_cast<std::uint8_t>(3 + data.size());
  out[4] = cmd;
  out[5] = static_cast<std::uint8_t>(address & 0xFF);
  out[6] = static_cast<std::uint8_t>(address >> 8);
  if (!data.empty()) std::memcpy(&out[7], data.data(), data.size());
  out[n - 1] = checksum(&out[2], n - 3);
  return n;
}
}  // namespace

std::size_t encode_write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data,
                         std::span<std::uint8_t> out) noexcept {
  return encode(0xEB, 0x90, id, kWrite, address, data, out);
}

std::size_t encode_write_u16(std::uint8_t id, std::uint16_t address,
                             std::span<const std::uint16_t> values,
                             std::span<std::uint8_t> out) noexcept {
  std::uint8_t bytes[kMaxData];
  if (values.size() * 2 > kMaxData) return 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(values[i] & 0xFF);
    bytes[2 * i + 1] = static_cast<std::uint8_t>(values[i] >> 8);
  }
  return encode_write(id, address, std::span<const std::uint8_t>(bytes, values.size() * 2), out);
}

std::size_t encode_read(std::uint8_t id, std::uint16_t address, std::uint8_t bytes,
                        std::span<std::uint8_t> out) noexcept {
  const std::uint8_t data[1] = {bytes};
  return encode(0xEB, 0x90, id, kRead, address, data, out);
}

std::size_t encode_reply(std::uint8_t id, std::uint8_t cmd, std::uint16_t address,
                         std::span<const std::uint8_t> data, std::span<std::uint8_t> out) noexcept {
  return encode(0x90, 0xEB, id, cmd, address, data, out);
}

Parser::Result Parser::feed(std::span<const std::uint8_t> in, std::size_t& consumed,
                            Frame& out) noexcept {
  consumed = 0;
  while (consumed < in.size()) {
    const std::uint8_t b = in[consumed++];
    const std::uint8_t first = reply_ ? 0x90 : 0xEB;
    const std::uint8_t second = reply_ ? 0xEB : 0x90;
    if (state_ == 0) {
      if (b == first) state_ = 1;
      continue;
    }
    if (state_ == 1) {
      if (b == second) {
        state_ = 2;
        have_ = 0;
      } else if (b != first) {
        state_ = 0;
      }
      continue;
    }
    buf_[have_++] = b;  // id, len, cmd, addr, data…, checksum
    if (have_ == 2 && (buf_[1] < 3 || buf_[1] > 3 + kMaxData)) {
      state_ = 0;
      return Result::BadLength;
    }
    if (have_ >= 2 && have_ == static_cast<std::size_t>(buf_[1]) + 3) {
      state_ = 0;
      const std::size_t body = have_ - 1;  // id .. last data byte
      if (checksum(buf_, body) != buf_[have_ - 1]) {
        ++bad_checksums_;
        return Result::BadChecksum;
      }
      out.reply = reply_;
      out.id = buf_[0];
      out.cmd = buf_[2];
      out.address = static_cast<std::uint16_t>(buf_[3] | (buf_[4] << 8));
      out.data_len = static_cast<std::uint8_t>(buf_[1] - 3);
      std::memcpy(out.data, &buf_[5], out.data_len);
      return Result::Frame;
    }
  }
  return Result::NeedMore;
}

}  // namespace ace::inspire::proto_a
