#include <cmath>
#include <limits>

#include "pipeline/hand/half.hpp"

#include <CppUTest/TestHarness.h>

using ace::hand::half_to_float;

TEST_GROUP(Half){};

// Expected values from the binary16 definition: (-1)^s * 2^(e-15) * 1.m, subnormals 2^-14 * 0.m.
TEST(Half, NormalNumbers) {
  DOUBLES_EQUAL(1.0, half_to_float(0x3C00), 0.0);
  DOUBLES_EQUAL(-2.0, half_to_float(0xC000), 0.0);
  DOUBLES_EQUAL(0.5, half_to_float(0x3800), 0.0);
  DOUBLES_EQUAL(0.333251953125, half_to_float(0x3555), 0.0);
  DOUBLES_EQUAL(65504.0, half_to_float(0x7BFF), 0.0);
  DOUBLES_EQUAL(std::ldexp(1.0, -14), half_to_float(0x0400), 0.0);
}

TEST(Half, SubnormalNumbers) {
  DOUBLES_EQUAL(std::ldexp(1.0, -24), half_to_float(0x0001), 0.0);
  DOUBLES_EQUAL(std::ldexp(1023.0, -24), half_to_float(0x03FF), 0.0);
  DOUBLES_EQUAL(-std::ldexp(512.0, -24), half_to_float(0x8200), 0.0);
}

TEST(Half, ZerosInfinitiesAndNaN) {
  CHECK(half_to_float(0x0000) == 0.0f && !std::signbit(half_to_float(0x0000)));
  CHECK(half_to_float(0x8000) == 0.0f && std::signbit(half_to_float(0x8000)));
  CHECK(half_to_float(0x7C00) == std::numeric_limits<float>::infinity());
  CHECK(half_to_float(0xFC00) == -std::numeric_limits<float>::infinity());
  CHECK(std::isnan(half_to_float(0x7E00)));
  CHECK(std::isnan(half_to_float(0xFC01)));
}
