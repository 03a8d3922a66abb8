#include "hal/dynamixel/stream_parser.hpp"

#include "firmware_like/alloc_guard.hpp"
#include "hal/dynamixel/status_packet.hpp"
#include "test/dynamixel/bytes.hpp"

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace ace::dxl;
using ace::dxl::test::Bytes;

namespace {

// e-manual worked examples.
const Bytes kReply166{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55,
                      0x00, 0xA6, 0x00, 0x00, 0x00, 0x8C, 0xC0};
const Bytes kReplyId2{0xFF, 0xFF, 0xFD, 0x00, 0x02, 0x08, 0x00, 0x55,
                      0x00, 0x1F, 0x08, 0x00, 0x00, 0xBA, 0xBE};
const Bytes kPingId1{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E};

// Feeds everything (chunk bytes at a time) and records the events and frame IDs.
struct Collector {
  StreamParser parser;
  std::vector<ParseEvent> events;
  std::vector<Bytes> params;
  std::vector<int> ids;

  explicit Collector(StreamParser::Accept a = StreamParser::Accept::kStatusOnly) : parser(a) {}

  void run(const Bytes& in, std::size_t chunk) {
    std::span<const std::uint8_t> rest(in);
    while (!rest.empty()) {
      const std::size_t n = parser.feed(rest.first(std::min(chunk, rest.size())));
      rest = rest.subspan(n);
      Frame f;
      for (ParseEvent e; (e = parser.next(f)) != ParseEvent::kNeedMore;) {
        events.push_back(e);
        if (e == ParseEvent::kFrame) {
          ids.push_back(f.id);
          params.emplace_back(f.params.begin(), f.params.end());
        }
      }
    }
  }
};

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

TEST_GROUP(DxlParser){};

TEST(DxlParser, WholeFrameAtOnce) {
  Collector c;
  c.run(kReply166, 100);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_EQUAL(1, c.ids[0]);
  CHECK_BYTES((Bytes{0x00, 0xA6, 0x00, 0x00, 0x00}), c.params[0]);
}

TEST(DxlParser, OneByteAtATimeAndBackToBack) {
  for (std::size_t chunk : {1u, 2u, 3u, 7u, 13u}) {
    Collector c;
    c.run(cat({kReply166, kReplyId2}), chunk);
    CHECK_EQUAL(2u, c.ids.size());
    CHECK_EQUAL(1, c.ids[0]);
    CHECK_EQUAL(2, c.ids[1]);
  }
}

TEST(DxlParser, ResynchronisesAfterGarbage) {
  Collector c;
  // Noise including a partial header (FF FF FD not followed by 00) and a lone FF right before.
  c.run(cat({Bytes{0x12, 0xFF, 0xFF, 0xFD, 0x05, 0xFF, 0xFF}, kReply166}), 4);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_EQUAL(1, c.ids[0]);
  CHECK_EQUAL(7u, c.parser.garbage_bytes());
}

TEST(DxlParser, RejectsBadCrcAndFindsNextFrame) {
  Bytes bad = kReply166;
  bad[9] ^= 0x01;
  Collector c;
  c.run(cat({bad, kReplyId2}), 5);
  CHECK_EQUAL(2u, c.events.size());
  CHECK_TRUE(c.events[0] == ParseEvent::kBadCrc);
  CHECK_TRUE(c.events[1] == ParseEvent::kFrame);
  CHECK_EQUAL(2, c.ids[0]);
}

TEST(DxlParser, TruncatedFrameSwallowsNoGoodFrame) {
  // The first reply stops after 9 bytes; its length field then covers part of the next reply,
  // whose CRC check fails, and the rescan finds the real second header.
  Bytes truncated(kReply166.begin(), kReply166.begin() + 9);
  Collector c;
  c.run(cat({truncated, kReplyId2}), 64);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_EQUAL(2, c.ids[0]);
}

TEST(DxlParser, RejectsImpossibleLengths) {
  Collector c;
  c.run(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x02, 0x00, 0x55, 0x00}, 64);  // length 2 < 4
  c.run(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x01, 0x08, 0x55, 0x00}, 64);  // length 2049
  CHECK_EQUAL(2u, c.events.size());
  CHECK_TRUE(c.events[0] == ParseEvent::kBadLength);
  CHECK_TRUE(c.events[1] == ParseEvent::kBadLength);
}

TEST(DxlParser, StatusParserSkipsInstructionPackets) {
  Collector c;
  c.run(cat({kPingId1, kReply166}), 3);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_EQUAL(1u, c.events.size());
}

TEST(DxlParser, InstructionParserSeesRequests) {
  Collector c(StreamParser::Accept::kInstructionsOnly);
  c.run(cat({kReply166, kPingId1}), 3);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_EQUAL(0u, c.params[0].size());
}

TEST(DxlParser, RemovesStuffing) {
  // Derived by hand: READ reply from ID 1 whose data is FF FF FD 00; on the wire the data is
  // FF FF FD FD 00, length 9; CRC 0x9CD8 (bitwise CRC-16/BUYPASS over the stuffed bytes).
  Collector c;
  c.run(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x55, 0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x00,
              0xD8, 0x9C},
        64);
  CHECK_EQUAL(1u, c.ids.size());
  CHECK_BYTES((Bytes{0x00, 0xFF, 0xFF, 0xFD, 0x00}), c.params[0]);
}

TEST(DxlParser, ResetForgetsHalfFrame) {
  StreamParser p;
  Frame f;
  CHECK_EQUAL(6u, p.feed(std::span(kReply166).first(6)));
  CHECK_TRUE(p.next(f) == ParseEvent::kNeedMore);
  p.reset();
  CHECK_EQUAL(0u, p.buffered());
  p.feed(kReplyId2);
  CHECK_TRUE(p.next(f) == ParseEvent::kFrame);
  CHECK_EQUAL(2, f.id);
}

TEST(DxlParser, FullBufferAlwaysMakesProgress) {
  StreamParser p;
  Bytes noise(5000, 0xFF);
  std::span<const std::uint8_t> rest(noise);
  Frame f;
  int rounds = 0;
  while (!rest.empty() && rounds < 100000) {
    rest = rest.subspan(p.feed(rest));
    while (p.next(f) != ParseEvent::kNeedMore) {
    }
    ++rounds;
  }
  CHECK_TRUE(rest.empty());
}

TEST(DxlParser, NeverAllocates) {
  StreamParser p;
  const Bytes stream = cat({Bytes{1, 2, 0xFF}, kReply166, kReplyId2, kPingId1});
  ace::alloc::Scope scope;
  std::span<const std::uint8_t> rest(stream);
  Frame f;
  int frames = 0;
  while (!rest.empty()) {
    rest = rest.subspan(p.feed(rest.first(std::min<std::size_t>(5, rest.size()))));
    for (ParseEvent e; (e = p.next(f)) != ParseEvent::kNeedMore;) frames += e == ParseEvent::kFrame;
  }
  CHECK_EQUAL(2, frames);
  CHECK_EQUAL(0u, scope.allocations());
}
