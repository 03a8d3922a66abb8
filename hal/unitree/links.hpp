#pragma once
// Host-side links to the Unitree B1 (high-level sport mode) and to the Z1 arm's controller:
// each sends one command datagram per cycle and keeps the newest valid state it has received,
// with its arrival time, so the caller can tell a live link from a stale one. Non-blocking,
// allocation-free per cycle.

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/net/udp_socket.hpp"
#include "hal/unitree/b1_high.hpp"
#include "hal/unitree/z1_messages.hpp"

namespace ace::unitree {

struct LinkCounters {
  std::uint64_t sent = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t received = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t wrong_sender = 0;
  std::uint64_t crc_mismatches = 0;  // B1 only (Z1 messages carry no CRC)
};

struct LinkConfig {
  net::Endpoint local;  // port 0: any
  net::Endpoint robot;
  Nanos stale_after = 50 * kNanosPerMilli;
  // The B1's CRC coverage is unconfirmed: by default a mismatching state is still used and
  // counted; set to true once a capture confirms the rule, to drop mismatches.
  bool drop_crc_mismatches = false;
};

class B1Link {
 public:
  Status open(const LinkConfig& config);
  bool send(const b1::HighCmd& cmd) noexcept;
  void poll(Nanos now) noexcept;
  const b1::HighState& state() const noexcept { return state_; }
  bool stale(Nanos now) const noexcept { return stamp_ == 0 || now - stamp_ > config_.stale_after; }
  const LinkCounters& counters() const noexcept { return counters_; }
  const net::UdpSocket& socket() const noexcept { return socket_; }

 private:
  LinkConfig config_;
  net::UdpSocket socket_;
  b1::HighState state_;
  Nanos stamp_ = 0;
  LinkCounters counters_;
};

class Z1Link {
 public:
  Status open(const LinkConfig& config);
  bool send(const z1::SendCmd& cmd) noexcept;
  void poll(Nanos now) noexcept;
  const z1::RecvState& state() const noexcept { return state_; }
  bool stale(Nanos now) const noexcept { return stamp_ == 0 || now - stamp_ > config_.stale_after; }
  const LinkCounters& counters() const noexcept { return counters_; }
  const net::UdpSocket& socket() const noexcept { return socket_; }

 private:
  LinkConfig config_;
  net::UdpSocket socket_;
  z1::RecvState state_;
  Nanos stamp_ = 0;
  LinkCounters counters_;
};

}  // namespace ace::unitree
