#pragma once
// Gripper mode: the thumb-tip to index-tip distance (MediaPipe 4 and 8) mapped linearly onto
// 0 (closed) .. 1 (open) over [closed_distance, open_distance], clamped. An optional play
// hysteresis of width h keeps the output still until the distance has moved h/2 past the last
// accepted value, which stops jitter from chattering a real gripper.

#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/mapping/pose.hpp"

namespace ace::mapping {

class GripperMapper {
 public:
  // The config must have passed validate().
  explicit GripperMapper(const GripperConfig& config = {}) : config_(config) {}
  void reset() { primed_ = false; }
  // Non-finite keypoints leave the output unchanged (last value, initially 0 = closed).
  double update(const HandKeypoints& hand);
  double update_distance(double distance);
  double value() const { return value_; }

 private:
  GripperConfig config_;
  bool primed_ = false;
  double held_distance_ = 0.0;  // [m] play-operator state
  double value_ = 0.0;
};

}  // namespace ace::mapping
