#include "hal/dynamixel/stuffing.hpp"

#include <array>

#include "test/dynamixel/bytes.hpp"

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace ace::dxl;
using ace::dxl::test::Bytes;

TEST_GROUP(DxlStuffing){};

TEST(DxlStuffing, InsertsFdAfterEachHeaderPattern) {
  // FF FF FD -> FF FF FD FD, twice, the rest untouched.
  Bytes buf{0x03, 0xFF, 0xFF, 0xFD, 0x10, 0xFF, 0xFF, 0xFD, 0, 0};
  CHECK_EQUAL(2u, stuffing_overhead(std::span(buf).first(8)));
  const std::size_t n = stuff_in_place(buf, 8);
  CHECK_EQUAL(10u, n);
  CHECK_BYTES((Bytes{0x03, 0xFF, 0xFF, 0xFD, 0xFD, 0x10, 0xFF, 0xFF, 0xFD, 0xFD}), buf);
}

TEST(DxlStuffing, LeavesOtherDataAlone) {
  Bytes buf{0xFF, 0xFD, 0xFF, 0xFF, 0xFC, 0xFD};
  CHECK_EQUAL(6u, stuff_in_place(buf, 6));
  CHECK_BYTES((Bytes{0xFF, 0xFD, 0xFF, 0xFF, 0xFC, 0xFD}), buf);
}

TEST(DxlStuffing, RefusesWhenNoRoom) {
  Bytes buf{0xFF, 0xFF, 0xFD};
  CHECK_EQUAL(0u, stuff_in_place(buf, 3));
}

TEST(DxlStuffing, UnstuffRemovesOnlyTheStuffingByte) {
  // Data FF FF FD FD (a real FD after the pattern) stuffs to FF FF FD FD FD.
  const Bytes in{0xFF, 0xFF, 0xFD, 0xFD, 0xFD, 0x01};
  std::array<std::uint8_t, 8> out{};
  const std::size_t n = unstuff(in, out);
  CHECK_BYTES((Bytes{0xFF, 0xFF, 0xFD, 0xFD, 0x01}), std::span(out).first(n));
}

TEST(DxlStuffing, RoundTripOfEveryPatternPosition) {
  for (std::size_t at = 0; at + 3 <= 8; ++at) {
    Bytes raw(8, 0x11);
    raw[at] = 0xFF;
    raw[at + 1] = 0xFF;
    raw[at + 2] = 0xFD;
    Bytes buf = raw;
    buf.resize(12);
    const std::size_t n = stuff_in_place(buf, raw.size());
    CHECK_EQUAL(9u, n);
    std::array<std::uint8_t, 12> back{};
    const std::size_t m = unstuff(std::span(buf).first(n), back);
    CHECK_BYTES(raw, std::span(back).first(m));
  }
}
