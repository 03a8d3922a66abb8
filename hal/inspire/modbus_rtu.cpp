#include "hal/inspire/modbus_rtu.hpp"

#include <cstdint>

namespace ace::inspire::modbus {

namespace {
void put16(std::span<std::uint8_t> out, std::size_t at, std::uint16_t v) noexcept {
  out[at] = static_cast<std::uint8_t>(v >> 8);
  out[at + 1] = static_cast<std::uint8_t>(v & 0xFF);
}
std::uint16_t get16(std::span<const std::uint8_t> in, std::size_t at) noexcept {
  return static_cast<std::uint16_t>((in[at] << 8) | in[at + 1]);
}
// Appends the CRC (low byte first) after n bytes; returns the total length.
std::size_t seal(std::span<std::uint8_t> out, std::size_t n) noexcept {
  const std::uint16_t crc = crc16(out.first(n));
  out[n] = static_cast<std::uint8_t>(crc & 0xFF);
  out[n + 1] = static_cast<std::uint8_t>(crc >> 8);
  return n + 2;
}
bool crc_ok(std::span<const std::uint8_t> frame) noexcept {
  const std::size_t n = frame.size() - 2;
  const std::uint16_t got = static_cast<std::uint16_t>(frame[n] | (frame[n + 1] << 8));
  return crc16(frame.first(n)) == got;
}
}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) noexcept {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i)
      crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001)
                      : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

std::size_t encode_read(std::uint8_t slave, std::uint16_t address, std::uint16_t count,
                        std::span<std::uint8_t> out) noexcept {
  if (out.size() < 8 || count == 0 || count > kMaxRegisters) return 0;
  out[0] = slave;
  out[1] = kReadHolding;
  put16(out, 2, address);
  put16(out, 4, count);
  return seal(out, 6);
}

std::size_t encode_write_single(std::uint8_t slave, std::uint16_t address, std::uint16_t value,
                                std::span<std::uint8_t> out) noexcept {
  if (out.size() < 8) return 0;
  out[0] = slave;
  out[1] = kWriteSingle;
  put16(out, 2, address);
  put16(out, 4, value);
  return seal(out, 6);
}

std::size_t encode_write_multiple(std::uint8_t slave, std::uint16_t address,
                                  std::span<const std::uint16_t> values,
                                  std::span<std::uint8_t> out) noexcept {
  const std::size_t n = 7 + 2 * values.size();
  if (values.empty() || values.size() > kMaxRegisters || out.size() < n + 2) return 0;
  out[0] = slave;
  out[1] = kWriteMultiple;
  put16(out, 2, address);
  put16(out, 4, static_cast<std::uint16_t>(values.size()));
  out[6] = static_cast<std::uint8_t>(2 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) put16(out, 7 + 2 * i, values[i]);
  return seal(out, n);
}

std::size_t request_length(std::span<const std::uint8_t> in) noexcept {
  if (in.size() < 2) return 0;
  switch (in[1]) {
    case kReadHolding:
    case kWriteSingle:
      return 8;
    case kWriteMultiple:
      if (in.size() < 7) return 0;
      if (in[6] == 0 || in[6] > 2 * kMaxRegisters || (in[6] & 1)) return SIZE_MAX;
      return 9 + in[6];
    default:
      return SIZE_MAX;
  }
}

std::size_t response_length(std::span<const std::uint8_t> in) noexcept {
  if (in.size() < 2) return 0;
  if (in[1] & 0x80) return 5;
  switch (in[1]) {
    case kReadHolding:
      if (in.size() < 3) return 0;
      if (in[2] == 0 || in[2] > 2 * kMaxRegisters || (in[2] & 1)) return SIZE_MAX;
      return 5 + in[2];
    case kWriteSingle:
    case kWriteMultiple:
      return 8;
    default:
      return SIZE_MAX;
  }
}

Decode decode_request(std::span<const std::uint8_t> in, Pdu& out) noexcept {
  const std::size_t n = request_length(in);
  if (n == SIZE_MAX) return Decode::Malformed;
  if (n == 0 || in.size() < n) return Decode::NeedMore;
  const auto frame = in.first(n);
  if (!crc_ok(frame)) return Decode::BadCrc;
  out = Pdu{};
  out.slave = frame[0];
  out.function = frame[1];
  out.address = get16(frame, 2);
  if (out.function == kReadHolding) {
    out.count = get16(frame, 4);
    if (out.count == 0 || out.count > kMaxRegisters) return Decode::Malformed;
  } else if (out.function == kWriteSingle) {
    out.count = 1;
    out.values[0] = get16(frame, 4);
  } else {
    out.count = get16(frame, 4);
    if (out.count * 2u != frame[6]) return Decode::Malformed;
    for (std::size_t i = 0; i < out.count; ++i) out.values[i] = get16(frame, 7 + 2 * i);
  }
  return Decode::Ok;
}

Decode decode_response(std::span<const std::uint8_t> in, Pdu& out) noexcept {
  const std::size_t n = response_length(in);
  if (n == SIZE_MAX) return Decode::Malformed;
  if (n == 0 || in.size() < n) return Decode::NeedMore;
  const auto frame = in.first(n);
  if (!crc_ok(frame)) return Decode::BadCrc;
  out = Pdu{};
  out.slave = frame[0];
  out.function = frame[1];
  if (out.function & 0x80) {
    out.exception = frame[2];
  } else if (out.function == kReadHolding) {
    out.count = static_cast<std::uint16_t>(frame[2] / 2);
    for (std::size_t i = 0; i < out.count; ++i) out.values[i] = get16(frame, 3 + 2 * i);
  } else {
    out.address = get16(frame, 2);
    out.count = get16(frame, 4);  // for 0x06 this is the value written
  }
  return Decode::Ok;
}

std::size_t encode_read_response(std::uint8_t slave, std::span<const std::uint16_t> values,
                                 std::span<std::uint8_t> out) noexcept {
  const std::size_t n = 3 + 2 * values.size();
  if (values.empty() || values.size() > kMaxRegisters || out.size() < n + 2) return 0;
  out[0] = slave;
  out[1] = kReadHolding;
  out[2] = static_cast<std::uint8_t>(2 * values.size());
  for (std::size_t i = 0; i < values.size(); ++i) put16(out, 3 + 2 * i, values[i]);
  return seal(out, n);
}

std::size_t encode_write_response(std::uint8_t slave, std::uint8_t function, std::uint16_t address,
                                  std::uint16_t count_or_value,
                                  std::span<std::uint8_t> out) noexcept {
  if (out.size() < 8) return 0;
  out[0] = slave;
  out[1] = function;
  put16(out, 2, address);
  put16(out, 4, count_or_value);
  return seal(out, 6);
}

std::size_t encode_exception(std::uint8_t slave, std::uint8_t function, std::uint8_t code,
                             std::span<std::uint8_t> out) noexcept {
  if (out.size() < 5) return 0;
  out[0] = slave;
  out[1] = static_cast<std::uint8_t>(function | 0x80);
  out[2] = code;
  return seal(out, 3);
}

}  // namespace ace::inspire::modbus
