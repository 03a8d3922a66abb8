#pragma once
// Helpers for the mapping tests: explicit elementary rotations (written out entry by entry,
// independent of the library's Euler code) and element-wise comparisons.

#include "pipeline/mapping/pose.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <initializer_list>

// CppUTest last: its leak-detector macros must not reach library headers.
#include <CppUTest/TestHarness.h>

namespace ace::mapping::test {

inline Eigen::Matrix3d rot_x(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
inline Eigen::Matrix3d rot_y(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
inline Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

inline Eigen::Matrix3d rows(std::initializer_list<double> v) {
  Eigen::Matrix3d r;
  auto it = v.begin();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = *it++;
  return r;
}

inline void check_vec(const Eigen::Vector3d& expected, const Eigen::Vector3d& actual,
                      double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(expected[i], actual[i], tol);
}

inline void check_mat(const Eigen::Matrix3d& expected, const Eigen::Matrix3d& actual,
                      double tol = 1e-12) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) DOUBLES_EQUAL(expected(i, j), actual(i, j), tol);
}

inline Pose pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Pose out;
  out.position = p;
  out.rotation = r;
  return out;
}

}  // namespace ace::mapping::test
