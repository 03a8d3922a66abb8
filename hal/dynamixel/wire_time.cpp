#include "hal/dynamixel/wire_time.hpp"

namespace ace::dxl {
namespace {

constexpr std::int64_t kBitsPerByte = 10;  // start + 8 data + stop

std::int64_t bytes_ns(std::uint32_t baud, std::size_t bytes) {
  return static_cast<std::int64_t>(bytes) * kBitsPerByte * 1'000'000'000 / baud;
}

// Stuffing adds at most one byte per three bytes of the stuffed region (instruction through the
// last parameter), since each FF FF FD occupies three bytes of its own.
std::size_t stuffing_allowance(std::size_t region) {
  return region / 3;
}

}  // namespace

std::int64_t byte_time_ns(std::uint32_t baud) {
  return bytes_ns(baud, 1);
}

std::size_t status_packet_size(std::size_t data_length) {
  return 11 + data_length;
}

std::size_t fast_sync_reply_size(std::size_t servos, std::size_t data_length) {
  return 8 + servos * (data_length + 4);
}

WireTime sync_read_wire_time(std::uint32_t baud, std::size_t request_bytes, std::size_t servos,
                             std::size_t data_length, std::uint8_t return_delay_register) {
  const std::size_t reply = status_packet_size(data_length);
  const std::size_t region = 2 + data_length;  // 0x55, error, data
  const std::int64_t delays = static_cast<std::int64_t>(servos) * return_delay_register * 2000;
  WireTime t;
  t.nominal_ns = bytes_ns(baud, request_bytes + servos * reply) + delays;
  t.bound_ns =
      bytes_ns(baud, request_bytes + servos * (reply + stuffing_allowance(region))) + delays;
  return t;
}

WireTime fast_sync_read_wire_time(std::uint32_t baud, std::size_t request_bytes, std::size_t servos,
                                  std::size_t data_length, std::uint8_t return_delay_register) {
  const std::size_t reply = fast_sync_reply_size(servos, data_length);
  const std::size_t region = reply - 7 - 2;  // everything after the prefix except the final CRC
  // The servos answer back to back; count one delay per servo as the conservative case.
  const std::int64_t delays = static_cast<std::int64_t>(servos) * return_delay_register * 2000;
  WireTime t;
  t.nominal_ns = bytes_ns(baud, request_bytes + reply) + delays;
  t.bound_ns = bytes_ns(baud, request_bytes + reply + stuffing_allowance(region)) + delays;
  return t;
}

}  // namespace ace::dxl
