// The solver on constructed cases: keypoints made by the robot's own FK at a known q must give
// q back; unreachable targets end on the box with the KKT sign conditions; mimic joints stay in
// their limits; the smoothness anchor, warm start, time cap, bad input and pinch terms behave as
// specified; and the per-frame calls never allocate.

#include "firmware_like/alloc_guard.hpp"
#include "test/retarget/retarget_test_util.hpp"

#include <cmath>

// CppUTest last.
#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::retarget;
using namespace ace::retarget::test;

namespace {

[[maybe_unused]] const bool kSolverYamlWarmedUp = [] {
  kinematics::ModelSpec spec;
  (void)kinematics::load_model_file(source_path("robots/ability_hand/left_hand.yaml"), spec);
  return true;
}();

RetargetConfig exact_config(Hand h) {
  RetargetConfig c = hand_config(h);
  c.smoothness = 0.0;
  c.max_iterations = 200;
  c.value_tolerance = 1e-15;
  c.trusted_decrease = 0.0;  // every step verified: these tests check the optimum itself
  c.time_budget_us = 1e6;    // no time cap in these tests: the machine may be loaded
  return c;
}

HandConfig clip(const HandConfig& q, const VectorRetargeter& r) {
  return q.cwiseMax(r.lower()).cwiseMin(r.upper());
}

}  // namespace

TEST_GROUP(Solver){};

TEST(Solver, RecoversTheConfigurationThatMadeTheKeypoints) {
  std::mt19937 rng(21);
  for (Hand h : kAllHands) {
    const RetargetConfig c = exact_config(h);
    auto r = make_retargeter(c);
    auto k = tip_kinematics(c);
    int recovered = 0;
    const int trials = 50;
    for (int n = 0; n < trials; ++n) {
      const HandConfig truth = random_inside(*r, rng, 0.02);
      HandConfig start = truth;
      std::normal_distribution<double> noise(0.0, 0.3);
      for (int j = 0; j < r->dof(); ++j) start[j] += noise(rng);
      start = clip(start, *r);
      CHECK_TRUE(r->set_targets(keypoints_at(*k, truth, c.scale)));
      HandConfig q;
      CHECK_TRUE(r->solve(start, start, q));
      if ((q - truth).cwiseAbs().maxCoeff() < 1e-5) ++recovered;
      CHECK_TRUE(r->last_stats().objective < 1e-10);
    }
    if (recovered != trials) {
      FAIL((std::string(hand_name(h)) + ": recovered " + std::to_string(recovered) + " of " +
            std::to_string(trials))
               .c_str());
    }
  }
}

TEST(Solver, UnreachableTargetsEndOnTheBoxWithKktSigns) {
  std::mt19937 rng(4);
  for (Hand h : kAllHands) {
    RetargetConfig c = exact_config(h);
    c.respect_mimic_limits = false;  // keypoints from beyond the upper limits need the full FK
    auto k = tip_kinematics(c, false);
    c.respect_mimic_limits = true;
    auto r = make_retargeter(c);
    for (int n = 0; n < 10; ++n) {
      // Every finger curled past its upper limit, the thumb inside its range.
      HandConfig beyond = random_inside(*r, rng, 0.1);
      for (int j = 2; j < 6; ++j) beyond[j] = r->upper()[j] + 0.25;
      CHECK_TRUE(r->set_targets(keypoints_at(*k, beyond, c.scale)));
      const HandConfig mid = 0.5 * (r->lower() + r->upper());
      HandConfig q;
      CHECK_TRUE(r->solve(mid, mid, q));
      for (int j = 0; j < r->dof(); ++j) {
        CHECK_TRUE(q[j] >= r->lower()[j] && q[j] <= r->upper()[j]);
      }
      HandConfig g;
      r->objective(q, mid, &g);
      for (int j = 0; j < r->dof(); ++j) {
        // KKT: a free joint has zero gradient; one on its upper bound is pushed outward (g < 0).
        const bool at_upper = q[j] >= r->upper()[j];
        const bool at_lower = q[j] <= r->lower()[j];
        if (at_upper) {
          CHECK_TRUE(g[j] <= 1e-9);
        } else if (at_lower) {
          CHECK_TRUE(g[j] >= -1e-9);
        } else {
          CHECK_TRUE(std::abs(g[j]) < 1e-6);
        }
      }
      for (int j = 2; j < 6; ++j) DOUBLES_EQUAL(r->upper()[j], q[j], 1e-12);
    }
  }
}

TEST(Solver, AbilityMimicJointsStayWithinTheirLimits) {
  RetargetConfig c = exact_config(Hand::kAbilityRight);
  c.respect_mimic_limits = false;
  auto k = tip_kinematics(c, false);
  c.respect_mimic_limits = true;
  auto r = make_retargeter(c);
  HandConfig fist(6);
  fist << -1.0, 1.0, 2.0943951, 2.0943951, 2.0943951, 2.0943951;  // q2 would be 2.94 > 2.6586
  CHECK_TRUE(r->set_targets(keypoints_at(*k, fist, c.scale)));
  const HandConfig mid = 0.5 * (r->lower() + r->upper());
  HandConfig q;
  CHECK_TRUE(r->solve(mid, mid, q));
  FullConfig all;
  r->kinematics().expand(q, all);
  for (int i = 0; i < r->kinematics().driven_count(); ++i) {
    const DrivenJoint& d = r->kinematics().driven(i);
    CHECK_TRUE(all[i] >= d.lower - 1e-12 && all[i] <= d.upper + 1e-12);
    DOUBLES_EQUAL(d.multiplier * q[d.leader] + d.offset, all[i], 1e-15);
  }
  DOUBLES_EQUAL(2.6586, all[3], 1e-9);  // index_q2 at its own limit
}

TEST(Solver, SmoothnessKeepsTheAnchorWhenTargetsAgree) {
  RetargetConfig c = exact_config(Hand::kInspireRight);
  c.smoothness = 4e-3;
  auto r = make_retargeter(c);
  auto k = tip_kinematics(c);
  std::mt19937 rng(8);
  const HandConfig truth = random_inside(*r, rng, 0.1);
  CHECK_TRUE(r->set_targets(keypoints_at(*k, truth, c.scale)));
  HandConfig q;
  CHECK_TRUE(r->solve(clip(truth.array() + 0.2, *r), truth, q));
  CHECK_TRUE((q - truth).cwiseAbs().maxCoeff() < 1e-6);

  // Anchor elsewhere: the optimum moves off the truth and is stationary for the full E.
  const HandConfig anchor = clip(truth.array() - 0.3, *r);
  CHECK_TRUE(r->solve(truth, anchor, q));
  CHECK_TRUE((q - truth).norm() > 1e-4);
  HandConfig g;
  r->objective(q, anchor, &g);
  for (int j = 0; j < r->dof(); ++j) {
    if (q[j] > r->lower()[j] && q[j] < r->upper()[j]) CHECK_TRUE(std::abs(g[j]) < 1e-7);
  }
}

TEST(Solver, WarmStartFromThePreviousFrame) {
  RetargetConfig c = hand_config(Hand::kAbilityLeft);  // the preset, smoothness on
  c.time_budget_us = 1e6;
  auto r = make_retargeter(c);
  auto k = tip_kinematics(c);
  HandConfig truth(6);
  truth << -0.4, 0.9, 0.2, 0.3, 0.4, 0.5;
  const hand::HandPoints kp = keypoints_at(*k, truth, c.scale);
  HandConfig first, second;
  CHECK_TRUE(r->retarget(kp, first));  // cold: from mid-range
  const int cold = r->last_stats().iterations;
  CHECK_TRUE(r->retarget(kp, second));
  CHECK_TRUE(r->last_stats().iterations < cold);
  CHECK_TRUE((second - truth).norm() <= (first - truth).norm());  // the anchor moved closer
  // reset() forgets the previous frame.
  r->reset();
  HandConfig again;
  CHECK_TRUE(r->retarget(kp, again));
  CHECK_EQUAL(cold, r->last_stats().iterations);
}

TEST(Solver, NearTheOptimumOneUnverifiedNewtonStepPerBlock) {
  // Keypoints from the robot's own FK, no smoothness: the optimum is the configuration that
  // made them, with E = 0. From 3 mrad away the Newton decrement is below trusted_decrease, so
  // every block evaluates once and takes one Newton step, whose error is quadratic in the
  // start's.
  std::mt19937 rng(5);
  for (Hand h : kAllHands) {
    RetargetConfig c = hand_config(h);
    c.smoothness = 0.0;
    c.trusted_decrease = 1e-5;
    c.time_budget_us = 1e6;
    auto r = make_retargeter(c);
    auto k = tip_kinematics(c);
    for (int n = 0; n < 10; ++n) {
      const HandConfig truth = random_inside(*r, rng, 0.05);
      HandConfig start = truth;
      for (int j = 0; j < r->dof(); ++j) start[j] += (j + n) % 2 == 0 ? 3e-3 : -3e-3;
      CHECK_TRUE(r->set_targets(keypoints_at(*k, truth, c.scale)));
      const double e0 = r->objective(start, start, nullptr);
      HandConfig q;
      CHECK_TRUE(r->solve(start, start, q));
      CHECK_EQUAL(r->block_count(), r->last_stats().evaluations);
      CHECK_TRUE(r->last_stats().stop == StopReason::kConverged);
      CHECK_TRUE((q - truth).cwiseAbs().maxCoeff() < 2e-4);
      const double e = r->objective(q, start, nullptr);
      CHECK_TRUE(e < 1e-3 * e0);
      // The reported value is the model's prediction: right to third order.
      CHECK_TRUE(std::abs(r->last_stats().objective - e) < 1e-2 * e0);
    }
  }
}

TEST(Solver, TimeCapStopsEarlyWithAFeasibleBetterIterate) {
  RetargetConfig c = hand_config(Hand::kInspireLeft);
  c.time_budget_us = 1e-3;
  auto r = make_retargeter(c);
  auto k = tip_kinematics(c);
  HandConfig truth(6);
  truth << 1.0, 0.5, 1.2, 0.1, 1.3, 0.2;
  CHECK_TRUE(r->set_targets(keypoints_at(*k, truth, c.scale)));
  const HandConfig start = r->lower();
  const double e0 = r->objective(start, start, nullptr);
  HandConfig q;
  CHECK_TRUE(r->solve(start, start, q));
  CHECK_TRUE(r->last_stats().stop == StopReason::kTimeCap);
  CHECK_TRUE(r->last_stats().iterations <= 8);  // the clock is read every 8 iterations
  CHECK_TRUE(r->last_stats().objective <= e0);
  for (int j = 0; j < r->dof(); ++j) CHECK_TRUE(q[j] >= r->lower()[j] && q[j] <= r->upper()[j]);
}

TEST(Solver, IterationCapIsHonoured) {
  RetargetConfig c = hand_config(Hand::kAbilityRight);
  c.max_iterations = 3;
  c.trusted_decrease = 0.0;
  c.time_budget_us = 1e6;
  auto r = make_retargeter(c);
  auto k = tip_kinematics(c);
  HandConfig truth(6);
  truth << -1.8, 1.8, 1.5, 0.1, 1.6, 0.2;
  CHECK_TRUE(r->set_targets(keypoints_at(*k, truth, c.scale)));
  HandConfig q;
  CHECK_TRUE(r->solve(r->upper(), r->upper(), q));
  CHECK_TRUE(r->last_stats().iterations <= 3);
  CHECK_TRUE(r->last_stats().stop == StopReason::kIterationCap);
}

TEST(Solver, NonFiniteKeypointsKeepThePreviousSolution) {
  auto r = make_retargeter(hand_config(Hand::kInspireRight));
  auto k = tip_kinematics(hand_config(Hand::kInspireRight));
  HandConfig truth(6);
  truth << 0.6, 0.3, 0.4, 0.5, 0.6, 0.7;
  hand::HandPoints kp = keypoints_at(*k, truth, 1.15);
  HandConfig good, out;
  CHECK_TRUE(r->retarget(kp, good));
  kp[16].z = INFINITY;
  CHECK_FALSE(r->retarget(kp, out));
  CHECK_TRUE(r->last_stats().stop == StopReason::kInvalidInput);
  CHECK_TRUE((out - good).norm() == 0.0);
  HandConfig bad = truth;
  bad[0] = NAN;
  CHECK_FALSE(r->solve(bad, truth, out));
}

TEST(Solver, PinchTermsCloseThePinchWithHysteresis) {
  RetargetConfig c = hand_config(Hand::kInspireRight);
  c.time_budget_us = 1e6;
  auto k = tip_kinematics(c);
  // An open hand with the thumb tip 2 cm from the index tip (human side, before scaling).
  HandConfig open(6);
  open << 1.1, 0.35, 0.6, 0.2, 0.2, 0.2;
  hand::HandPoints kp = keypoints_at(*k, open, c.scale);
  auto place_thumb = [&kp](double distance) {
    const Eigen::Vector3d index(kp[8].x, kp[8].y, kp[8].z);
    const Eigen::Vector3d thumb = index + distance * Eigen::Vector3d(0.0, 1.0, 0.0);
    kp[4] = {static_cast<float>(thumb.x()), static_cast<float>(thumb.y()),
             static_cast<float>(thumb.z())};
  };
  auto tip_gap = [&k](const HandConfig& q) {
    std::array<Eigen::Vector3d, kMaxHandPoints> p{};
    CHECK_TRUE(k->evaluate(q, p.data(), nullptr));
    return (p[1] - p[2]).norm();  // thumb tip - index tip
  };
  place_thumb(0.02);
  auto plain = make_retargeter(c);
  HandConfig q_plain;
  CHECK_TRUE(plain->retarget(kp, q_plain));
  c.pinch.enabled = true;
  auto pinch = make_retargeter(c);
  CHECK_EQUAL(9, pinch->term_count());
  HandConfig q_pinch;
  CHECK_TRUE(pinch->retarget(kp, q_pinch));
  CHECK_TRUE(pinch->pinching(0));
  CHECK_FALSE(pinch->pinching(3));  // thumb to pinky is far
  DOUBLES_EQUAL(200.0, pinch->weight(5), 0.0);
  CHECK_TRUE(tip_gap(q_pinch) < 0.5 * tip_gap(q_plain));
  // 4 cm: between the thresholds, the pinch holds; 6 cm releases it.
  place_thumb(0.04);
  CHECK_TRUE(pinch->set_targets(kp));
  CHECK_TRUE(pinch->pinching(0));
  place_thumb(0.06);
  CHECK_TRUE(pinch->set_targets(kp));
  CHECK_FALSE(pinch->pinching(0));
  DOUBLES_EQUAL(1.0, pinch->weight(5), 0.0);
  place_thumb(0.04);
  CHECK_TRUE(pinch->set_targets(kp));
  CHECK_FALSE(pinch->pinching(0));
}

TEST(Solver, PerFrameCallsDoNotAllocate) {
  CHECK_TRUE(alloc::guard_active());
  // Pinch terms on: one block for the whole hand; off: the thumb block and the fingers'
  // scalar path.
  for (int pinch = 0; pinch < 2; ++pinch) {
    for (Hand h : kAllHands) {
      RetargetConfig c = hand_config(h);
      c.pinch.enabled = pinch == 1;
      auto r = make_retargeter(c);
      auto k = tip_kinematics(c);
      std::mt19937 rng(2);
      std::vector<hand::HandPoints> frames;
      for (int n = 0; n < 20; ++n)
        frames.push_back(keypoints_at(*k, random_inside(*r, rng), c.scale));
      HandConfig q(6), g(6);
      FullConfig all;
      const HandConfig mid = 0.5 * (r->lower() + r->upper());
      alloc::Scope scope;
      for (const hand::HandPoints& kp : frames) {
        (void)r->retarget(kp, q);
        (void)r->objective(q, mid, &g);
        (void)r->solve(mid, q, g);
        r->kinematics().expand(q, all);
      }
      CHECK_EQUAL(0u, scope.allocations());
    }
  }
}

TEST(Solver, ConfigurationErrorsAreClear) {
  RetargetConfig c = hand_config(Hand::kAbilityLeft);
  c.huber_delta = 0.0;
  VectorRetargeter r;
  Status s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("huber_delta") != std::string::npos);
  c = hand_config(Hand::kAbilityLeft);
  c.model_file = "robots/no_such_hand.yaml";
  s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("no_such_hand") != std::string::npos);
  c = hand_config(Hand::kAbilityLeft);
  c.vectors[0].human_task = 21;
  s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("0..20") != std::string::npos);
  c = hand_config(Hand::kAbilityLeft);
  c.pinch.enabled = true;
  c.pinch.escape_distance = 0.01;
  s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("pinch") != std::string::npos);
}
