#include "hal/robot/command_chain_links.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ace::robot {

bool all_finite(std::span<const double> values) noexcept {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool clamp_to_limits(std::span<double> q, std::span<const JointLimits> limits) noexcept {
  bool moved = false;
  const std::size_t n = std::min(q.size(), limits.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::clamp(q[i], limits[i].lower, limits[i].upper);
    if (c != q[i]) moved = true;
    q[i] = c;
  }
  return moved;
}

void RateLimiter::reset(std::span<const double> q) noexcept {
  n_ = std::min(q.size(), kMaxChainJoints);
  std::copy_n(q.begin(), n_, q_.begin());
  std::fill(v_.begin(), v_.end(), 0.0);
}

ChainReasons RateLimiter::limit(std::span<double> target, std::span<const JointLimits> limits,
                                double dt) noexcept {
  ChainReasons reasons = 0;
  const std::size_t n = std::min({n_, target.size(), limits.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const double want = (target[i] - q_[i]) / dt;
    const double vmax = limits[i].max_velocity;
    double v = std::clamp(want, -vmax, vmax);
    if (v != want) reasons |= reason_bit(ChainReason::VelocityLimited);
    const double dv_max = limits[i].max_acceleration * dt;
    const double dv = std::clamp(v - v_[i], -dv_max, dv_max);
    if (dv != v - v_[i]) {
      v = v_[i] + dv;
      reasons |= reason_bit(ChainReason::AccelerationLimited);
    }
    // Only rewrite targets a limit acted on, so an untouched target passes bit for bit.
    if (v != want) target[i] = q_[i] + v * dt;
    q_[i] = target[i];
    v_[i] = v;
  }
  return reasons;
}

void RateLimiter::brake(std::span<double> out, std::span<const JointLimits> limits,
                        double dt) noexcept {
  const std::size_t n = std::min({n_, out.size(), limits.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const double dv_max = limits[i].max_acceleration * dt;
    v_[i] = v_[i] > 0 ? std::max(0.0, v_[i] - dv_max) : std::min(0.0, v_[i] + dv_max);
    q_[i] += v_[i] * dt;
    out[i] = q_[i];
  }
}

void RateLimiter::override_last(std::span<const double> q, double dt) noexcept {
  const std::size_t n = std::min(n_, q.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (q[i] == q_[i]) continue;
    // q_ already holds this cycle's output; recover the previous position from the velocity.
    const double previous = q_[i] - v_[i] * dt;
    v_[i] = (q[i] - previous) / dt;
    q_[i] = q[i];
  }
}

void CommandWatchdog::arm(Nanos stamp, Nanos now) noexcept {
  last_stamp_ = stamp;
  last_effective_ = now;
}

bool CommandWatchdog::expired(Nanos stamp, Nanos now) noexcept {
  if (stamp != last_stamp_) {
    last_stamp_ = stamp;
    last_effective_ = std::min(stamp, now);
  }
  return now - last_effective_ > timeout_;
}

double max_abs_difference(std::span<const double> a, std::span<const double> b) noexcept {
  double worst = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::fabs(a[i] - b[i]);
    if (std::isnan(d)) return std::numeric_limits<double>::infinity();  // unknown: too far
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace ace::robot
