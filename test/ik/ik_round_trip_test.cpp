// IK round trips: targets are the FK of configurations sampled uniformly within each arm's
// limits; success is judged by FK of the returned configuration (not by the solver's own
// report): position within 0.1 mm and, for 6/7-variable arms, orientation within 0.1 deg.
// 4-variable arms (H1) are solved position first; their criterion is the position alone, and
// the test also asks that most of them recover the orientation (the sampled pose is reachable).

#include "test/ik/ik_test_util.hpp"

#include <cstdio>

using namespace ace;
using namespace ace::ik;
using namespace ace::ik::test;

namespace {

constexpr double kPositionSuccess = 1e-4;
constexpr double kOrientationSuccess = 0.1 * M_PI / 180.0;

struct Rates {
  int total = 0;
  int success = 0;
  int orientation_too = 0;
  int reported_converged = 0;
};

template <int D>
bool reached(const kinematics::Model<D>& model, const Eigen::Matrix<double, D, 1>& q,
             const Eigen::Isometry3d& target, bool* orientation = nullptr) {
  const Eigen::Isometry3d pose = fk(model, q);
  const bool position = (pose.translation() - target.translation()).norm() <= kPositionSuccess;
  const bool rotation = angle_between(pose.linear(), target.linear()) <= kOrientationSuccess;
  if (orientation != nullptr) *orientation = rotation;
  return position && (D < 6 || rotation);
}

// Cold start: every solve from the middle of the limits, with restarts.
template <int D>
Rates cold_round_trips(const kinematics::Model<D>& model, int count, std::uint64_t seed) {
  IkParams params = IkParams::for_dof(D);
  params.max_iterations = 500;
  ArmIk<D> ik;
  CHECK(ik.configure(model, params).is_ok());
  Uniform u(seed);
  Rates rates;
  const Eigen::Matrix<double, D, 1> start = middle_config(model);
  for (int n = 0; n < count; ++n) {
    const Eigen::Isometry3d target = fk(model, random_config(model, u));
    Eigen::Matrix<double, D, 1> q;
    const IkResult r = ik.solve(target, start, q);
    CHECK(within_limits(model, q));
    bool orientation = false;
    ++rates.total;
    if (reached(model, q, target, &orientation)) ++rates.success;
    if (orientation) ++rates.orientation_too;
    if (r.status == IkStatus::kConverged) ++rates.reported_converged;
  }
  return rates;
}

// Warm start, as in teleoperation: a smooth trajectory within the limits at 100 Hz, each solve
// seeded with the previous solution, default parameters (100 iterations).
template <int D>
Rates warm_round_trips(const kinematics::Model<D>& model, int steps, std::uint64_t seed) {
  ArmIk<D> ik;
  CHECK(ik.configure(model, IkParams::for_dof(D)).is_ok());
  Uniform u(seed);
  Eigen::Matrix<double, D, 1> mid = middle_config(model), amp, freq, phase;
  for (int i = 0; i < D; ++i) {
    amp[i] = std::min(0.4 * 0.5 * (high(model, i) - low(model, i)), 1.2);
    freq[i] = 0.1 + 0.2 * u();
    phase[i] = 2 * M_PI * u();
  }
  auto at = [&](double t) {
    Eigen::Matrix<double, D, 1> q;
    for (int i = 0; i < D; ++i)
      q[i] = mid[i] + amp[i] * std::sin(2 * M_PI * freq[i] * t + phase[i]);
    return q;
  };
  Rates rates;
  Eigen::Matrix<double, D, 1> q = at(0);
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Isometry3d target = fk(model, at(k / 100.0));
    Eigen::Matrix<double, D, 1> out;
    const IkResult r = ik.solve(target, q, out);
    CHECK(within_limits(model, out));
    bool orientation = false;
    ++rates.total;
    if (reached(model, out, target, &orientation)) ++rates.success;
    if (orientation) ++rates.orientation_too;
    if (r.status == IkStatus::kConverged) ++rates.reported_converged;
    q = out;
  }
  return rates;
}

void expect(const char* name, const char* mode, const Rates& r, int dof) {
  const double rate = static_cast<double>(r.success) / r.total;
  const double orientation = static_cast<double>(r.orientation_too) / r.total;
  std::printf("\n  %-10s %-4s success %.4f (orientation within 0.1 deg %.4f, converged %d/%d)",
              name, mode, rate, orientation, r.reported_converged, r.total);
  CHECK_TRUE(rate >= 0.995);
  // The solver's own report agrees with the independent check.
  CHECK_TRUE(r.reported_converged <= r.success + r.total / 1000);
  if (dof < 6) CHECK_TRUE(orientation >= 0.95);
}

}  // namespace

TEST_GROUP(IkRoundTrip){};

TEST(IkRoundTrip, Xarm7Cold) {
  expect("xarm7", "cold", cold_round_trips(arms().xarm7, 2000, 1), 7);
}
TEST(IkRoundTrip, PandaCold) {
  expect("panda", "cold", cold_round_trips(arms().panda, 2000, 2), 7);
}
TEST(IkRoundTrip, Gr1LeftCold) {
  expect("gr1_left", "cold", cold_round_trips(arms().gr1_left, 2000, 3), 7);
}
TEST(IkRoundTrip, Gr1RightCold) {
  expect("gr1_right", "cold", cold_round_trips(arms().gr1_right, 2000, 4), 7);
}
TEST(IkRoundTrip, H1LeftCold) {
  expect("h1_left", "cold", cold_round_trips(arms().h1_left, 2000, 5), 4);
}
TEST(IkRoundTrip, H1RightCold) {
  expect("h1_right", "cold", cold_round_trips(arms().h1_right, 2000, 6), 4);
}
TEST(IkRoundTrip, Z1Cold) {
  expect("z1", "cold", cold_round_trips(arms().z1, 2000, 7), 6);
}

TEST(IkRoundTrip, Xarm7Warm) {
  expect("xarm7", "warm", warm_round_trips(arms().xarm7, 3000, 1), 7);
}
TEST(IkRoundTrip, PandaWarm) {
  expect("panda", "warm", warm_round_trips(arms().panda, 3000, 2), 7);
}
TEST(IkRoundTrip, Gr1LeftWarm) {
  expect("gr1_left", "warm", warm_round_trips(arms().gr1_left, 3000, 3), 7);
}
TEST(IkRoundTrip, Gr1RightWarm) {
  expect("gr1_right", "warm", warm_round_trips(arms().gr1_right, 3000, 4), 7);
}
TEST(IkRoundTrip, H1LeftWarm) {
  expect("h1_left", "warm", warm_round_trips(arms().h1_left, 3000, 5), 4);
}
TEST(IkRoundTrip, H1RightWarm) {
  expect("h1_right", "warm", warm_round_trips(arms().h1_right, 3000, 6), 4);
}
TEST(IkRoundTrip, Z1Warm) {
  expect("z1", "warm", warm_round_trips(arms().z1, 3000, 7), 6);
}
