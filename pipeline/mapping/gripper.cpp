#include "pipeline/mapping/gripper.hpp"

#include <algorithm>
#include <cmath>

namespace ace::mapping {

namespace {
constexpr int kThumbTip = 4;
constexpr int kIndexTip = 8;
}  // namespace

double GripperMapper::update(const HandKeypoints& hand) {
  return update_distance((hand[kThumbTip] - hand[kIndexTip]).norm());
}

double GripperMapper::update_distance(double distance) {
  if (!std::isfinite(distance)) return value_;
  const double half = 0.5 * config_.hysteresis;
  if (!primed_) {
    held_distance_ = distance;
    primed_ = true;
  } else {
    held_distance_ = std::clamp(held_distance_, distance - half, distance + half);
  }
  const double span = config_.open_distance - config_.closed_distance;
  value_ = std::clamp((held_distance_ - config_.closed_distance) / span, 0.0, 1.0);
  return value_;
}

}  // namespace ace::mapping
