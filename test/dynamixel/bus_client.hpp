#pragma once
// Test-side bus client: sends one instruction packet over a SerialPort and collects the status
// frames that come back before a deadline.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hal/dynamixel/packet_builder.hpp"
#include "hal/dynamixel/status_packet.hpp"
#include "hal/dynamixel/stream_parser.hpp"
#include "hal/serial/serial_port.hpp"

namespace ace::dxl::test {

struct Reply {
  std::uint8_t id = 0;
  std::uint8_t error = 0;
  std::vector<std::uint8_t> data;
  std::vector<std::uint8_t> params;  // whole unstuffed params (for FAST SYNC READ decoding)
};

struct Exchange {
  std::vector<Reply> replies;
  int bad_crc = 0;
  bool port_lost = false;
};

class BusClient {
 public:
  explicit BusClient(serial::SerialPort& port) : port_(port) {}

  // Sends `packet` and waits up to `timeout_ms` for `expected` status frames (stops early when
  // they have all arrived).
  Exchange transact(std::span<const std::uint8_t> packet, std::size_t expected,
                    int timeout_ms = 200) {
    Exchange ex;
    parser_.reset();
    const std::int64_t deadline = serial::monotonic_ns() + std::int64_t{timeout_ms} * 1'000'000;
    if (!port_.write_all(packet, deadline).ok()) {
      ex.port_lost = true;
      return ex;
    }
    std::array<std::uint8_t, 256> buf{};
    while (ex.replies.size() < expected) {
      const serial::IoResult r = port_.read_some(buf, deadline);
      if (r.error == serial::IoError::kPortLost) {
        ex.port_lost = true;
        break;
      }
      if (!r.ok()) break;
      std::span<const std::uint8_t> rest(buf.data(), r.bytes);
      while (!rest.empty()) {
        rest = rest.subspan(parser_.feed(rest));
        Frame f;
        for (ParseEvent e; (e = parser_.next(f)) != ParseEvent::kNeedMore;) {
          if (e == ParseEvent::kBadCrc) ++ex.bad_crc;
          if (e != ParseEvent::kFrame) continue;
          Reply rep;
          rep.id = f.id;
          rep.params.assign(f.params.begin(), f.params.end());
          StatusPacket s;
          if (decode_status(f, s) == DecodeError::kNone) {
            rep.error = s.error;
            rep.data.assign(s.data.begin(), s.data.end());
          }
          ex.replies.push_back(std::move(rep));
        }
      }
    }
    return ex;
  }

  // Builds with `build` into a scratch buffer, then transacts.
  template <typename BuildFn>
  Exchange run(BuildFn&& build, std::size_t expected, int timeout_ms = 200) {
    std::array<std::uint8_t, 256> pkt{};
    const Built b = build(std::span<std::uint8_t>(pkt));
    if (!b.ok()) return {};
    return transact(std::span<const std::uint8_t>(pkt.data(), b.length), expected, timeout_ms);
  }

  StreamParser& parser() { return parser_; }

 private:
  serial::SerialPort& port_;
  StreamParser parser_;
};

}  // namespace ace::dxl::test
