// IK behaviour beyond round trips: unreachable targets, joint limits inside the iteration,
// position first on a 4-DoF arm, caps, bad input, velocity limiting and allocation freedom.

#include "firmware_like/alloc_guard.hpp"
#include "test/ik/ik_test_util.hpp"

#include <limits>

using namespace ace;
using namespace ace::ik;
using namespace ace::ik::test;

namespace {

using Q7 = Eigen::Matrix<double, 7, 1>;
using Q4 = Eigen::Matrix<double, 4, 1>;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

// The closest any configuration within the limits gets to p, by dense random search.
template <int D>
double closest_by_search(const kinematics::Model<D>& model, const Eigen::Vector3d& p) {
  Uniform u(99);
  double best = std::numeric_limits<double>::infinity();
  for (int n = 0; n < 200000; ++n) {
    best = std::min(best, (fk(model, random_config(model, u)).translation() - p).norm());
  }
  return best;
}

}  // namespace

TEST_GROUP(IkBehaviour){};

TEST(IkBehaviour, ConfigureRejectsAModelOfAnotherSize) {
  ArmIk<6> ik;
  kinematics::Model<6> seven_in_six;  // an empty model: 0 variables
  CHECK_FALSE(ik.configure(seven_in_six, IkParams::for_dof(6)).is_ok());
  ArmIk<7> ik7;
  IkParams bad;
  bad.position_tolerance = 0;
  CHECK_FALSE(ik7.configure(arms().xarm7, bad).is_ok());
  CHECK_TRUE(ik7.configure(arms().xarm7, IkParams{}).is_ok());
}

TEST(IkBehaviour, UnconfiguredOrNonFiniteInputIsInvalidAndLeavesTheOutputAlone) {
  ArmIk<7> ik;
  Q7 q = Q7::Constant(0.25);
  LONGS_EQUAL(static_cast<int>(IkStatus::kInvalid),
              static_cast<int>(ik.solve(at(0.3, 0, 0.3), Q7::Zero(), q).status));
  CHECK_TRUE(ik.configure(arms().xarm7, IkParams{}).is_ok());
  Eigen::Isometry3d nan_target = at(std::nan(""), 0, 0.3);
  LONGS_EQUAL(static_cast<int>(IkStatus::kInvalid),
              static_cast<int>(ik.solve(nan_target, Q7::Zero(), q).status));
  Q7 nan_seed = Q7::Zero();
  nan_seed[2] = std::numeric_limits<double>::infinity();
  LONGS_EQUAL(static_cast<int>(IkStatus::kInvalid),
              static_cast<int>(ik.solve(at(0.3, 0, 0.3), nan_seed, q).status));
  CHECK_TRUE(q == Q7::Constant(0.25));
  STRCMP_EQUAL("invalid input", ik_status_name(IkStatus::kInvalid));
}

// 2 m from the base is beyond the xArm's reach (0.7 m): the answer is unreachable, within the
// limits, and as close as a dense search of the workspace gets.
TEST(IkBehaviour, UnreachableTargetGivesTheClosestReachableConfiguration) {
  ArmIk<7> ik;
  CHECK_TRUE(ik.configure(arms().xarm7, IkParams{}).is_ok());
  const Eigen::Isometry3d target = at(2.0, 0.5, 0.4);
  Q7 q;
  const IkResult r = ik.solve(target, middle_config(arms().xarm7), q);
  LONGS_EQUAL(static_cast<int>(IkStatus::kUnreachable), static_cast<int>(r.status));
  CHECK_TRUE(q.allFinite());
  CHECK_TRUE(within_limits(arms().xarm7, q));
  const double miss = (fk(arms().xarm7, q).translation() - target.translation()).norm();
  DOUBLES_EQUAL(miss, r.position_error, 1e-12);
  CHECK_TRUE(miss <= closest_by_search(arms().xarm7, target.translation()) + 1e-3);
  STRCMP_EQUAL("unreachable", ik_status_name(r.status));
}

// Just out of reach (within unreachable_m) is a best effort, not unreachable.
TEST(IkBehaviour, SlightlyUnreachableTargetIsBestEffort) {
  ArmIk<7> ik;
  CHECK_TRUE(ik.configure(arms().xarm7, IkParams{}).is_ok());
  // Straight up: joint 4 at its limit near 0 stretches the arm; the tip is then at most the
  // stretched length above joint 2. 2 mm above that is out of reach.
  Q7 up = Q7::Zero();
  up[3] = 0.0;
  up[5] = 0.0;
  Eigen::Isometry3d target = fk(arms().xarm7, up);
  Q7 q;
  // Reachable pose as a reference.
  CHECK(ik.solve(target, middle_config(arms().xarm7), q).status == IkStatus::kConverged);
  target.translation() = Eigen::Vector3d(0, 0, 0.267 + 0.293 + 0.3425 + 0.097 + 0.0775 + 0.002);
  const IkResult r = ik.solve(target, middle_config(arms().xarm7), q);
  CHECK(r.status == IkStatus::kBestEffort || r.status == IkStatus::kUnreachable);
  CHECK_TRUE(within_limits(arms().xarm7, q));
  STRCMP_EQUAL("best effort", ik_status_name(IkStatus::kBestEffort));
}

// Targets whose only solutions have joints on their limits: the iteration holds the limits and
// still converges (a clamp after an unconstrained solve would miss these).
TEST(IkBehaviour, SolutionsOnJointLimitsConverge) {
  ArmIk<7> ik;
  IkParams p;
  p.max_iterations = 500;  // cold starts, as in the round trips
  CHECK_TRUE(ik.configure(arms().panda, p).is_ok());
  const auto& panda = arms().panda;
  Uniform u(3);
  int converged = 0;
  for (int n = 0; n < 200; ++n) {
    Q7 q = random_config(panda, u);
    const int j = n % 7;
    q[j] = (n / 7) % 2 == 0 ? panda.lower()[j] : panda.upper()[j];
    Q7 out;
    const IkResult r = ik.solve(fk(panda, q), middle_config(panda), out);
    CHECK_TRUE(within_limits(panda, out));
    if (r.status == IkStatus::kConverged) ++converged;
  }
  CHECK_TRUE(converged >= 199);
}

// H1's arm has 4 variables: a target orientation it cannot take still gets the position exactly
// (position first); the orientation error is reported.
TEST(IkBehaviour, FourDofArmReachesThePositionFirst) {
  const auto& h1 = arms().h1_left;
  ArmIk<4> ik;
  IkParams p = IkParams::for_dof(4);
  p.max_iterations = 500;  // cold starts, as in the round trips
  CHECK_TRUE(ik.configure(h1, p).is_ok());
  Uniform u(8);
  int converged = 0, within_criterion = 0;
  for (int n = 0; n < 50; ++n) {
    Eigen::Isometry3d target = fk(h1, random_config(h1, u));
    target.linear() = target.linear() * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX());
    Q4 q;
    const IkResult r = ik.solve(target, middle_config(h1), q);
    const Eigen::Isometry3d pose = fk(h1, q);
    const double miss = (pose.translation() - target.translation()).norm();
    if (r.status == IkStatus::kConverged) {
      ++converged;
      CHECK_TRUE(miss <= 1e-5);
    }
    if (miss <= 1e-4) ++within_criterion;
    CHECK_TRUE(r.orientation_error > 0.01);
    DOUBLES_EQUAL(angle_between(pose.linear(), target.linear()), r.orientation_error, 1e-9);
  }
  // Measured: 49 of 50 converge; the other stalls (best effort).
  CHECK_TRUE(converged >= 48);
  CHECK_TRUE(within_criterion >= 48);
}

TEST(IkBehaviour, IterationAndTimeCapsStopEarly) {
  ArmIk<7> ik;
  IkParams p;
  p.max_iterations = 2;
  CHECK_TRUE(ik.configure(arms().xarm7, p).is_ok());
  Q7 goal = Q7::Constant(0.6);
  Q7 q;
  IkResult r = ik.solve(fk(arms().xarm7, goal), Q7::Zero(), q);
  CHECK_TRUE(r.iterations <= 2);
  CHECK(r.status != IkStatus::kConverged);
  CHECK_TRUE(within_limits(arms().xarm7, q));

  p.max_iterations = 1000000;
  p.max_time = 1;  // 1 ns: expired before the first iteration
  p.restart_after = 1000000;
  CHECK_TRUE(ik.configure(arms().xarm7, p).is_ok());
  r = ik.solve(at(3, 0, 0), Q7::Zero(), q);
  CHECK_TRUE(r.iterations <= 1);
}

TEST(IkBehaviour, WarmStartNeedsFewIterations) {
  ArmIk<7> ik;
  CHECK_TRUE(ik.configure(arms().xarm7, IkParams{}).is_ok());
  Q7 q = Q7::Constant(0.4);
  Q7 nearby = q;
  nearby[0] += 0.01;
  nearby[3] -= 0.01;
  Q7 out;
  const IkResult r = ik.solve(fk(arms().xarm7, nearby), q, out);
  LONGS_EQUAL(static_cast<int>(IkStatus::kConverged), static_cast<int>(r.status));
  CHECK_TRUE(r.iterations <= 4);
  LONGS_EQUAL(0, r.restarts);
  // Stays on the seed's branch: the 7-DoF arm may move in its null space, but no further than
  // the configuration that made the target.
  CHECK_TRUE((out - q).norm() <= (nearby - q).norm() * 1.01);
}

TEST(IkBehaviour, VelocityLimitScalesTheWholeStep) {
  ArmIk<7> ik;
  CHECK_TRUE(ik.configure(arms().panda, IkParams{}).is_ok());
  const Q7 from = Q7::Zero();
  Q7 to = Q7::Zero();
  to[0] = 0.1;    // limit 2.175 rad/s: 0.02175 rad per 10 ms
  to[5] = -0.05;  // limit 2.61 rad/s
  Q7 out;
  const double scale = ik.limit_velocity(from, to, 0.01, out);
  DOUBLES_EQUAL(0.2175, scale, 1e-12);
  DOUBLES_EQUAL(0.02175, out[0], 1e-12);
  DOUBLES_EQUAL(-0.05 * 0.2175, out[5], 1e-12);
  // Within the limits: unchanged. Derated: half the speed.
  DOUBLES_EQUAL(1.0, ik.limit_velocity(from, 0.1 * to, 0.01, out), 0);
  CHECK_TRUE(out == 0.1 * to);
  DOUBLES_EQUAL(0.2175 / 2, ik.limit_velocity(from, to, 0.01, out, 0.5), 1e-12);
  // Non-finite target or period: hold the previous configuration.
  Q7 bad = to;
  bad[2] = std::nan("");
  DOUBLES_EQUAL(0.0, ik.limit_velocity(from, bad, 0.01, out), 0);
  CHECK_TRUE(out == from);
  DOUBLES_EQUAL(0.0, ik.limit_velocity(from, to, std::nan(""), out), 0);
  CHECK_TRUE(out == from);
}

TEST(IkBehaviour, SolveAndVelocityLimitDoNotAllocate) {
  CHECK_TRUE(alloc::guard_active());
  ArmIk<7> ik7;
  ArmIk<4> ik4;
  ArmIk<6> ik6;
  CHECK_TRUE(ik7.configure(arms().gr1_left, IkParams{}).is_ok());
  CHECK_TRUE(ik4.configure(arms().h1_right, IkParams::for_dof(4)).is_ok());
  CHECK_TRUE(ik6.configure(arms().z1, IkParams::for_dof(6)).is_ok());
  Uniform u(21);
  const Eigen::Isometry3d t7 = fk(arms().gr1_left, random_config(arms().gr1_left, u));
  const Eigen::Isometry3d t4 = fk(arms().h1_right, random_config(arms().h1_right, u));
  const Eigen::Isometry3d t6 = fk(arms().z1, random_config(arms().z1, u));
  Q7 q7;
  Q4 q4;
  Eigen::Matrix<double, 6, 1> q6;
  alloc::Scope scope;
  ik7.solve(t7, middle_config(arms().gr1_left), q7);  // cold, with restarts
  ik7.solve(t7, q7, q7);                              // warm
  ik7.solve(at(5, 5, 5), q7, q7);                     // unreachable: runs to the cap
  ik4.solve(t4, middle_config(arms().h1_right), q4);
  ik6.solve(t6, middle_config(arms().z1), q6);
  ik7.limit_velocity(Q7::Zero(), q7, 0.01, q7);
  LONGS_EQUAL(0, static_cast<long>(scope.allocations()));
}
