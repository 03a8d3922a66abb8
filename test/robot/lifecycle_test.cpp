// The lifecycle rules every backend inherits, driven through a scripted fake backend.

#include "hal/robot/robot_backend.hpp"

#include <string>

#include <CppUTest/TestHarness.h>

using namespace ace::robot;

namespace {

class FakeBackend final : public RobotBackend {
 public:
  bool fail_configure = false;
  bool fail_activate = false;
  RobotError send_result = RobotError::None;
  RobotError poll_result = RobotError::None;
  int cleanups = 0;
  int stops = 0;
  int sends = 0;

 protected:
  ace::Status on_configure() override {
    if (!fail_configure) return ace::Status::ok();
    note_error(RobotError::ConnectRefused);
    return ace::Status::error("fake: refused");
  }
  ace::Status on_activate() override {
    return fail_activate ? ace::Status::error("fake: enable failed") : ace::Status::ok();
  }
  ace::Status on_deactivate() override { return ace::Status::ok(); }
  void on_cleanup() noexcept override { ++cleanups; }
  RobotError on_send(const RobotCommand&) noexcept override {
    ++sends;
    return send_result;
  }
  RobotError on_poll(RobotState& out) noexcept override {
    out.sequence += 1;
    return poll_result;
  }
  RobotError on_safe_stop() noexcept override {
    ++stops;
    return RobotError::None;
  }
};

bool mentions(const ace::Status& s, const char* text) {
  return s.message().find(text) != std::string::npos;
}

}  // namespace

TEST_GROUP(RobotLifecycle) {
  FakeBackend b;
  RobotCommand cmd;
  RobotState state;
};

TEST(RobotLifecycle, StartsUnconfiguredAndRefusesCycleCalls) {
  CHECK(b.lifecycle() == Lifecycle::Unconfigured);
  CHECK(b.send(cmd) == RobotError::WrongState);
  CHECK(b.poll(state) == RobotError::WrongState);
  CHECK(b.safe_stop() == RobotError::WrongState);
  ace::Status s = b.activate();
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(mentions(s, "activate: not allowed in state unconfigured (needs inactive)"),
             s.message().c_str());
  CHECK_EQUAL(0, b.sends);
}

TEST(RobotLifecycle, InactiveReadsStateButRefusesCommands) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK(b.lifecycle() == Lifecycle::Inactive);
  CHECK(b.poll(state) == RobotError::None);
  CHECK_EQUAL(1u, state.sequence);
  CHECK(b.send(cmd) == RobotError::WrongState);
  CHECK_EQUAL(0, b.sends);
  CHECK_FALSE(b.configure().is_ok());  // already configured
}

TEST(RobotLifecycle, ActiveSendsAndDeactivates) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK_TRUE(b.activate().is_ok());
  CHECK(b.lifecycle() == Lifecycle::Active);
  CHECK(b.send(cmd) == RobotError::None);
  CHECK(b.poll(state) == RobotError::None);
  CHECK_TRUE(b.deactivate().is_ok());
  CHECK(b.lifecycle() == Lifecycle::Inactive);
  CHECK(b.send(cmd) == RobotError::WrongState);
}

TEST(RobotLifecycle, FailingCycleCallMovesToErrorUntilReset) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK_TRUE(b.activate().is_ok());
  b.send_result = RobotError::PeerClosed;
  CHECK(b.send(cmd) == RobotError::PeerClosed);
  CHECK(b.lifecycle() == Lifecycle::Error);
  CHECK(b.last_error() == RobotError::PeerClosed);
  CHECK(b.send(cmd) == RobotError::WrongState);
  CHECK(b.poll(state) == RobotError::WrongState);
  CHECK_FALSE(b.configure().is_ok());
  CHECK_TRUE(b.reset().is_ok());
  CHECK(b.lifecycle() == Lifecycle::Unconfigured);
  CHECK(b.last_error() == RobotError::None);
  CHECK_EQUAL(1, b.cleanups);
  b.send_result = RobotError::None;
  CHECK_TRUE(b.configure().is_ok());
}

TEST(RobotLifecycle, PollErrorAlsoMovesToError) {
  CHECK_TRUE(b.configure().is_ok());
  b.poll_result = RobotError::ReportTimeout;
  CHECK(b.poll(state) == RobotError::ReportTimeout);
  CHECK(b.lifecycle() == Lifecycle::Error);
}

TEST(RobotLifecycle, BadCommandIsRefusedWithoutLeavingActive) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK_TRUE(b.activate().is_ok());
  b.send_result = RobotError::BadCommand;
  CHECK(b.send(cmd) == RobotError::BadCommand);
  CHECK(b.lifecycle() == Lifecycle::Active);
}

TEST(RobotLifecycle, FailedConfigureStaysUnconfiguredWithTheCause) {
  b.fail_configure = true;
  ace::Status s = b.configure();
  CHECK_FALSE(s.is_ok());
  CHECK(b.lifecycle() == Lifecycle::Unconfigured);
  CHECK(b.last_error() == RobotError::ConnectRefused);
  b.fail_configure = false;
  CHECK_TRUE(b.configure().is_ok());
  CHECK(b.last_error() == RobotError::None);
}

TEST(RobotLifecycle, FailedActivateGoesToError) {
  CHECK_TRUE(b.configure().is_ok());
  b.fail_activate = true;
  CHECK_FALSE(b.activate().is_ok());
  CHECK(b.lifecycle() == Lifecycle::Error);
  CHECK(b.last_error() == RobotError::ControllerError);
}

TEST(RobotLifecycle, SafeStopLeavesActiveForInactive) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK_TRUE(b.activate().is_ok());
  CHECK(b.safe_stop() == RobotError::None);
  CHECK_EQUAL(1, b.stops);
  CHECK(b.lifecycle() == Lifecycle::Inactive);
  CHECK(b.send(cmd) == RobotError::WrongState);
  CHECK_TRUE(b.activate().is_ok());
}

TEST(RobotLifecycle, SafeStopIsAttemptedInError) {
  CHECK_TRUE(b.configure().is_ok());
  CHECK_TRUE(b.activate().is_ok());
  b.send_result = RobotError::ControllerError;
  b.send(cmd);
  CHECK(b.safe_stop() == RobotError::None);
  CHECK_EQUAL(1, b.stops);
  CHECK(b.lifecycle() == Lifecycle::Error);
}

TEST(RobotLifecycle, FinalizedRefusesEverything) {
  CHECK_TRUE(b.configure().is_ok());
  b.finalize();
  CHECK(b.lifecycle() == Lifecycle::Finalized);
  CHECK_FALSE(b.configure().is_ok());
  CHECK(b.poll(state) == RobotError::WrongState);
  CHECK_FALSE(b.reset().is_ok());
  b.finalize();
  CHECK_EQUAL(1, b.cleanups);
}

TEST(RobotLifecycle, NamesAreStable) {
  STRCMP_EQUAL("inactive", lifecycle_name(Lifecycle::Inactive));
  STRCMP_EQUAL("peer_closed", robot_error_name(RobotError::PeerClosed));
  STRCMP_EQUAL("the robot closed the connection", robot_error_message(RobotError::PeerClosed));
  STRCMP_EQUAL("none", robot_error_name(RobotError::Count));
}
