#pragma once
// Rigid poses and MediaPipe hand keypoints as the mapping stage sees them. Fixed-size Eigen
// values only, so every per-cycle call stays allocation-free.

#include <Eigen/Dense>

#include <array>

namespace ace::mapping {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

// The 21 MediaPipe hand landmarks [m], in MediaPipe order (0 wrist, 4 thumb tip, 8 index tip,
// tips 4/8/12/16/20, finger bases 1/5/9/13/17).
using HandKeypoints = std::array<Eigen::Vector3d, 21>;

// Eigen leaves vectors uninitialised, so `HandKeypoints h{}` is not zero: use this.
inline HandKeypoints zero_keypoints() {
  HandKeypoints h;
  for (Eigen::Vector3d& p : h) p.setZero();
  return h;
}

enum class Side { left = 0, right = 1 };

inline bool all_finite(const Pose& pose) {
  return pose.position.allFinite() && pose.rotation.allFinite();
}

}  // namespace ace::mapping
