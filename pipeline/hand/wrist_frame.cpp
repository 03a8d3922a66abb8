#include "pipeline/hand/wrist_frame.hpp"

#include <Eigen/Dense>

namespace ace::hand {
namespace {

constexpr float kRightToMano[3][3] = {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}};
constexpr float kLeftToMano[3][3] = {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}};

Eigen::Vector3f vec(const Point3& p) {
  return {p.x, p.y, p.z};
}

}  // namespace

const float (&operator_to_mano(HandSide side))[3][3] {
  return side == HandSide::kRight ? kRightToMano : kLeftToMano;
}

bool wrist_frame_keypoints(const HandPoints& world, HandSide side, HandPoints& out) {
  const Eigen::Vector3f p0 = vec(world[0]);
  const Eigen::Vector3f p5 = vec(world[5]);
  const Eigen::Vector3f p9 = vec(world[9]);
  // The reference takes the smallest right-singular vector of the three centred points; for
  // exactly three points that is the normal of their plane, i.e. this cross product up to
  // sign, and the sign is fixed below by the z . (p5 - p9) rule either way.
  Eigen::Vector3f n = (p5 - p0).cross(p9 - p0);
  const float area = n.norm();
  if (!(area > 1e-12f)) return false;
  n /= area;
  Eigen::Vector3f x = p0 - p9;
  x -= x.dot(n) * n;
  const float len = x.norm();
  if (!(len > 1e-9f)) return false;
  x /= len;
  Eigen::Vector3f z = x.cross(n);
  if (z.dot(p5 - p9) < 0) {
    n = -n;
    z = -z;
  }
  Eigen::Matrix3f frame;
  frame.col(0) = x;
  frame.col(1) = n;
  frame.col(2) = z;
  const float(&m)[3][3] = operator_to_mano(side);
  Eigen::Matrix3f to_mano;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) to_mano(r, c) = m[r][c];
  }
  const Eigen::Matrix3f total = frame * to_mano;
  for (std::size_t i = 0; i < kHandLandmarks; ++i) {
    const Eigen::RowVector3f row = (vec(world[i]) - p0).transpose() * total;
    out[i] = {row(0), row(1), row(2)};
  }
  return true;
}

}  // namespace ace::hand
