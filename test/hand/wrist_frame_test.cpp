// Wrist-frame keypoints against the reference recipe written out independently: the plane
// normal as the smallest right-singular vector of the centred wrist/index-MCP/middle-MCP
// points (Eigen's SVD), x = p0 - p9 without its normal part, z = x cross n flipped with n so
// that z points from the middle toward the index MCP; keypoints = (p - p0) . [x n z] . M.

#include <Eigen/Dense>
#include <cmath>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/wrist_frame.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

Eigen::Vector3d v(const Point3& p) {
  return {p.x, p.y, p.z};
}

Eigen::Matrix3d mano(HandSide side) {
  Eigen::Matrix3d m;
  if (side == HandSide::kRight) {
    m << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  } else {
    m << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  }
  return m;
}

HandPoints reference(const HandPoints& world, HandSide side) {
  Eigen::Matrix3d pts;
  pts.row(0) = v(world[0]).transpose();
  pts.row(1) = v(world[5]).transpose();
  pts.row(2) = v(world[9]).transpose();
  const Eigen::Matrix3d centred = pts.rowwise() - pts.colwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(centred, Eigen::ComputeFullV);
  Eigen::Vector3d n = svd.matrixV().col(2);
  Eigen::Vector3d x = v(world[0]) - v(world[9]);
  x -= x.dot(n) * n;
  x.normalize();
  Eigen::Vector3d z = x.cross(n);
  if (z.dot(v(world[5]) - v(world[9])) < 0) {
    n = -n;
    z = -z;
  }
  Eigen::Matrix3d frame;
  frame << x, n, z;
  HandPoints out{};
  for (int i = 0; i < kHandLandmarks; ++i) {
    const Eigen::RowVector3d r = (v(world[i]) - v(world[0])).transpose() * frame * mano(side);
    out[i] = {static_cast<float>(r(0)), static_cast<float>(r(1)), static_cast<float>(r(2))};
  }
  return out;
}

// A plausible hand (metres, camera axes, y down) turned by a rotation and moved.
HandPoints sample_hand(const Eigen::Matrix3d& rot, const Eigen::Vector3d& offset) {
  HandPoints h{};
  for (int i = 0; i < kHandLandmarks; ++i) {
    const double finger = i == 0 ? 0 : (i - 1) / 4;
    const double joint = i == 0 ? 0 : (i - 1) % 4 + 1;
    const Eigen::Vector3d local(0.02 * (finger - 2) + 0.003 * joint * (finger - 2),
                                -0.03 - 0.022 * joint - (finger == 0 ? -0.02 : 0),
                                0.004 * joint * std::sin(finger + 1));
    const Eigen::Vector3d p = rot * (i == 0 ? Eigen::Vector3d::Zero() : local) + offset;
    h[i] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
  }
  return h;
}

}  // namespace

TEST_GROUP(WristFrame){};

TEST(WristFrame, HandWorkedFlatHand) {
  // Wrist at the origin, middle MCP 9 cm straight up (y down), index MCP 2 cm to its right:
  // x = (0, 1, 0); n = +-z of the camera; z = x cross n must point toward the index side (+x),
  // so n = (0, 0, 1), z = (1, 0, 0).
  HandPoints w{};
  w[5] = {0.02f, -0.085f, 0};
  w[9] = {0, -0.09f, 0};
  w[12] = {0.001f, -0.17f, 0.01f};
  HandPoints k{};
  CHECK(wrist_frame_keypoints(w, HandSide::kRight, k));
  // Middle MCP in [x n z] = (-0.09, 0, 0); times the right-hand M: (0, 0, 0.09).
  DOUBLES_EQUAL(0, k[9].x, 1e-6);
  DOUBLES_EQUAL(0, k[9].y, 1e-6);
  DOUBLES_EQUAL(0.09, k[9].z, 1e-6);
  // Index MCP: [x n z] = (-0.085, 0, 0.02) -> (0, 0.02, 0.085).
  DOUBLES_EQUAL(0, k[5].x, 1e-6);
  DOUBLES_EQUAL(0.02, k[5].y, 1e-6);
  DOUBLES_EQUAL(0.085, k[5].z, 1e-6);
  // Middle tip: [x n z] = (-0.17, 0.01, 0.001) -> (-0.01, 0.001, 0.17).
  DOUBLES_EQUAL(-0.01, k[12].x, 1e-6);
  DOUBLES_EQUAL(0.001, k[12].y, 1e-6);
  DOUBLES_EQUAL(0.17, k[12].z, 1e-6);
  DOUBLES_EQUAL(0, k[0].x, 0);
  // The left-hand M negates the n and z contributions to the first two outputs:
  // (0, -0.02, 0.085) for the index MCP.
  CHECK(wrist_frame_keypoints(w, HandSide::kLeft, k));
  DOUBLES_EQUAL(0, k[5].x, 1e-6);
  DOUBLES_EQUAL(-0.02, k[5].y, 1e-6);
  DOUBLES_EQUAL(0.085, k[5].z, 1e-6);
}

TEST(WristFrame, MatchesTheSvdRecipeInAnyPose) {
  const Eigen::Vector3d axes[] = {{0, 0, 1}, {1, 0.3, 0}, {0.2, -1, 0.5}, {-0.7, 0.1, 0.7}};
  for (const HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    for (int a = 0; a < 4; ++a) {
      for (const double angle : {0.0, 0.8, -2.1, 3.0}) {
        const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, axes[a].normalized()).matrix();
        const HandPoints world = sample_hand(rot, {0.01, -0.02, 0.03});
        HandPoints k{};
        CHECK(wrist_frame_keypoints(world, side, k));
        const HandPoints ref = reference(world, side);
        for (int i = 0; i < kHandLandmarks; ++i) {
          DOUBLES_EQUAL(ref[i].x, k[i].x, 1e-5);
          DOUBLES_EQUAL(ref[i].y, k[i].y, 1e-5);
          DOUBLES_EQUAL(ref[i].z, k[i].z, 1e-5);
          // A rotation: distances to the wrist are kept.
          DOUBLES_EQUAL((v(world[i]) - v(world[0])).norm(), v(k[i]).norm(), 1e-5);
        }
        // The frame does not depend on the pose: the same hand gives the same keypoints.
        const HandPoints upright = sample_hand(Eigen::Matrix3d::Identity(), {0, 0, 0});
        HandPoints k0{};
        CHECK(wrist_frame_keypoints(upright, side, k0));
        for (int i = 0; i < kHandLandmarks; ++i) {
          DOUBLES_EQUAL(k0[i].x, k[i].x, 1e-5);
          DOUBLES_EQUAL(k0[i].y, k[i].y, 1e-5);
          DOUBLES_EQUAL(k0[i].z, k[i].z, 1e-5);
        }
      }
    }
  }
}

TEST(WristFrame, DegenerateKnucklesAreRefused) {
  HandPoints w{};
  w[5] = {0, -0.05f, 0};
  w[9] = {0, -0.09f, 0};  // on one line with the wrist
  HandPoints k{};
  k[3].x = 42;
  CHECK_FALSE(wrist_frame_keypoints(w, HandSide::kRight, k));
  DOUBLES_EQUAL(42, k[3].x, 0);
  w[5] = {NAN, 0, 0};
  CHECK_FALSE(wrist_frame_keypoints(w, HandSide::kRight, k));
}

TEST(WristFrame, AllocatesNothing) {
  const HandPoints world = sample_hand(Eigen::Matrix3d::Identity(), {0, 0, 0});
  HandPoints k{};
  const ace::alloc::Scope scope;
  CHECK(wrist_frame_keypoints(world, HandSide::kRight, k));
  LONGS_EQUAL(0, scope.allocations());
}
