#pragma once
// Every message between stages carries when its data was captured and a per-producer sequence
// number, so that latency can be traced end to end and gaps can be seen.

#include <cstdint>
#include <type_traits>

#include "firmware_like/clock.hpp"

namespace ace {

struct MessageHeader {
  Nanos stamp_ns = 0;     // CLOCK_MONOTONIC time the underlying data was captured
  std::uint64_t seq = 0;  // increments by one per message from the same producer
};

template <class Payload>
struct Stamped {
  static_assert(std::is_trivially_copyable_v<Payload>, "messages are copied bytewise");
  MessageHeader header;
  Payload payload;
};

// Hands out consecutive sequence numbers for one producer.
class SequenceCounter {
 public:
  MessageHeader next(Nanos stamp_ns) noexcept { return MessageHeader{stamp_ns, ++last_}; }
  std::uint64_t last() const noexcept { return last_; }

 private:
  std::uint64_t last_ = 0;
};

}  // namespace ace
