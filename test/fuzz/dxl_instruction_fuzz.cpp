// libFuzzer target: the servo side of the bus (instruction-packet parsing, stuffing removal and
// the emulated XL330 control table's READ/WRITE rules) on arbitrary bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "hal/dynamixel/emulated_servo.hpp"
#include "hal/dynamixel/packet_builder.hpp"
#include "hal/dynamixel/stream_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ace::dxl;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 32;
  std::span<const std::uint8_t> rest(data + 1, size - 1);
  static StreamParser parser(StreamParser::Accept::kInstructionsOnly);
  parser.reset();
  EmulatedServo servo(1, 52, 3, 0);
  std::array<std::uint8_t, kMaxLengthField> out{};
  std::array<std::uint8_t, kMaxPacketSize> reply{};
  Frame f;
  while (!rest.empty()) {
    rest = rest.subspan(parser.feed(rest.first(std::min(chunk, rest.size()))));
    for (ParseEvent e; (e = parser.next(f)) != ParseEvent::kNeedMore;) {
      if (e != ParseEvent::kFrame) continue;
      const auto p = f.params;
      if (f.instruction == 0x02 && p.size() == 4) {
        const std::uint16_t len = static_cast<std::uint16_t>(p[2] | (p[3] << 8));
        if (servo.read(static_cast<std::uint16_t>(p[0] | (p[1] << 8)), len, out) ==
            DeviceError::kNone) {
          const Built b = build_status(reply, 1, 0, std::span(out).first(len));
          if (b.ok() && b.length > reply.size()) std::abort();
        }
      } else if (f.instruction == 0x03 && p.size() >= 3) {
        (void)servo.write(static_cast<std::uint16_t>(p[0] | (p[1] << 8)), p.subspan(2));
      }
      if (servo.id() > kMaxServoId) std::abort();  // a write range check let a bad ID through
    }
  }
  return 0;
}
