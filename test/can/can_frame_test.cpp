#include "hal/can/can_frame.hpp"

#include <CppUTest/TestHarness.h>

using ace::can::Filter;
using ace::can::Frame;

TEST_GROUP(CanFrame){};

TEST(CanFrame, IdentifierRangesByFormat) {
  Frame f;
  f.id = 0x7FF;
  CHECK_TRUE(is_valid(f));
  f.id = 0x800;
  CHECK_FALSE(is_valid(f));  // 12 bits do not fit a standard identifier
  f.extended = true;
  CHECK_TRUE(is_valid(f));
  f.id = 0x20000000;
  CHECK_FALSE(is_valid(f));  // 30 bits do not fit an extended one
}

TEST(CanFrame, LengthsByFrameType) {
  Frame f;
  f.len = 8;
  CHECK_TRUE(is_valid(f));
  f.len = 9;
  CHECK_FALSE(is_valid(f));
  f.fd = true;
  for (int len : {0, 8, 12, 16, 20, 24, 32, 48, 64}) {
    f.len = static_cast<std::uint8_t>(len);
    CHECK_TRUE(is_valid(f));
  }
  for (int len : {9, 10, 13, 33, 63, 65}) {
    f.len = static_cast<std::uint8_t>(len);
    CHECK_FALSE(is_valid(f));
  }
  f.len = 8;
  f.remote = true;
  CHECK_FALSE(is_valid(f));  // CAN FD has no remote frames
}

TEST(CanFrame, FilterMatchesMaskedBitsAndFormat) {
  const Filter motors{0x140, 0x7F0, false};  // 0x140..0x14F
  Frame f;
  f.id = 0x143;
  CHECK_TRUE(passes(motors, f));
  f.id = 0x153;
  CHECK_FALSE(passes(motors, f));
  f.id = 0x143;
  f.extended = true;
  CHECK_FALSE(passes(motors, f));  // same number, other format
}
