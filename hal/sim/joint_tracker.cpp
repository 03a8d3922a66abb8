#include "hal/sim/joint_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace ace::sim {

namespace {

double clamp_joint(double q, const robot::JointLimits& l) noexcept {
  return std::min(std::max(q, l.lower), l.upper);
}

// The velocity to aim for with `error` left to go: no faster than the limit, no more than what
// closes the error in this step, and slow enough to stop in time. Stopping is discrete: from
// v = k a dt the steps cover (k + (k-1) + ... + 1) a dt^2 = d, so k = sqrt(1/4 + 2d/(a dt^2)) - 1/2
// (the continuous v^2 = 2 a d would overshoot by about a dt^2 / 2 per move).
double desired_velocity(double error, double dt, const robot::JointLimits& l) noexcept {
  const double d = std::fabs(error);
  double v = std::min(l.max_velocity, d / dt);
  const double a = l.max_acceleration;
  if (std::isfinite(a)) v = std::min(v, a * dt * (std::sqrt(0.25 + 2.0 * d / (a * dt * dt)) - 0.5));
  return std::copysign(v, error);
}

}  // namespace

void JointTracker::reset(std::span<const double> q,
                         std::span<const robot::JointLimits> limits) noexcept {
  n_ = std::min({q.size(), limits.size(), kMaxJoints});
  for (std::size_t i = 0; i < n_; ++i) {
    limits_[i] = limits[i];
    q_[i] = std::isfinite(q[i]) ? clamp_joint(q[i], limits_[i]) : clamp_joint(0.0, limits_[i]);
    v_[i] = 0.0;
    target_[i] = q_[i];
  }
}

bool JointTracker::set_target(std::span<const double> target) noexcept {
  if (target.size() != n_) return false;
  for (double t : target) {
    if (!std::isfinite(t)) return false;
  }
  for (std::size_t i = 0; i < n_; ++i) target_[i] = clamp_joint(target[i], limits_[i]);
  return true;
}

void JointTracker::brake() noexcept {
  for (std::size_t i = 0; i < n_; ++i) {
    const double a = limits_[i].max_acceleration;
    const double stop = std::isfinite(a) && a > 0.0 ? v_[i] * std::fabs(v_[i]) / (2.0 * a) : 0.0;
    target_[i] = clamp_joint(q_[i] + stop, limits_[i]);
    if (!std::isfinite(a)) v_[i] = 0.0;
  }
}

void JointTracker::advance(double seconds, double step) noexcept {
  if (!(seconds > 0.0) || !(step > 0.0)) return;
  double steps = std::ceil(seconds / step);
  if (steps > static_cast<double>(kMaxSubsteps)) steps = static_cast<double>(kMaxSubsteps);
  const auto count = static_cast<std::size_t>(steps);
  const double dt = seconds / steps;
  for (std::size_t s = 0; s < count; ++s) substep(dt);
}

void JointTracker::substep(double dt) noexcept {
  for (std::size_t i = 0; i < n_; ++i) {
    const robot::JointLimits& l = limits_[i];
    const double want = desired_velocity(target_[i] - q_[i], dt, l);
    double v = want;
    if (std::isfinite(l.max_acceleration)) {
      const double dv = l.max_acceleration * dt;
      v = std::min(std::max(want, v_[i] - dv), v_[i] + dv);
    }
    const double error = target_[i] - q_[i];
    const bool reaches = v * error > 0.0 && std::fabs(v * dt) >= std::fabs(error);
    if (reaches &&
        (!std::isfinite(l.max_acceleration) || std::fabs(v) <= 2.0 * l.max_acceleration * dt)) {
      // Arrives within this step slowly enough to stop in it: settle exactly on the target.
      q_[i] = target_[i];
      v_[i] = 0.0;
      continue;
    }
    q_[i] = clamp_joint(q_[i] + v * dt, l);
    v_[i] = v;
  }
}

bool JointTracker::at_rest() const noexcept {
  for (std::size_t i = 0; i < n_; ++i) {
    if (v_[i] != 0.0 || q_[i] != target_[i]) return false;
  }
  return true;
}

}  // namespace ace::sim
