#include "pipeline/mapping/filters.hpp"

#include <cmath>
#include <numbers>

namespace ace::mapping {

namespace {

Eigen::Quaterniond shortest_slerp(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to,
                                  double t) {
  // Eigen's slerp already takes the shorter arc; normalising guards against drift over hours.
  return from.slerp(t, to).normalized();
}

bool usable_dt(double dt) {
  return std::isfinite(dt) && dt > 0.0;
}

}  // namespace

Eigen::Vector3d ExponentialSmoother::filter_position(const Eigen::Vector3d& x) {
  if (!primed_) {
    position_ = x;
    primed_ = true;
  } else {
    position_ += alpha_ * (x - position_);
  }
  return position_;
}

Eigen::Quaterniond ExponentialSmoother::filter_rotation(const Eigen::Quaterniond& x) {
  if (!rotation_primed_) {
    rotation_ = x.normalized();
    rotation_primed_ = true;
  } else {
    rotation_ = shortest_slerp(rotation_, x.normalized(), alpha_);
  }
  return rotation_;
}

double one_euro_alpha(double cutoff_hz, double dt) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + tau / dt);
}

Eigen::Vector3d OneEuroPosition::filter(const Eigen::Vector3d& x, double dt) {
  if (!primed_) {
    estimate_ = x;
    velocity_.setZero();
    primed_ = true;
    return estimate_;
  }
  if (!usable_dt(dt)) return estimate_;
  const Eigen::Vector3d raw_velocity = (x - estimate_) / dt;
  velocity_ += one_euro_alpha(params_.d_cutoff, dt) * (raw_velocity - velocity_);
  const double cutoff = params_.min_cutoff + params_.beta * velocity_.norm();
  estimate_ += one_euro_alpha(cutoff, dt) * (x - estimate_);
  return estimate_;
}

Eigen::Vector3d rotation_step(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  Eigen::Quaterniond d = a.conjugate() * b;
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // same rotation, shorter arc
  const double s = d.vec().norm();
  if (s < 1e-12) return 2.0 * d.vec();  // small-angle limit of axis * angle
  const double angle = 2.0 * std::atan2(s, d.w());
  // Expressed in the world frame, like the step of the estimate toward the sample.
  return a * (d.vec() / s * angle);
}

Eigen::Quaterniond OneEuroRotation::filter(const Eigen::Quaterniond& x, double dt) {
  const Eigen::Quaterniond sample = x.normalized();
  if (!primed_) {
    estimate_ = sample;
    angular_velocity_.setZero();
    primed_ = true;
    return estimate_;
  }
  if (!usable_dt(dt)) return estimate_;
  // Like the position filter, the raw speed is measured against the previous estimate.
  const Eigen::Vector3d raw = rotation_step(estimate_, sample) / dt;
  angular_velocity_ += one_euro_alpha(params_.d_cutoff, dt) * (raw - angular_velocity_);
  const double cutoff = params_.min_cutoff + params_.beta * angular_velocity_.norm();
  estimate_ = shortest_slerp(estimate_, sample, one_euro_alpha(cutoff, dt));
  return estimate_;
}

}  // namespace ace::mapping
