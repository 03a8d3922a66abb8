#pragma once
// Static-frame XYZ Euler angles ("sxyz"): R = Rz(yaw) * Ry(pitch) * Rx(roll), the decomposition
// the ACE reference uses to scale rotation deltas axis by axis.

#include <Eigen/Dense>

namespace ace::mapping {

// Returns (roll, pitch, yaw) [rad]; roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2]. At the
// pitch = +-90 deg singularity yaw is set to 0 and the whole remaining turn goes to roll.
Eigen::Vector3d euler_sxyz(const Eigen::Matrix3d& rotation);

Eigen::Matrix3d rotation_sxyz(const Eigen::Vector3d& roll_pitch_yaw);

}  // namespace ace::mapping
