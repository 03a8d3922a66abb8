#include "hal/mit/mit_codec.hpp"

#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>

using namespace ace::mit;

namespace {
void check_bytes(const Payload& got, std::initializer_list<int> expect) {
  std::size_t i = 0;
  for (int b : expect) {
    CHECK_EQUAL(b, got[i]);
    ++i;
  }
}
}  // namespace

TEST_GROUP(MitCodec) {
  MitRanges ranges;  // the original Mini Cheetah ranges
};

TEST(MitCodec, AllZeroCommandMatchesTheWorkedExample) {
  // p_int = 12.5*65535/25 = 32767.5 -> 32767 (0x7FFF); the 12-bit zeros land on 2047 (0x7FF).
  check_bytes(encode_command(ranges, Command{}), {0x7F, 0xFF, 0x7F, 0xF0, 0x00, 0x00, 0x07, 0xFF});
}

TEST(MitCodec, NonTrivialCommandMatchesTheWorkedExample) {
  // p=1: 13.5*65535/25 = 35388.45 -> 35388 = 0x8A3C; kp=50: 409.5 -> 409 = 0x199;
  // kd=1: 819 = 0x333; t=0.5: 18.5*4095/36 = 2104.4 -> 2104 = 0x838.
  const Command c{1.0, 0.0, 50.0, 1.0, 0.5};
  check_bytes(encode_command(ranges, c), {0x8A, 0x3C, 0x7F, 0xF1, 0x99, 0x33, 0x38, 0x38});
}

TEST(MitCodec, CommandRoundTripsWithinOneQuantisationStep) {
  const Command c{-3.2, 10.5, 120.0, 2.2, -7.0};
  Command back;
  CHECK_TRUE(decode_command(ranges, encode_command(ranges, c), back));
  DOUBLES_EQUAL(c.position, back.position, 25.0 / 65535);
  DOUBLES_EQUAL(c.velocity, back.velocity, 130.0 / 4095);
  DOUBLES_EQUAL(c.kp, back.kp, 500.0 / 4095);
  DOUBLES_EQUAL(c.kd, back.kd, 5.0 / 4095);
  DOUBLES_EQUAL(c.torque, back.torque, 36.0 / 4095);
}

TEST(MitCodec, OutOfRangeValuesClampAndNanNeverBecomesFullScale) {
  Command c{100.0, -1000.0, 1e9, -1.0, std::numeric_limits<double>::quiet_NaN()};
  Command back;
  CHECK_TRUE(decode_command(ranges, encode_command(ranges, c), back));
  DOUBLES_EQUAL(12.5, back.position, 1e-9);
  DOUBLES_EQUAL(-65.0, back.velocity, 1e-9);
  DOUBLES_EQUAL(500.0, back.kp, 1e-9);
  DOUBLES_EQUAL(0.0, back.kd, 1e-9);
  DOUBLES_EQUAL(0.0, back.torque, 36.0 / 4095);  // NaN encodes as zero torque
}

TEST(MitCodec, ReplyDecodesByHand) {
  // id 3; p_int 0x8A3C -> 35388*25/65535 - 12.5 = 0.99999; v_int 0x7FF -> -0.0159;
  // t_int 0x838 = 2104 -> 2104*36/4095 - 18 = 0.4967.
  const std::uint8_t frame[] = {0x03, 0x8A, 0x3C, 0x7F, 0xF8, 0x38};
  Reply r;
  CHECK_TRUE(decode_reply(ranges, frame, r));
  CHECK_EQUAL(3, r.motor_id);
  DOUBLES_EQUAL(35388.0 * 25 / 65535 - 12.5, r.position, 1e-12);
  DOUBLES_EQUAL(2047.0 * 130 / 4095 - 65, r.velocity, 1e-12);
  DOUBLES_EQUAL(2104.0 * 36 / 4095 - 18, r.torque, 1e-12);
  const std::uint8_t short_frame[] = {0x03, 0x8A, 0x3C, 0x7F, 0xF8};
  CHECK_FALSE(decode_reply(ranges, short_frame, r));
}

TEST(MitCodec, MismatchedRangesScaleSilentlyWhichIsWhyRangesArePerMotor) {
  // The same bytes read with another motor's torque range give a different torque.
  MitRanges big = ranges;
  big.torque = {-144.0, 144.0};
  const Payload p = encode_reply(ranges, Reply{1, 0.0, 0.0, 9.0});
  Reply a, b;
  CHECK_TRUE(decode_reply(ranges, p, a));
  CHECK_TRUE(decode_reply(big, p, b));
  DOUBLES_EQUAL(9.0, a.torque, 0.01);
  DOUBLES_EQUAL(72.0, b.torque, 0.1);
}

TEST(MitCodec, SpecialFrames) {
  check_bytes(encode_special(Special::EnterMotorMode),
              {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFC});
  Special s{};
  CHECK_TRUE(decode_special(encode_special(Special::SetZero), s));
  CHECK_TRUE(s == Special::SetZero);
  Command unused;
  CHECK_FALSE(decode_command(ranges, encode_special(Special::ExitMotorMode), unused));
  const std::uint8_t almost[] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFB};
  CHECK_FALSE(decode_special(almost, s));
}

TEST(MitCodec, RangesAreValidated) {
  CHECK_TRUE(ranges.validate().is_ok());
  MitRanges bad = ranges;
  bad.velocity = {5.0, -5.0};
  CHECK_FALSE(bad.validate().is_ok());
  bad = ranges;
  bad.kd = {-1.0, 5.0};
  CHECK_TRUE(bad.validate().message().find("'kd'") != std::string::npos);
  bad = ranges;
  bad.torque.max = std::numeric_limits<double>::infinity();
  CHECK_FALSE(bad.validate().is_ok());
}
