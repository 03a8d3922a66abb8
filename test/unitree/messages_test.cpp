// B1 high-level and Z1 message layouts, checked field by field at the offsets of the packed
// structs (the fact sheet's table), with values whose IEEE-754 bytes are known by hand.

#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>
#include <limits>

#include "hal/unitree/b1_high.hpp"
#include "hal/unitree/crc32.hpp"
#include "hal/unitree/z1_messages.hpp"

using namespace ace::unitree;

namespace {
void check_le32(const std::uint8_t* at, std::uint32_t expect) {
  CHECK_EQUAL(expect & 0xFF, at[0]);
  CHECK_EQUAL((expect >> 8) & 0xFF, at[1]);
  CHECK_EQUAL((expect >> 16) & 0xFF, at[2]);
  CHECK_EQUAL(expect >> 24, at[3]);
}
}  // namespace

TEST_GROUP(B1HighCmd) {
  std::array<std::uint8_t, b1::kHighCmdLength> buf{};
};

TEST(B1HighCmd, FieldsSitAtThePackedOffsets) {
  b1::HighCmd c;
  c.mode = b1::Mode::Walk;
  c.gait = 1;
  c.velocity = {0.5f, -0.25f};  // 0.5f = 0x3F000000, -0.25f = 0xBE800000
  c.yaw_speed = 0.5f;
  c.body_height = 0.125f;  // 0x3E000000
  b1::encode_high_cmd(c, buf);
  CHECK_EQUAL(0xEE, buf[2]);
  CHECK_EQUAL(2, buf[22]);
  CHECK_EQUAL(1, buf[23]);
  check_le32(&buf[29], 0x3E000000);
  check_le32(&buf[53], 0x3F000000);
  check_le32(&buf[57], 0xBE800000);
  check_le32(&buf[61], 0x3F000000);
  CHECK_EQUAL(0, buf[81]);  // battery-off byte
}

TEST(B1HighCmd, CommandsAreClampedToTheDocumentedRangesAndNanBecomesZero) {
  b1::HighCmd c;
  c.mode = b1::Mode::Walk;
  c.velocity = {5.0f, std::numeric_limits<float>::quiet_NaN()};
  c.yaw_speed = -3.0f;
  b1::encode_high_cmd(c, buf);
  b1::HighCmd back;
  CHECK_TRUE(b1::decode_high_cmd(buf, back) == b1::DecodeResult::Ok);
  DOUBLES_EQUAL(1.2, back.velocity[0], 1e-6);
  DOUBLES_EQUAL(0.0, back.velocity[1], 0);
  DOUBLES_EQUAL(-0.75, back.yaw_speed, 1e-6);
}

TEST(B1HighCmd, CrcCoversThirtyFiveWordsAndSitsInTheLastFourBytes) {
  b1::encode_high_cmd(b1::HighCmd{}, buf);
  std::array<std::uint32_t, 35> words{};
  for (std::size_t i = 0; i < words.size(); ++i) {
    words[i] = std::uint32_t{buf[4 * i]} | (std::uint32_t{buf[4 * i + 1]} << 8) |
               (std::uint32_t{buf[4 * i + 2]} << 16) | (std::uint32_t{buf[4 * i + 3]} << 24);
  }
  check_le32(&buf[141], crc32_words(words));
  buf[60] ^= 0x01;
  b1::HighCmd back;
  CHECK_TRUE(b1::decode_high_cmd(buf, back) == b1::DecodeResult::CrcMismatch);
}

TEST(B1HighCmd, WrongLengthAndLevelAreTold) {
  b1::encode_high_cmd(b1::HighCmd{}, buf);
  b1::HighCmd back;
  CHECK_TRUE(b1::decode_high_cmd(std::span<const std::uint8_t>(buf.data(), 144), back) ==
             b1::DecodeResult::WrongLength);
  buf[2] = 0xFF;  // low level
  CHECK_TRUE(b1::decode_high_cmd(buf, back) == b1::DecodeResult::WrongLevel);
}

TEST_GROUP(B1HighState){};

TEST(B1HighState, RoundTripsAtTheDocumentedOffsets) {
  std::array<std::uint8_t, b1::kHighStateLength> buf{};
  b1::HighState s;
  s.mode = b1::Mode::Walk;
  s.position = {1.0f, 2.0f, 0.0f};  // 1.0f = 0x3F800000, 2.0f = 0x40000000
  s.velocity = {0.5f, 0, 0};
  s.foot_force = {100, -1, 0, 7};
  b1::encode_high_state(s, buf);
  CHECK_EQUAL(2, buf[937]);
  check_le32(&buf[947], 0x3F800000);
  check_le32(&buf[951], 0x40000000);
  check_le32(&buf[963], 0x3F000000);
  CHECK_EQUAL(100, buf[921]);
  CHECK_EQUAL(0xFF, buf[923]);
  CHECK_EQUAL(0xFF, buf[924]);  // -1 as int16
  b1::HighState back;
  CHECK_TRUE(b1::decode_high_state(buf, back) == b1::DecodeResult::Ok);
  CHECK_EQUAL(-1, back.foot_force[1]);
  DOUBLES_EQUAL(2.0, back.position[1], 0);
  CHECK_TRUE(back.mode == b1::Mode::Walk);
}

TEST_GROUP(Z1Messages){};

TEST(Z1Messages, SendCmdLayout) {
  std::array<std::uint8_t, z1::kSendCmdLength> buf{};
  z1::SendCmd c;
  c.state = z1::FsmState::JointCtrl;
  c.track = true;
  c.joints[6].position = 0.5f;  // the gripper
  c.joints[0].kp = 2.0f;
  z1::encode_send_cmd(c, buf);
  check_le32(&buf[2], 2);
  CHECK_EQUAL(1, buf[6]);
  check_le32(&buf[7 + 12], 0x40000000);          // joint 0 K_P
  check_le32(&buf[7 + 20 * 6 + 8], 0x3F000000);  // joint 6 Pos, the last field at 135..138
  z1::SendCmd back;
  CHECK_TRUE(z1::decode_send_cmd(buf, back));
  CHECK_TRUE(back.state == z1::FsmState::JointCtrl);
  DOUBLES_EQUAL(0.5, back.joints[6].position, 0);
  CHECK_FALSE(z1::decode_send_cmd(std::span<const std::uint8_t>(buf.data(), 146), back));
}

TEST(Z1Messages, RecvStateLayout) {
  std::array<std::uint8_t, z1::kRecvStateLength> buf{};
  z1::RecvState s;
  s.state = z1::FsmState::LowCmd;
  s.joints[1].position = 1.0f;
  s.joints[1].motors[1].error = 0x04;
  s.cartesian[3] = 0.25;  // x, an f64: 0x3FD0000000000000
  z1::encode_recv_state(s, buf);
  check_le32(&buf[2], 16);
  check_le32(&buf[6 + 22 + 12], 0x3F800000);
  CHECK_EQUAL(0x04, buf[6 + 22 + 17 + 3]);
  check_le32(&buf[160 + 24 + 4], 0x3FD00000);
  z1::RecvState back;
  CHECK_TRUE(z1::decode_recv_state(buf, back));
  DOUBLES_EQUAL(0.25, back.cartesian[3], 0);
  CHECK_EQUAL(0x04, back.joints[1].motors[1].error);
}
