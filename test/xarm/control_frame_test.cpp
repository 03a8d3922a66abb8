// Port-502 frames against the worked examples of the protocol notes and hand-built bytes.

#include "hal/xarm/control_frame.hpp"

#include <array>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace ace::xarm;

namespace {
std::vector<std::uint8_t> bytes(std::span<const std::uint8_t> s, std::size_t n) {
  return {s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n)};
}
}  // namespace

TEST_GROUP(XarmControlFrame) {
  std::array<std::uint8_t, 64> buf{};
};

TEST(XarmControlFrame, MotionEnableAll) {
  const std::size_t n = encode_motion_enable(2, kAxisAll, true, buf);
  const std::vector<std::uint8_t> expected{0x00, 0x02, 0x00, 0x02, 0x00, 0x03, 0x0B, 0x08, 0x01};
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, SetModeServo) {
  const std::size_t n = encode_set_mode(3, kModeServo, buf);
  const std::vector<std::uint8_t> expected{0x00, 0x03, 0x00, 0x02, 0x00, 0x02, 0x13, 0x01};
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, SetStateStart) {
  const std::size_t n = encode_set_state(4, StateRequest::Start, buf);
  const std::vector<std::uint8_t> expected{0x00, 0x04, 0x00, 0x02, 0x00, 0x02, 0x0C, 0x00};
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, GetVersionQuery) {
  const std::size_t n = encode_query(1, Register::GetVersion, buf);
  const std::vector<std::uint8_t> expected{0x00, 0x01, 0x00, 0x02, 0x00, 0x01, 0x01};
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, ServoJointWorkedExample) {
  const std::array<double, kJoints> q{0, -0.5, 0, 0.5, 0, 1.0, 0};
  const std::size_t n = encode_servo_j(1, q, buf);
  CHECK_EQUAL(47u, n);
  std::vector<std::uint8_t> expected{0x00, 0x01, 0x00, 0x02, 0x00, 0x29, 0x1D};
  const std::array<std::array<std::uint8_t, 4>, 10> floats{{
      {0, 0, 0, 0},
      {0x00, 0x00, 0x00, 0xBF},  // -0.5
      {0, 0, 0, 0},
      {0x00, 0x00, 0x00, 0x3F},  // 0.5
      {0, 0, 0, 0},
      {0x00, 0x00, 0x80, 0x3F},  // 1.0
      {0, 0, 0, 0},
      {0, 0, 0, 0},  // speed, acc, mvtime: reserved
      {0, 0, 0, 0},
      {0, 0, 0, 0},
  }};
  for (const auto& f : floats) expected.insert(expected.end(), f.begin(), f.end());
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, EncodersRefuseSmallBuffers) {
  std::array<std::uint8_t, 46> small{};
  const std::array<double, kJoints> q{};
  CHECK_EQUAL(0u, encode_servo_j(1, q, small));
  std::array<std::uint8_t, 8> tiny{};
  CHECK_EQUAL(0u, encode_motion_enable(1, kAxisAll, true, std::span(tiny).first(8)));
  CHECK_EQUAL(9u, encode_motion_enable(1, kAxisAll, true, buf));
}

TEST(XarmControlFrame, HeartbeatBytes) {
  const std::size_t n = encode_heartbeat(buf);
  const std::vector<std::uint8_t> expected{0, 0, 0, 1, 0, 2, 0, 0};
  CHECK(bytes(buf, n) == expected);
}

TEST(XarmControlFrame, TransactionIdsWrapToOne) {
  CHECK_EQUAL(2, next_transaction_id(1));
  CHECK_EQUAL(1, next_transaction_id(0xFFFF));
}

TEST(XarmControlFrame, DecodesGetErrorReplyWithFlags) {
  // tid 7, private protocol, length 4 = register + state + 2 data; state 0x60 = error+warning.
  const std::array<std::uint8_t, 10> frame{0x00, 0x07, 0x00, 0x02, 0x00,
                                           0x04, 0x0F, 0x60, 0x17, 0x05};
  Reply r;
  CHECK(decode_reply(frame, r) == FrameError::None);
  CHECK_EQUAL(7, r.tid);
  CHECK_EQUAL(15, r.reg);
  CHECK_EQUAL(2u, r.data.size());
  const StatusFlags f = decode_status_flags(r.state);
  CHECK_TRUE(f.error);
  CHECK_TRUE(f.warning);
  CHECK_FALSE(f.not_ready);
  CHECK_FALSE(f.invalid);
  std::uint8_t err = 0, warn = 0;
  CHECK(decode_get_error(r, err, warn) == FrameError::None);
  CHECK_EQUAL(23, err);
  CHECK_EQUAL(5, warn);
}

TEST(XarmControlFrame, StatusFlagBits) {
  const StatusFlags f = decode_status_flags(0x18);
  CHECK_FALSE(f.error);
  CHECK_FALSE(f.warning);
  CHECK_TRUE(f.not_ready);
  CHECK_TRUE(f.invalid);
}

TEST(XarmControlFrame, RejectsBrokenReplies) {
  Reply r;
  const std::array<std::uint8_t, 7> short_frame{0, 1, 0, 2, 0, 1, 0x1D};
  CHECK(decode_reply(short_frame, r) == FrameError::TooShort);
  const std::array<std::uint8_t, 8> bad_protocol{0, 1, 0, 3, 0, 2, 0x1D, 0};
  CHECK(decode_reply(bad_protocol, r) == FrameError::BadProtocol);
  const std::array<std::uint8_t, 9> too_long{0, 1, 0, 2, 0, 2, 0x1D, 0, 0xAA};
  CHECK(decode_reply(too_long, r) == FrameError::LengthMismatch);
  const std::array<std::uint8_t, 8> zero_len{0, 1, 0, 2, 0, 0, 0x1D, 0};
  CHECK(decode_reply(zero_len, r) == FrameError::TooShort);
  const std::array<std::uint8_t, 8> no_data{0, 1, 0, 2, 0, 2, 0x0F, 0};
  CHECK(decode_reply(no_data, r) == FrameError::None);
  std::uint8_t e = 0, w = 0;
  CHECK(decode_get_error(r, e, w) == FrameError::WrongSize);
}

TEST(XarmControlFrame, RequestRoundTripOnTheServerSide) {
  const std::size_t n = encode_set_mode(9, 1, buf);
  Request req;
  CHECK(decode_request(std::span(buf).first(n), req) == FrameError::None);
  CHECK_EQUAL(9, req.tid);
  CHECK_EQUAL(kProtocolPrivate, req.protocol);
  CHECK_EQUAL(19, req.reg);
  CHECK_EQUAL(1u, req.params.size());
  CHECK_EQUAL(1, req.params[0]);
}

TEST(XarmControlFrame, ReplyEncoderMatchesHandBytes) {
  const std::array<std::uint8_t, 1> data{2};
  const std::size_t n = encode_reply(0x1234, 13, 0x10, data, buf);
  const std::vector<std::uint8_t> expected{0x12, 0x34, 0x00, 0x02, 0x00, 0x03, 0x0D, 0x10, 0x02};
  CHECK(bytes(buf, n) == expected);
}
