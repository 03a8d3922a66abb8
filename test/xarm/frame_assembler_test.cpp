// Reassembly of control replies and reports from arbitrary TCP chunks.

#include "hal/xarm/frame_assembler.hpp"

#include <array>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace ace::xarm;

namespace {
// Two replies back to back: an 8-byte servo_j answer and a 10-byte get_error answer.
const std::vector<std::uint8_t> kTwoReplies{0x00, 0x05, 0x00, 0x02, 0x00, 0x02, 0x1D, 0x00, 0x00,
                                            0x06, 0x00, 0x02, 0x00, 0x04, 0x0F, 0x00, 0x00, 0x00};

std::vector<std::vector<std::uint8_t>> feed_in_chunks(FrameAssembler& a,
                                                      const std::vector<std::uint8_t>& bytes,
                                                      std::size_t chunk, int& malformed) {
  std::vector<std::vector<std::uint8_t>> frames;
  std::span<const std::uint8_t> rest(bytes);
  while (!rest.empty()) {
    const std::size_t n = a.feed(rest.first(std::min(chunk, rest.size())));
    rest = rest.subspan(n);
    std::span<const std::uint8_t> f;
    for (AssembleEvent e; (e = a.next(f)) != AssembleEvent::NeedMore;) {
      if (e == AssembleEvent::Malformed) {
        ++malformed;
        continue;
      }
      frames.emplace_back(f.begin(), f.end());
    }
  }
  return frames;
}
}  // namespace

TEST_GROUP(XarmFrameAssembler){};

TEST(XarmFrameAssembler, SplitsMergedRepliesWhateverTheChunkSize) {
  for (std::size_t chunk : {1u, 2u, 3u, 7u, 8u, 9u, 18u, 64u}) {
    FrameAssembler a(Framing::ControlReply);
    int malformed = 0;
    const auto frames = feed_in_chunks(a, kTwoReplies, chunk, malformed);
    CHECK_EQUAL(0, malformed);
    CHECK_EQUAL(2u, frames.size());
    CHECK_EQUAL(8u, frames[0].size());
    CHECK_EQUAL(10u, frames[1].size());
    CHECK_EQUAL(0x06, frames[1][1]);
    CHECK_EQUAL(0u, a.buffered());
  }
}

TEST(XarmFrameAssembler, HalfAFrameStaysBuffered) {
  FrameAssembler a(Framing::ControlReply);
  a.feed(std::span(kTwoReplies).first(5));
  std::span<const std::uint8_t> f;
  CHECK(a.next(f) == AssembleEvent::NeedMore);
  CHECK_EQUAL(5u, a.buffered());
}

TEST(XarmFrameAssembler, ImpossibleLengthIsMalformedAndDropsTheBuffer) {
  FrameAssembler a(Framing::ControlReply);
  // Length 0x7FFF is beyond any reply; length 1 is below the register + state minimum.
  const std::array<std::uint8_t, 6> huge{0, 1, 0, 2, 0x7F, 0xFF};
  a.feed(huge);
  std::span<const std::uint8_t> f;
  CHECK(a.next(f) == AssembleEvent::Malformed);
  CHECK_EQUAL(0u, a.buffered());
  const std::array<std::uint8_t, 7> tiny{0, 1, 0, 2, 0, 1, 0x1D};
  a.feed(tiny);
  CHECK(a.next(f) == AssembleEvent::Malformed);
}

TEST(XarmFrameAssembler, RequestFramingAcceptsARegisterOnlyFrame) {
  FrameAssembler a(Framing::ControlRequest);
  const std::array<std::uint8_t, 7> get_state{0, 1, 0, 2, 0, 1, 0x0D};
  a.feed(get_state);
  std::span<const std::uint8_t> f;
  CHECK(a.next(f) == AssembleEvent::Frame);
  CHECK_EQUAL(7u, f.size());
}

TEST(XarmFrameAssembler, ReportFramingUsesTheU32TotalLength) {
  std::vector<std::uint8_t> two(2 * 87, 0);
  two[3] = 87;  // 00 00 00 57
  two[87 + 3] = 87;
  two[87 + 4] = 0x12;
  for (std::size_t chunk : {1u, 4u, 50u, 87u, 100u}) {
    FrameAssembler a(Framing::Report);
    int malformed = 0;
    const auto frames = feed_in_chunks(a, two, chunk, malformed);
    CHECK_EQUAL(0, malformed);
    CHECK_EQUAL(2u, frames.size());
    CHECK_EQUAL(87u, frames[1].size());
    CHECK_EQUAL(0x12, frames[1][4]);
  }
}

TEST(XarmFrameAssembler, ReportLengthOutOfBoundsIsMalformed) {
  FrameAssembler a(Framing::Report);
  const std::array<std::uint8_t, 4> short_len{0, 0, 0, 86};
  a.feed(short_len);
  std::span<const std::uint8_t> f;
  CHECK(a.next(f) == AssembleEvent::Malformed);
  const std::array<std::uint8_t, 4> long_len{0, 0, 0x04, 0x01};  // 1025
  a.feed(long_len);
  CHECK(a.next(f) == AssembleEvent::Malformed);
}

TEST(XarmFrameAssembler, FeedTakesOnlyWhatFits) {
  FrameAssembler a(Framing::Report);
  std::vector<std::uint8_t> big(5000, 0);
  const std::size_t taken = a.feed(big);
  CHECK(taken < big.size());
  CHECK_EQUAL(0u, a.free_space());
}
