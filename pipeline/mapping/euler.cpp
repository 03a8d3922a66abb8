#include "pipeline/mapping/euler.hpp"

#include <cmath>
#include <limits>

namespace ace::mapping {

Eigen::Vector3d euler_sxyz(const Eigen::Matrix3d& r) {
  // Same branch threshold as transforms3d's mat2euler, so results match the reference.
  constexpr double kSingular = 4.0 * std::numeric_limits<double>::epsilon();
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  if (cos_pitch > kSingular) {
    return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), cos_pitch),
            std::atan2(r(1, 0), r(0, 0))};
  }
  return {std::atan2(-r(1, 2), r(1, 1)), std::atan2(-r(2, 0), cos_pitch), 0.0};
}

Eigen::Matrix3d rotation_sxyz(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace ace::mapping
