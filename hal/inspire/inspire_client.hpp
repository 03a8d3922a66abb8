#pragma once
// Host side of an Inspire hand on a serial line (RS485 adapter), in either framing. A
// non-blocking transaction machine: each step() finishes the transaction in flight from the
// bytes already received (or times it out) and starts the next one, alternating "write the
// angle targets" and "read measured angles and forces", with a read of the ERROR register after
// every kErrorReadEvery reads. Nothing blocks and nothing allocates, so it can sit in any loop;
// at 100 Hz the hand's angles refresh at 40 Hz and its error bits at 10 Hz.

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/inspire/hand_sim.hpp"
#include "hal/serial/serial_port.hpp"

namespace ace::inspire {

struct ClientConfig {
  std::uint8_t id = 1;
  Framing framing = Framing::ProtocolA;
  Nanos reply_timeout = 20 * kNanosPerMilli;
  Nanos stale_after = 200 * kNanosPerMilli;
};

struct HandMeasurement {
  std::array<std::uint16_t, kActuators> angle{};  // 0..1000, 1000 = open
  std::array<std::uint16_t, kActuators> force{};
  Nanos stamp = 0;  // 0 until the first read completes
  std::uint64_t updates = 0;
  // The hand's ERROR register (fault bits per actuator), refreshed every kErrorReadEvery reads.
  std::array<std::uint8_t, kActuators> error{};
  std::uint64_t error_reads = 0;
};

// One ERROR read after this many angle/force reads (at a 100 Hz loop: 10 Hz).
inline constexpr int kErrorReadEvery = 4;

struct ClientCounters {
  std::uint64_t transactions = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t bad_replies = 0;  // checksum/CRC errors, wrong command, exceptions, bad length
  std::uint64_t port_lost = 0;
};

class InspireClient {
 public:
  Status configure(serial::SerialPort& port, const ClientConfig& config);
  // Angles 0..1000 per actuator (clamped); sent by the next write transaction.
  void set_targets(const std::array<std::uint16_t, kActuators>& angles) noexcept;
  // The next transaction writes CLEAR_ERROR (1004) = 1; the ERROR read follows the next read.
  void request_clear_errors() noexcept { clear_requested_ = true; }
  void step(Nanos now) noexcept;

  const HandMeasurement& measurement() const noexcept { return meas_; }
  bool stale(Nanos now) const noexcept;
  const ClientCounters& counters() const noexcept { return counters_; }

 private:
  enum class Pending : std::uint8_t { None, Write, Read, ReadErrors, ClearErrors };
  void start(Nanos now) noexcept;
  void finish_read(Pending which, const std::uint8_t* data, std::size_t len, Nanos now) noexcept;
  bool poll_reply(Nanos now) noexcept;  // true when the pending transaction completed

  serial::SerialPort* port_ = nullptr;
  ClientConfig config_;
  std::array<std::uint16_t, kActuators> targets_{};
  HandMeasurement meas_;
  ClientCounters counters_;
  Pending pending_ = Pending::None;
  Pending last_ = Pending::Read;
  int reads_since_errors_ = 0;
  bool clear_requested_ = false;
  Nanos sent_at_ = 0;
  proto_a::Parser parser_{true};
  std::array<std::uint8_t, modbus::kMaxFrame> rx_{};
  std::size_t rx_have_ = 0;
};

}  // namespace ace::inspire
