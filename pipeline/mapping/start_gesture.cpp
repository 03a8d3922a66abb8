#include "pipeline/mapping/start_gesture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ace::mapping {

namespace {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > 0.0 && nb > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // atan2 of |a x b| and a.b stays accurate near 0, where acos loses half its digits.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = a.transpose() * b;
  const double c = std::clamp(0.5 * (d.trace() - 1.0), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

double mean_finger_angle(const HandKeypoints& hand) {
  static constexpr int kTips[5] = {4, 8, 12, 16, 20};
  static constexpr int kBases[5] = {1, 5, 9, 13, 17};
  double sum = 0.0;
  for (int f = 0; f < 5; ++f) {
    sum += angle_between(hand[kTips[f]] - hand[0], hand[kBases[f]] - hand[0]);
  }
  return sum / 5.0;
}

void StartGesture::reset() {
  accepted_ = 0;
  complete_ = false;
  have_previous_ = false;
}

bool StartGesture::arm_accepts(const GestureArm& arm, int index) const {
  if (arm.hand == nullptr || !all_finite(arm.wrist)) return false;
  const double angle = mean_finger_angle(*arm.hand);
  const double flat_max = config_.flat_max_deg * std::numbers::pi / 180.0;
  if (!(angle > config_.flat_min_rad && angle < flat_max)) return false;
  if (!have_previous_) return true;
  const Pose& prev = previous_[index];
  if ((arm.wrist.position - prev.position).norm() >= config_.max_step_position) return false;
  return rotation_angle(prev.rotation, arm.wrist.rotation) <
         config_.max_step_rotation_deg * std::numbers::pi / 180.0;
}

bool StartGesture::update(const GestureArm& left, const GestureArm& right) {
  if (complete_) return true;
  const GestureArm* arms[2] = {&left, &right};
  for (const GestureArm* arm : arms) {
    if (arm->enabled && (!arm->present || arm->hand == nullptr)) return false;  // skipped
  }
  bool all_accept = true;
  for (int i = 0; i < 2; ++i) {
    if (arms[i]->enabled && !arm_accepts(*arms[i], i)) all_accept = false;
  }
  for (int i = 0; i < 2; ++i) {
    if (arms[i]->enabled) previous_[i] = arms[i]->wrist;
  }
  have_previous_ = true;
  accepted_ = all_accept ? accepted_ + 1 : 0;
  complete_ = accepted_ >= config_.frames;
  return complete_;
}

}  // namespace ace::mapping
