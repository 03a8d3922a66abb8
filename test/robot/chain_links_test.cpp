// Each link of the command chain on its own, against hand-computed numbers.

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "hal/robot/command_chain_links.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::robot;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol = 1e-12;

// 1 rad/s and 10 rad/s^2 at 100 Hz: the velocity may change by 0.1 rad/s per cycle.
JointLimits limits_1_10() {
  JointLimits l;
  l.max_velocity = 1.0;
  l.max_acceleration = 10.0;
  return l;
}
}  // namespace

TEST_GROUP(FiniteCheck){};

TEST(FiniteCheck, AcceptsOrdinaryNumbers) {
  const std::array<double, 3> v{0.0, -2.5, 1e300};
  CHECK_TRUE(all_finite(v));
  CHECK_TRUE(all_finite(std::span<const double>{}));
}

TEST(FiniteCheck, RejectsNanAndInfinity) {
  const std::array<double, 2> a{0.0, kNaN};
  const std::array<double, 2> b{kInf, 0.0};
  const std::array<double, 1> c{-kInf};
  CHECK_FALSE(all_finite(a));
  CHECK_FALSE(all_finite(b));
  CHECK_FALSE(all_finite(c));
}

TEST_GROUP(ClampToLimits){};

TEST(ClampToLimits, ClampsOutsideValuesOnly) {
  std::array<JointLimits, 3> lim{};
  for (auto& l : lim) {
    l.lower = -1.0;
    l.upper = 2.0;
  }
  std::array<double, 3> q{-3.0, 0.5, 2.5};
  CHECK_TRUE(clamp_to_limits(q, lim));
  DOUBLES_EQUAL(-1.0, q[0], 0.0);
  DOUBLES_EQUAL(0.5, q[1], 0.0);
  DOUBLES_EQUAL(2.0, q[2], 0.0);
}

TEST(ClampToLimits, ReportsNothingInsideAndAtTheLimits) {
  std::array<JointLimits, 2> lim{};
  lim[0].lower = lim[1].lower = -1.0;
  lim[0].upper = lim[1].upper = 1.0;
  std::array<double, 2> q{-1.0, 1.0};
  CHECK_FALSE(clamp_to_limits(q, lim));
  DOUBLES_EQUAL(-1.0, q[0], 0.0);
  DOUBLES_EQUAL(1.0, q[1], 0.0);
}

TEST_GROUP(RateLimiter) {
  RateLimiter rl;
  std::array<JointLimits, 1> lim{limits_1_10()};
};

TEST(RateLimiter, SmallStepPassesUnchanged) {
  const std::array<double, 1> start{0.0};
  rl.reset(start);
  // 0.0005 rad in 10 ms is 0.05 rad/s: below 1 rad/s, and a change of 0.05 <= 0.1 rad/s.
  std::array<double, 1> t{0.0005};
  CHECK_EQUAL(0u, rl.limit(t, lim, 0.01));
  DOUBLES_EQUAL(0.0005, t[0], 0.0);
  DOUBLES_EQUAL(0.05, rl.velocity()[0], kTol);
}

TEST(RateLimiter, LargeStepRampsUpAtTheAccelerationLimit) {
  const std::array<double, 1> start{0.0};
  rl.reset(start);
  // Wants 100 rad/s: clamped to 1 rad/s, then to a change of 0.1 rad/s per cycle:
  // v = 0.1, 0.2, 0.3 -> q = 0.001, 0.003, 0.006.
  const double expected[] = {0.001, 0.003, 0.006};
  for (double e : expected) {
    std::array<double, 1> t{1.0};
    const ChainReasons r = rl.limit(t, lim, 0.01);
    CHECK_TRUE(has_reason(r, ChainReason::VelocityLimited));
    CHECK_TRUE(has_reason(r, ChainReason::AccelerationLimited));
    DOUBLES_EQUAL(e, t[0], kTol);
  }
  DOUBLES_EQUAL(0.3, rl.velocity()[0], kTol);
}

TEST(RateLimiter, VelocityLimitAloneWhenAccelerationIsUnlimited) {
  lim[0].max_acceleration = kInf;
  const std::array<double, 1> start{0.0};
  rl.reset(start);
  std::array<double, 1> t{-1.0};
  const ChainReasons r = rl.limit(t, lim, 0.01);
  CHECK_EQUAL(reason_bit(ChainReason::VelocityLimited), r);
  DOUBLES_EQUAL(-0.01, t[0], kTol);  // -1 rad/s for 10 ms
}

TEST(RateLimiter, BrakeDeceleratesToRestWithinTheAccelerationLimit) {
  const std::array<double, 1> start{0.0};
  rl.reset(start);
  for (int i = 0; i < 3; ++i) {
    std::array<double, 1> t{1.0};
    rl.limit(t, lim, 0.01);
  }
  // At q = 0.006 moving 0.3 rad/s: v = 0.2, 0.1, 0 -> q = 0.008, 0.009, 0.009, 0.009.
  const double expected[] = {0.008, 0.009, 0.009, 0.009};
  for (double e : expected) {
    std::array<double, 1> out{};
    rl.brake(out, lim, 0.01);
    DOUBLES_EQUAL(e, out[0], kTol);
  }
  DOUBLES_EQUAL(0.0, rl.velocity()[0], 0.0);
}

TEST(RateLimiter, BrakeStopsAtOnceWithoutAccelerationLimit) {
  lim[0].max_acceleration = kInf;
  const std::array<double, 1> start{0.5};
  rl.reset(start);
  std::array<double, 1> t{0.505};  // 0.5 rad/s, allowed
  rl.limit(t, lim, 0.01);
  std::array<double, 1> out{};
  rl.brake(out, lim, 0.01);
  DOUBLES_EQUAL(0.505, out[0], kTol);
}

TEST(RateLimiter, OverrideKeepsVelocityConsistent) {
  const std::array<double, 1> start{0.0};
  rl.reset(start);
  std::array<double, 1> t{1.0};
  rl.limit(t, lim, 0.01);  // q = 0.001 at 0.1 rad/s
  const std::array<double, 1> fixed{0.0005};
  rl.override_last(fixed, 0.01);
  DOUBLES_EQUAL(0.0005, rl.position()[0], 0.0);
  DOUBLES_EQUAL(0.05, rl.velocity()[0], kTol);  // (0.0005 - 0) / 0.01
}

TEST_GROUP(CommandWatchdog) {
  CommandWatchdog wd;
  static constexpr ace::Nanos kMs = ace::kNanosPerMilli;
  void setup() override {
    wd.set_timeout(100 * kMs);
  }
};

TEST(CommandWatchdog, ExpiresOnlyAfterTheTimeout) {
  wd.arm(0, 0);
  CHECK_FALSE(wd.expired(0, 100 * kMs));  // exactly the timeout: still fresh
  CHECK_TRUE(wd.expired(0, 100 * kMs + 1));
}

TEST(CommandWatchdog, AFreshCommandRearms) {
  wd.arm(0, 0);
  CHECK_TRUE(wd.expired(0, 150 * kMs));
  CHECK_FALSE(wd.expired(150 * kMs, 160 * kMs));
  CHECK_TRUE(wd.expired(150 * kMs, 251 * kMs));
}

TEST(CommandWatchdog, AgesAStaleStampFromItsStamp) {
  wd.arm(0, 0);
  CHECK_TRUE(wd.expired(-50 * kMs, 60 * kMs));  // stamped 110 ms before now
}

TEST(CommandWatchdog, AFutureStampCountsFromWhenItWasSeen) {
  wd.arm(0, 0);
  CHECK_FALSE(wd.expired(10'000 * kMs, 200 * kMs));
  CHECK_FALSE(wd.expired(10'000 * kMs, 300 * kMs));
  CHECK_TRUE(wd.expired(10'000 * kMs, 301 * kMs));
}

TEST_GROUP(SafeEnableDistance){};

TEST(SafeEnableDistance, LargestPerJointDifference) {
  const std::array<double, 3> a{0.0, 1.0, 2.0};
  const std::array<double, 3> b{0.1, 0.7, 2.0};
  DOUBLES_EQUAL(0.3, max_abs_difference(a, b), kTol);
}

TEST(SafeEnableDistance, NanIsInfinitelyFar) {
  const std::array<double, 3> a{kNaN, 0.0, 0.0};
  const std::array<double, 3> b{0.0, 0.0, 0.0};
  CHECK_TRUE(std::isinf(max_abs_difference(a, b)));
}

TEST_GROUP(EStopLatch){};

TEST(EStopLatch, StaysLatchedUntilReset) {
  EStopLatch e;
  CHECK_FALSE(e.latched());
  e.trigger();
  CHECK_TRUE(e.latched());
  CHECK_TRUE(e.latched());
  e.reset();
  CHECK_FALSE(e.latched());
}

TEST(EStopLatch, TriggersFromAnotherThread) {
  EStopLatch e;
  std::thread t([&e] { e.trigger(); });
  t.join();
  CHECK_TRUE(e.latched());
}

TEST_GROUP(ChainReasonNames){};

TEST(ChainReasonNames, NamesAndMessages) {
  STRCMP_EQUAL("non_finite", chain_reason_name(ChainReason::NonFinite));
  STRCMP_EQUAL("estop", chain_reason_name(ChainReason::EStop));
  CHECK(std::string(chain_reason_message(ChainReason::WatchdogHold)).find("holding") !=
        std::string::npos);
  char buf[64];
  format_chain_reasons(0, buf, sizeof buf);
  STRCMP_EQUAL("none", buf);
  format_chain_reasons(
      reason_bit(ChainReason::PositionClamped) | reason_bit(ChainReason::VelocityLimited), buf,
      sizeof buf);
  STRCMP_EQUAL("position_clamped,velocity_limited", buf);
  char tiny[6];
  format_chain_reasons(reason_bit(ChainReason::EnableTooFar), tiny, sizeof tiny);
  STRCMP_EQUAL("enabl", tiny);
}
