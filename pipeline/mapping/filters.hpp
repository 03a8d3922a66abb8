#pragma once
// Smoothing filters for mapped targets: the reference's exponential smoother and the One-Euro
// filter (Casiez, Roussel, Vogel, CHI 2012). Positions filter as 3-vectors, orientations as
// quaternions (slerp toward the sample). Every call is allocation-free and O(1). The first
// sample after construction or reset() passes through unchanged.

#include <Eigen/Dense>

namespace ace::mapping {

// y <- y + alpha (x - y); alpha in (0, 1], 1 passes every sample through.
class ExponentialSmoother {
 public:
  explicit ExponentialSmoother(double alpha = 1.0) : alpha_(alpha) {}
  void reset() { primed_ = false; }
  Eigen::Vector3d filter_position(const Eigen::Vector3d& x);
  // Shortest-path slerp from the previous estimate toward x by alpha.
  Eigen::Quaterniond filter_rotation(const Eigen::Quaterniond& x);

 private:
  double alpha_;
  bool primed_ = false;
  bool rotation_primed_ = false;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
};

struct OneEuroParams {
  double min_cutoff = 1.0;  // [Hz] cutoff at zero speed
  double beta = 0.0;        // [s/m] (positions) or [s/rad] (rotations): cutoff gain per speed
  double d_cutoff = 1.0;    // [Hz] cutoff of the speed estimate
};

// Smoothing factor of a first-order low-pass at cutoff [Hz] sampled every dt [s]:
// alpha = 1 / (1 + tau / dt), tau = 1 / (2 pi cutoff).
double one_euro_alpha(double cutoff_hz, double dt);

// One cutoff for all three axes, driven by the norm of the filtered velocity, so a diagonal
// motion is smoothed exactly like an axis-aligned one of the same speed.
class OneEuroPosition {
 public:
  explicit OneEuroPosition(const OneEuroParams& params = {}) : params_(params) {}
  void reset() { primed_ = false; }
  // dt [s] since the previous sample; dt <= 0 or non-finite returns the estimate unchanged.
  Eigen::Vector3d filter(const Eigen::Vector3d& x, double dt);

 private:
  OneEuroParams params_;
  bool primed_ = false;
  Eigen::Vector3d estimate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // filtered [m/s]
};

// The speed is the filtered angular velocity (rotation vector of the step divided by dt); the
// estimate moves toward the sample by slerp with the adaptive alpha.
class OneEuroRotation {
 public:
  explicit OneEuroRotation(const OneEuroParams& params = {}) : params_(params) {}
  void reset() { primed_ = false; }
  Eigen::Quaterniond filter(const Eigen::Quaterniond& x, double dt);

 private:
  OneEuroParams params_;
  bool primed_ = false;
  Eigen::Quaterniond estimate_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();  // filtered [rad/s]
};

// Rotation vector (axis * angle, angle in [0, pi]) of the shortest rotation from a to b.
Eigen::Vector3d rotation_step(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace ace::mapping
