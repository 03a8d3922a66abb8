// The simulated controller's state machine, without sockets.

#include "hal/xarm/mock_controller.hpp"

#include <array>

#include <CppUTest/TestHarness.h>

using namespace ace::xarm;

TEST_GROUP(XarmMockController) {
  MockControllerOptions options;
  std::array<std::uint8_t, kMaxControlFrame> req{};
  std::array<std::uint8_t, kMaxControlFrame> rep{};
  std::uint16_t tid = 0;

  // Sends one encoded request and returns the reply's state byte (-1: no reply).
  template <typename Encode>
  int call(MockController & c, Encode && encode, Reply * out = nullptr) {
    tid = next_transaction_id(tid);
    const std::size_t n = encode(tid, std::span(req));
    Request r;
    CHECK(decode_request(std::span(req).first(n), r) == FrameError::None);
    const std::size_t m = c.handle(r, rep);
    if (m == 0) return -1;
    Reply reply;
    CHECK(decode_reply(std::span(rep).first(m), reply) == FrameError::None);
    CHECK_EQUAL(tid, reply.tid);
    CHECK_EQUAL(r.reg, reply.reg);
    if (out != nullptr) *out = reply;
    return reply.state;
  }
  int servo(MockController & c, std::array<double, kJoints> q) {
    return call(
        c, [&](std::uint16_t t, std::span<std::uint8_t> o) { return encode_servo_j(t, q, o); });
  }
  void bring_up(MockController & c) {
    CHECK_EQUAL(kStatusNotReady, call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
                  return encode_motion_enable(t, kAxisAll, true, o);
                }));
    CHECK_EQUAL(kStatusNotReady, call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
                  return encode_set_mode(t, kModeServo, o);
                }));
    CHECK_EQUAL(0, call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
                  return encode_set_state(t, StateRequest::Start, o);
                }));
  }
};

TEST(XarmMockController, StartsStoppedAndNotReady) {
  MockController c(options);
  CHECK(c.state() == ControllerState::Stopped);
  CHECK_FALSE(c.motion_enabled());
  Reply r;
  CHECK_EQUAL(kStatusNotReady, call(
                                   c,
                                   [](std::uint16_t t, std::span<std::uint8_t> o) {
                                     return encode_query(t, Register::GetState, o);
                                   },
                                   &r));
  CHECK_EQUAL(1u, r.data.size());
  CHECK_EQUAL(4, r.data[0]);
}

TEST(XarmMockController, ServoJRefusedOutsideServoModeAndBeforeStart) {
  MockController c(options);
  // Mode 0: invalid (plus not-ready, since nothing is enabled).
  CHECK_EQUAL(kStatusNotReady | kStatusInvalid, servo(c, {}));
  call(c, [](std::uint16_t t, std::span<std::uint8_t> o) { return encode_set_mode(t, 1, o); });
  // Mode 1 but not enabled or started: not ready only.
  CHECK_EQUAL(kStatusNotReady, servo(c, {}));
  call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
    return encode_motion_enable(t, kAxisAll, true, o);
  });
  CHECK_EQUAL(kStatusNotReady, servo(c, {}));  // SET_STATE(0) still missing
  CHECK_EQUAL(0u, c.servo_commands());
}

TEST(XarmMockController, SetModeNeedsANewStart) {
  MockController c(options);
  bring_up(c);
  CHECK(c.state() == ControllerState::Ready);
  call(c, [](std::uint16_t t, std::span<std::uint8_t> o) { return encode_set_mode(t, 1, o); });
  CHECK(c.state() == ControllerState::Stopped);
  CHECK_EQUAL(kStatusNotReady, servo(c, {}));
}

TEST(XarmMockController, TracksTheNewestTargetAtMaxSpeed) {
  options.max_joint_speed = 1.0;
  MockController c(options);
  bring_up(c);
  CHECK_EQUAL(0, servo(c, {0.1, 0, 0, 0, 0, 0, 0}));
  CHECK_EQUAL(0, servo(c, {0.2, -0.05, 0, 0, 0, 0, 0}));  // the newest wins
  CHECK_EQUAL(2u, c.servo_commands());
  c.advance(0.1);  // 1 rad/s for 0.1 s: at most 0.1 rad per joint
  DOUBLES_EQUAL(0.1, c.joints()[0], 1e-7);
  DOUBLES_EQUAL(-0.05, c.joints()[1], 1e-7);
  CHECK(c.state() == ControllerState::Moving);
  c.advance(0.2);
  DOUBLES_EQUAL(0.2, c.joints()[0], 1e-7);
  c.advance(0.1);
  CHECK(c.state() == ControllerState::Ready);
  const Report r = c.report();
  CHECK_EQUAL(2, r.state);
  CHECK_EQUAL(1, r.mode);
  DOUBLES_EQUAL(0.2, r.joints[0], 1e-7);
}

TEST(XarmMockController, JointLimitViolationRaisesError23) {
  // J2 upper limit 2.094395 rad; allow the jump so only the limit check speaks.
  options.max_servo_step = 10.0;
  MockController d(options);
  bring_up(d);
  // The answer to the offending command already carries the error.
  CHECK_EQUAL(kStatusError | kStatusNotReady, servo(d, {0, 2.2, 0, 0, 0, 0, 0}));
  CHECK_EQUAL(kErrorJointLimit, d.error_code());
  CHECK_FALSE(d.motion_enabled());
  CHECK(d.state() == ControllerState::Stopped);
  // Every later reply carries the error bit, and servo_j does nothing.
  CHECK_EQUAL(kStatusError | kStatusNotReady, servo(d, {}));
  CHECK_EQUAL(0u, d.servo_commands());
}

TEST(XarmMockController, LargeStepRaisesError24) {
  options.max_servo_step = 0.3;
  MockController c(options);
  bring_up(c);
  servo(c, {0.31, 0, 0, 0, 0, 0, 0});
  CHECK_EQUAL(kErrorSpeedLimit, c.error_code());
}

TEST(XarmMockController, RecoveryNeedsCleanErrorAndAFullBringUp) {
  MockController c(options);
  bring_up(c);
  c.inject_error(31);
  Reply r;
  CHECK_EQUAL(kStatusError | kStatusNotReady, call(
                                                  c,
                                                  [](std::uint16_t t, std::span<std::uint8_t> o) {
                                                    return encode_query(t, Register::GetError, o);
                                                  },
                                                  &r));
  CHECK_EQUAL(31, r.data[0]);
  // Enabling is ignored while the error stands.
  call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
    return encode_motion_enable(t, kAxisAll, true, o);
  });
  CHECK_FALSE(c.motion_enabled());
  CHECK_EQUAL(kStatusNotReady, call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
                return encode_query(t, Register::CleanError, o);
              }));
  CHECK_EQUAL(0, c.error_code());
  CHECK_EQUAL(kStatusNotReady, servo(c, {}));
  bring_up(c);
  CHECK_EQUAL(0, servo(c, {0.01, 0, 0, 0, 0, 0, 0}));
}

TEST(XarmMockController, WarningBitUntilCleaned) {
  MockController c(options);
  c.inject_warning(11);
  CHECK_EQUAL(kStatusWarning | kStatusNotReady,
              call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
                return encode_query(t, Register::GetState, o);
              }));
  call(c, [](std::uint16_t t, std::span<std::uint8_t> o) {
    return encode_query(t, Register::CleanWarning, o);
  });
  CHECK_EQUAL(0, c.warning_code());
}

TEST(XarmMockController, HeartbeatGetsNoReply) {
  MockController c(options);
  CHECK_EQUAL(
      -1, call(c, [](std::uint16_t, std::span<std::uint8_t> o) { return encode_heartbeat(o); }));
  CHECK_EQUAL(1u, c.heartbeats());
}

TEST(XarmMockController, UnknownRegisterIsInvalid) {
  MockController c(options);
  const std::array<std::uint8_t, 0> none{};
  tid = 1;
  const std::size_t n = encode_request(1, static_cast<Register>(99), none, req);
  Request r;
  CHECK(decode_request(std::span(req).first(n), r) == FrameError::None);
  const std::size_t m = c.handle(r, rep);
  Reply reply;
  CHECK(decode_reply(std::span(rep).first(m), reply) == FrameError::None);
  CHECK_TRUE(decode_status_flags(reply.state).invalid);
}
