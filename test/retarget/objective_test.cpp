// The retargeting objective: its value on hand-worked residuals (Huber on both sides of delta,
// the smoothness term, the 1/N and the weights), and its analytic gradient and the hand
// Jacobians (mimic columns included) against central finite differences.

#include "test/retarget/retarget_test_util.hpp"

#include <cmath>

// CppUTest last.
#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::retarget;
using namespace ace::retarget::test;

namespace {

[[maybe_unused]] const bool kObjectiveYamlWarmedUp = [] {
  kinematics::ModelSpec spec;
  (void)kinematics::load_model_file(source_path("robots/inspire_hand/right_hand.yaml"), spec);
  return true;
}();

// Robot palm-to-tip vectors at q (the preset's five terms, in order).
std::array<Eigen::Vector3d, 5> robot_vectors(const RetargetConfig& c, const HandConfig& q) {
  auto k = tip_kinematics(c);
  std::array<Eigen::Vector3d, kMaxHandPoints> p{};
  CHECK_TRUE(k->evaluate(q, p.data(), nullptr));
  std::array<Eigen::Vector3d, 5> v{};
  for (std::size_t f = 0; f < 5; ++f) v[f] = p[f + 1] - p[0];
  return v;
}

}  // namespace

TEST_GROUP(Objective){};

TEST(Objective, HandWorkedHuberAndSmoothness) {
  RetargetConfig c = hand_config(Hand::kInspireRight);
  c.smoothness = 0.01;
  auto r = make_retargeter(c);
  HandConfig q(6);
  q << 0.3, 0.2, 0.5, 0.6, 0.7, 0.8;
  const std::array<Eigen::Vector3d, 5> v = robot_vectors(c, q);
  // Residual norms 0.01 (inside delta = 0.02) on the thumb, 0.05 (outside) on the index, 0
  // elsewhere: h = 0.01^2 / (2 * 0.02) = 0.0025 and 0.05 - 0.01 = 0.04.
  for (int i = 0; i < 5; ++i) r->set_target(i, v[static_cast<std::size_t>(i)]);
  r->set_target(0, v[0] + Eigen::Vector3d(0.006, 0.0, 0.008));
  r->set_target(1, v[1] + Eigen::Vector3d(0.0, -0.03, 0.04));
  HandConfig q_prev = q;
  q_prev[3] -= 0.1;
  q_prev[5] += 0.2;  // |q - q_prev|^2 = 0.05
  const double expected = (0.0025 + 0.04) / 5 + 0.01 * 0.05;
  DOUBLES_EQUAL(expected, r->objective(q, q_prev, nullptr), 1e-15);
}

TEST(Objective, TermWeightsScaleTheirHuberTerm) {
  RetargetConfig c = hand_config(Hand::kAbilityLeft);
  c.smoothness = 0.0;
  c.vectors[2].weight = 3.0;
  auto r = make_retargeter(c);
  HandConfig q(6);
  q << -0.5, 0.6, 0.7, 0.8, 0.9, 1.0;
  const std::array<Eigen::Vector3d, 5> v = robot_vectors(c, q);
  for (int i = 0; i < 5; ++i) r->set_target(i, v[static_cast<std::size_t>(i)]);
  r->set_target(2, v[2] + Eigen::Vector3d(0.0, 0.03, 0.0));  // 3 * (0.03 - 0.01) / 5
  DOUBLES_EQUAL(3.0 * 0.02 / 5, r->objective(q, q, nullptr), 1e-15);
}

TEST(Objective, TargetsAreTheScaledHumanVectors) {
  RetargetConfig c = hand_config(Hand::kInspireLeft);  // scale 1.15
  auto r = make_retargeter(c);
  hand::HandPoints kp{};
  kp[0] = {0.01f, -0.02f, 0.03f};  // the wrist need not be at the origin
  kp[12] = {0.05f, 0.02f, 0.15f};
  CHECK_TRUE(r->set_targets(kp));
  const Eigen::Vector3d expect = 1.15 * Eigen::Vector3d(0.04, 0.04, 0.12);
  CHECK_TRUE((r->target(2) - expect).norm() < 1e-7);
  kp[8].y = NAN;
  CHECK_FALSE(r->set_targets(kp));
  CHECK_TRUE((r->target(2) - expect).norm() < 1e-7);  // unchanged
}

TEST(Objective, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  for (Hand h : kAllHands) {
    RetargetConfig c = hand_config(h);
    c.pinch.enabled = true;  // nine terms, pinch weights on some
    auto r = make_retargeter(c);
    auto k = tip_kinematics(c);
    for (int n = 0; n < 20; ++n) {
      const HandConfig q = random_inside(*r, rng, 0.05);
      const HandConfig q_prev = random_inside(*r, rng, 0.05);
      HandConfig other = random_inside(*r, rng);
      // Targets from another configuration plus noise: residuals on both sides of delta.
      hand::HandPoints kp = keypoints_at(*k, other, c.scale);
      std::normal_distribution<double> noise(0.0, 0.02);
      for (int t : kTipKeypoints) {
        kp[static_cast<std::size_t>(t)].x += static_cast<float>(noise(rng));
        kp[static_cast<std::size_t>(t)].z += static_cast<float>(noise(rng));
      }
      CHECK_TRUE(r->set_targets(kp));
      HandConfig g;
      r->objective(q, q_prev, &g);
      const double step = 1e-6;
      for (int j = 0; j < r->dof(); ++j) {
        HandConfig a = q, b = q;
        a[j] += step;
        b[j] -= step;
        const double fd =
            (r->objective(a, q_prev, nullptr) - r->objective(b, q_prev, nullptr)) / (2 * step);
        if (std::abs(fd - g[j]) > 1e-7 + 1e-6 * std::abs(fd)) {
          FAIL((std::string(hand_name(h)) + ": d/dq" + std::to_string(j) + " analytic " +
                std::to_string(g[j]) + " vs finite difference " + std::to_string(fd))
                   .c_str());
        }
      }
    }
  }
}

TEST(Objective, PointJacobiansMatchFiniteDifferencesIncludingMimics) {
  std::mt19937 rng(5);
  for (Hand h : kAllHands) {
    auto k = tip_kinematics(hand_config(h));
    for (int n = 0; n < 20; ++n) {
      HandConfig q(6);
      for (int j = 0; j < 6; ++j) {
        q[j] = std::uniform_real_distribution<double>(k->lower()[j], k->upper()[j])(rng);
      }
      std::array<Eigen::Vector3d, kMaxHandPoints> p{};
      std::array<PointJacobian, kMaxHandPoints> jac{};
      CHECK_TRUE(k->evaluate(q, p.data(), jac.data()));
      for (int j = 0; j < 6; ++j) {
        const double step = 1e-7;
        HandConfig a = q, b = q;
        a[j] += step;
        b[j] -= step;
        std::array<Eigen::Vector3d, kMaxHandPoints> pa{}, pb{};
        CHECK_TRUE(k->evaluate(a, pa.data(), nullptr));
        CHECK_TRUE(k->evaluate(b, pb.data(), nullptr));
        for (int f = 0; f < k->point_count(); ++f) {
          const auto fi = static_cast<std::size_t>(f);
          const Eigen::Vector3d fd = (pa[fi] - pb[fi]) / (2 * step);
          CHECK_TRUE((fd - jac[fi].col(j)).norm() < 1e-8);
        }
      }
    }
  }
}

TEST(Objective, SecondDerivativesMatchFiniteDifferencesOfTheJacobians) {
  // The Newton model's chain curvature: d2p/dq_a dq_b, by evaluate_point_along (a = b) and
  // add_curvature (weighted by c, every pair), against central differences of the Jacobians.
  std::mt19937 rng(6);
  std::array<int, kMaxHandJoints> all{};
  for (int j = 0; j < kMaxHandJoints; ++j) all[static_cast<std::size_t>(j)] = j;
  for (Hand h : kAllHands) {
    auto k = tip_kinematics(hand_config(h));
    for (int n = 0; n < 10; ++n) {
      HandConfig q(6);
      for (int j = 0; j < 6; ++j) {
        q[j] = std::uniform_real_distribution<double>(k->lower()[j], k->upper()[j])(rng);
      }
      const Eigen::Vector3d c = Eigen::Vector3d::Random();
      for (int f = 0; f < k->point_count(); ++f) {
        Eigen::Vector3d p;
        PointJacobian jac;
        CHECK_TRUE(k->evaluate_point(f, q, p, &jac));
        JointSquare curvature = JointSquare::Zero(6, 6);
        CHECK_TRUE(k->add_curvature(f, c, all, curvature));
        for (int a = 0; a < 6; ++a) {
          const double step = 1e-6;
          HandConfig up = q, down = q;
          up[a] += step;
          down[a] -= step;
          Eigen::Vector3d pu, pd;
          PointJacobian ju, jd;
          CHECK_TRUE(k->evaluate_point(f, up, pu, &ju));
          CHECK_TRUE(k->evaluate_point(f, down, pd, &jd));
          const PointJacobian fd = (ju - jd) / (2 * step);  // column b: d2p / dq_a dq_b
          for (int b = 0; b < 6; ++b) {
            CHECK_TRUE(std::abs(curvature(a, b) - c.dot(fd.col(b))) < 1e-7);
          }
          Eigen::Vector3d position, first, second;
          CHECK_TRUE(k->evaluate_point_along(f, q, a, position, first, second));
          CHECK_TRUE((position - p).norm() < 1e-15);
          CHECK_TRUE((first - jac.col(a)).norm() < 1e-15);
          CHECK_TRUE((second - fd.col(a)).norm() < 1e-7);
        }
      }
    }
  }
}

TEST(Objective, InvalidConfigurationGivesNaN) {
  auto r = make_retargeter(hand_config(Hand::kAbilityRight));
  HandConfig q = HandConfig::Zero(6);
  q[1] = NAN;
  CHECK_TRUE(std::isnan(r->objective(q, HandConfig::Zero(6), nullptr)));
  CHECK_TRUE(std::isnan(r->objective(HandConfig::Zero(5), HandConfig::Zero(5), nullptr)));
}
