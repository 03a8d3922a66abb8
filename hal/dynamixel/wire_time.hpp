#pragma once
// Time a bus transaction occupies the wire: 10 bits per byte (8N1), plus each replying servo's
// Return Delay Time. The bound adds the worst case of byte stuffing to the replies.

#include <cstddef>
#include <cstdint>

namespace ace::dxl {

struct WireTime {
  std::int64_t nominal_ns = 0;  // packets as sized without stuffing
  std::int64_t bound_ns = 0;    // with every stuffable run stuffed
};

std::int64_t byte_time_ns(std::uint32_t baud);

// Reply bytes of one status packet carrying `data_length` bytes (11 + data_length).
std::size_t status_packet_size(std::size_t data_length);
// Reply bytes of a FAST SYNC READ for `servos` servos of `data_length` bytes each.
std::size_t fast_sync_reply_size(std::size_t servos, std::size_t data_length);

// One read cycle: the request (its exact, already built length), then either one combined FAST
// SYNC READ reply or one SYNC READ reply per servo; `return_delay_register` is the servos'
// Return Delay Time register (2 us units; each replying servo waits that long before answering).
WireTime sync_read_wire_time(std::uint32_t baud, std::size_t request_bytes, std::size_t servos,
                             std::size_t data_length, std::uint8_t return_delay_register);
WireTime fast_sync_read_wire_time(std::uint32_t baud, std::size_t request_bytes, std::size_t servos,
                                  std::size_t data_length, std::uint8_t return_delay_register);

}  // namespace ace::dxl
