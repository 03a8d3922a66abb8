// Filters against closed forms: the exponential smoother's step response 1 - (1 - a)^n, and the
// One-Euro filter, which with beta = 0 (or at zero speed) is a first-order low-pass with
// a = 1 / (1 + tau / Te), tau = 1 / (2 pi min_cutoff).

#include "pipeline/mapping/filters.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <cmath>
#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {
double angle_about_z(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis().z();
}
}  // namespace

TEST_GROUP(Filters){};

TEST(Filters, ExponentialPositionStepMatchesClosedForm) {
  ExponentialSmoother f(0.2);
  check_vec({0, 0, 0}, f.filter_position({0, 0, 0}));  // first sample passes through
  for (int n = 1; n <= 10; ++n) {
    const Eigen::Vector3d y = f.filter_position({1, -2, 0.5});
    const double k = 1.0 - std::pow(0.8, n);
    check_vec({k, -2 * k, 0.5 * k}, y, 1e-14);
  }
}

TEST(Filters, ExponentialRotationStepFollowsTheAngleClosedForm) {
  ExponentialSmoother f(0.5);
  f.filter_rotation(Eigen::Quaterniond::Identity());
  const Eigen::Quaterniond target(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  for (int n = 1; n <= 8; ++n) {
    // Slerp along one axis is linear in the angle.
    DOUBLES_EQUAL(1.0 - std::pow(0.5, n), angle_about_z(f.filter_rotation(target)), 1e-12);
  }
}

TEST(Filters, OneEuroAlphaMatchesTheAnalyticValue) {
  // 1 Hz, 10 ms: tau = 0.159154943 s, alpha = 1 / 16.9154943 = 0.0591173974417.
  DOUBLES_EQUAL(0.059117397441749, one_euro_alpha(1.0, 0.01), 1e-14);
}

TEST(Filters, OneEuroWithoutSpeedTermIsALowPassAtMinCutoff) {
  OneEuroPosition f({1.0, 0.0, 1.0});
  f.filter({0, 0, 0}, 0.01);
  const double expected[5] = {0.059117397441749, 0.114739928203212, 0.167074199706934,
                              0.216314605282346, 0.262644046231163};
  for (double e : expected) DOUBLES_EQUAL(e, f.filter({1, 0, 0}, 0.01).x(), 1e-13);
}

TEST(Filters, OneEuroAtRestHoldsAndFollowsSlowly) {
  // A constant input has zero speed: the output stays exactly on it.
  OneEuroPosition f({1.0, 5.0, 1.0});
  for (int i = 0; i < 5; ++i) check_vec({0.3, 0.2, 0.1}, f.filter({0.3, 0.2, 0.1}, 0.01), 0.0);
}

TEST(Filters, OneEuroCutoffRisesWithSpeed) {
  // Hand-worked: step 0 -> 1 at 100 Hz, d_cutoff 1 Hz, beta 0.1 s/m.
  // raw speed 100 m/s, filtered 0.0591174 * 100 = 5.911740; cutoff 1.591174 Hz;
  // alpha = 1 / (1 + 1 / (2 pi 1.591174 * 0.01)) = 0.0908896.
  // Second sample: raw speed (1 - y1) / 0.01, filtered 10.936677, cutoff 2.093668 Hz,
  // y2 = 0.1965789.
  OneEuroPosition f({1.0, 0.1, 1.0});
  f.filter({0, 0, 0}, 0.01);
  DOUBLES_EQUAL(0.090889594104404, f.filter({1, 0, 0}, 0.01).x(), 1e-12);
  DOUBLES_EQUAL(0.196578859780097, f.filter({1, 0, 0}, 0.01).x(), 1e-12);
}

TEST(Filters, OneEuroRotationWithoutSpeedTermIsALowPass) {
  OneEuroRotation f({1.0, 0.0, 1.0});
  f.filter(Eigen::Quaterniond::Identity(), 0.01);
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
  const double a = 0.059117397441749;
  for (int n = 1; n <= 5; ++n) {
    DOUBLES_EQUAL(0.8 * (1.0 - std::pow(1.0 - a, n)), angle_about_z(f.filter(target, 0.01)), 1e-12);
  }
}

TEST(Filters, OneEuroIgnoresUnusableTimeSteps) {
  OneEuroPosition f({1.0, 0.0, 1.0});
  f.filter({0, 0, 0}, 0.01);
  check_vec({0, 0, 0}, f.filter({1, 1, 1}, 0.0), 0.0);
  check_vec({0, 0, 0}, f.filter({1, 1, 1}, -1.0), 0.0);
  check_vec({0, 0, 0}, f.filter({1, 1, 1}, std::nan("")), 0.0);
}

TEST(Filters, RotationStepIsAxisTimesAngle) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  check_vec({0.3, 0, 0}, rotation_step(a, b), 1e-12);
  // The long way round (1.9 pi) is the short way back (-0.1 pi).
  const Eigen::Quaterniond c(Eigen::AngleAxisd(1.9 * std::numbers::pi, Eigen::Vector3d::UnitZ()));
  check_vec({0, 0, -0.1 * std::numbers::pi}, rotation_step(Eigen::Quaterniond::Identity(), c),
            1e-12);
}

TEST(Filters, PerSampleCallsDoNotAllocate) {
  ExponentialSmoother e(0.5);
  OneEuroPosition p({1.0, 0.5, 1.0});
  OneEuroRotation r({1.0, 0.5, 1.0});
  const ace::alloc::Scope scope;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitY()));
    e.filter_position(Eigen::Vector3d::Constant(0.01 * i));
    e.filter_rotation(q);
    p.filter(Eigen::Vector3d::Constant(0.01 * i), 0.01);
    r.filter(q, 0.01);
  }
  CHECK_EQUAL(0u, scope.allocations());
}
