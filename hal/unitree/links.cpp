#include "hal/unitree/links.hpp"

#include <array>

namespace ace::unitree {

namespace {
Status open_socket(net::UdpSocket& socket, const LinkConfig& config, const char* robot) {
  if (config.stale_after <= 0) return Status::error("stale_after must be positive");
  if (config.robot.port == 0) return Status::error(std::string(robot) + ": no robot port set");
  return socket.open(config.local);
}

// Receives every waiting datagram of exactly `Length` bytes from the robot and hands each to
// `accept(bytes)`; returns when the socket has nothing more.
template <std::size_t Length, class Accept>
void drain(net::UdpSocket& socket, const net::Endpoint& robot, LinkCounters& counters,
           Accept&& accept) noexcept {
  std::array<std::uint8_t, Length + 64> buf;
  for (;;) {
    std::size_t size = 0;
    net::Endpoint from;
    if (socket.receive(buf, size, from) != net::UdpResult::Ok) return;
    if (!(from == robot)) {
      ++counters.wrong_sender;
      continue;
    }
    if (size != Length) {
      ++counters.wrong_length;
      continue;
    }
    accept(std::span<const std::uint8_t>(buf.data(), Length));
  }
}
}  // namespace

Status B1Link::open(const LinkConfig& config) {
  config_ = config;
  stamp_ = 0;
  counters_ = {};
  return open_socket(socket_, config, "B1");
}

bool B1Link::send(const b1::HighCmd& cmd) noexcept {
  std::array<std::uint8_t, b1::kHighCmdLength> buf;
  b1::encode_high_cmd(cmd, buf);
  const bool ok = socket_.send_to(config_.robot, buf) == net::UdpResult::Ok;
  ++(ok ? counters_.sent : counters_.send_failures);
  return ok;
}

void B1Link::poll(Nanos now) noexcept {
  drain<b1::kHighStateLength>(socket_, config_.robot, counters_, [&](auto bytes) {
    b1::HighState s;
    const b1::DecodeResult r = b1::decode_high_state(bytes, s);
    if (r == b1::DecodeResult::CrcMismatch) {
      ++counters_.crc_mismatches;
      if (config_.drop_crc_mismatches) return;
    } else if (r != b1::DecodeResult::Ok) {
      ++counters_.wrong_length;
      return;
    }
    state_ = s;
    stamp_ = now;
    ++counters_.received;
  });
}

Status Z1Link::open(const LinkConfig& config) {
  config_ = config;
  stamp_ = 0;
  counters_ = {};
  return open_socket(socket_, config, "Z1");
}

bool Z1Link::send(const z1::SendCmd& cmd) noexcept {
  std::array<std::uint8_t, z1::kSendCmdLength> buf;
  z1::encode_send_cmd(cmd, buf);
  const bool ok = socket_.send_to(config_.robot, buf) == net::UdpResult::Ok;
  ++(ok ? counters_.sent : counters_.send_failures);
  return ok;
}

void Z1Link::poll(Nanos now) noexcept {
  drain<z1::kRecvStateLength>(socket_, config_.robot, counters_, [&](auto bytes) {
    if (!z1::decode_recv_state(bytes, state_)) return;
    stamp_ = now;
    ++counters_.received;
  });
}

}  // namespace ace::unitree
