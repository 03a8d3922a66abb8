#include "hal/h1/hand_probe.hpp"

#include <algorithm>
#include <cstring>

#include "hal/inspire/modbus_rtu.hpp"
#include "hal/inspire/protocol_a.hpp"
#include "hal/inspire/registers.hpp"

namespace ace::h1 {

namespace {
constexpr std::uint8_t kAngleBytes = 2 * inspire::kActuators;

void take_angles(const std::uint8_t* data,
                 std::array<std::uint16_t, inspire::kActuators>& angles) noexcept {
  for (std::size_t i = 0; i < angles.size(); ++i) {
    angles[i] = static_cast<std::uint16_t>(data[2 * i] | (data[2 * i + 1] << 8));
  }
}
}  // namespace

ProbeResult probe_hand_angles(serial::SerialPort& port, const inspire::ClientConfig& config,
                              Clock& clock, Nanos deadline,
                              std::array<std::uint16_t, inspire::kActuators>& angles) noexcept {
  using namespace inspire;
  std::uint8_t
      frame[modbus::kMaxFrame > proto_a::kMaxFrame ? modbus::kMaxFrame : proto_a::kMaxFrame];
  const bool a = config.framing == Framing::ProtocolA;
  const std::size_t n = a ? proto_a::encode_read(config.id, reg::kAngleAct, kAngleBytes, frame)
                          : modbus::encode_read(config.id, reg::kAngleAct, kAngleBytes / 2, frame);
  port.discard_input();
  if (!port.write_all(std::span<const std::uint8_t>(frame, n),
                      monotonic_now() + deadline - clock.now())
           .ok()) {
    return ProbeResult::PortError;
  }
  proto_a::Parser parser(true);
  std::array<std::uint8_t, modbus::kMaxFrame> rx{};
  std::size_t have = 0;
  bool corrupt = false;
  for (;;) {
    std::uint8_t chunk[128];
    const serial::IoResult r = port.read_some(chunk, 0);  // deadline in the past: never waits
    if (r.error == serial::IoError::kPortLost) return ProbeResult::PortError;
    if (a) {
      std::span<const std::uint8_t> in(chunk, r.bytes);
      while (!in.empty()) {
        std::size_t used = 0;
        proto_a::Frame f;
        const auto res = parser.feed(in, used, f);
        in = in.subspan(used);
        if (res == proto_a::Parser::Result::NeedMore) break;
        if (res == proto_a::Parser::Result::Frame && f.id == config.id && f.cmd == proto_a::kRead &&
            f.data_len == kAngleBytes) {
          take_angles(f.data, angles);
          return ProbeResult::Ok;
        }
        corrupt = true;
      }
    } else {
      const std::size_t take = std::min(r.bytes, rx.size() - have);
      std::memcpy(&rx[have], chunk, take);
      have += take;
      modbus::Pdu p;
      const auto res = modbus::decode_response(std::span<const std::uint8_t>(rx.data(), have), p);
      if (res == modbus::Decode::Ok && p.slave == config.id && p.function == modbus::kReadHolding &&
          p.count == kAngleBytes / 2) {
        for (std::size_t i = 0; i < angles.size(); ++i) angles[i] = p.values[i];
        return ProbeResult::Ok;
      }
      if (res != modbus::Decode::NeedMore) {
        corrupt = true;
        have = 0;
      }
    }
    const Nanos now = clock.now();
    if (now >= deadline) return corrupt ? ProbeResult::Corrupt : ProbeResult::Silent;
    clock.sleep_until(std::min(deadline, now + kNanosPerMilli));
  }
}

}  // namespace ace::h1
