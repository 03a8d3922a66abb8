// libFuzzer target: the host-side status-packet path (stream parser + status decoders) on
// arbitrary bytes in arbitrary chunk sizes. Any crash, out-of-bounds access or inconsistent
// frame is a bug.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "hal/dynamixel/crc.hpp"
#include "hal/dynamixel/status_packet.hpp"
#include "hal/dynamixel/stream_parser.hpp"

namespace {

void check_frame(const ace::dxl::Frame& f) {
  using namespace ace::dxl;
  // A frame the parser accepts must carry a matching CRC and fit its declared length.
  if (f.wire.size() < kPrefixSize + kCrcSize || f.wire.size() > kMaxPacketSize) std::abort();
  const std::size_t crc_at = f.wire.size() - kCrcSize;
  const std::uint16_t got = static_cast<std::uint16_t>(f.wire[crc_at] | (f.wire[crc_at + 1] << 8));
  if (crc16(f.wire.first(crc_at)) != got) std::abort();
  if (f.params.size() + 1 > crc_at - kPrefixSize) std::abort();

  StatusPacket s;
  if (decode_status(f, s) == DecodeError::kNone) {
    volatile std::uint8_t sink = 0;
    for (std::uint8_t b : s.data) sink = sink + b;
  }
  std::array<StatusPacket, 8> blocks{};
  for (std::size_t len : {1u, 2u, 4u, 8u}) {
    std::size_t n = 0;
    if (decode_fast_sync_status(f, len, blocks, n) == DecodeError::kNone) {
      for (std::size_t i = 0; i < n; ++i) {
        if (blocks[i].data.size() != len) std::abort();
        if (len >= 4) (void)read_i32(blocks[i].data);
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the chunk size, so the fuzzer explores split points too.
  const std::size_t chunk = 1 + data[0] % 64;
  std::span<const std::uint8_t> rest(data + 1, size - 1);
  static ace::dxl::StreamParser parser;
  parser.reset();
  ace::dxl::Frame f;
  while (!rest.empty()) {
    const std::size_t n = parser.feed(rest.first(std::min(chunk, rest.size())));
    rest = rest.subspan(n);
    for (ace::dxl::ParseEvent e; (e = parser.next(f)) != ace::dxl::ParseEvent::kNeedMore;) {
      if (e == ace::dxl::ParseEvent::kFrame) check_frame(f);
    }
  }
  return 0;
}
