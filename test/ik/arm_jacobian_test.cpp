// Every arm's geometric Jacobian against central finite differences of its FK: linear rows from
// the tip position, angular rows from the rotation vector of R(q + h) R(q - h)^T / 2h.

#include "test/ik/ik_test_util.hpp"

using namespace ace;
using namespace ace::ik::test;

namespace {

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

template <int D>
void check_jacobian(const kinematics::Model<D>& model, std::uint64_t seed) {
  Uniform u(seed);
  kinematics::Data<D> data;
  typename kinematics::Model<D>::Jacobian j;
  const double h = 1e-6;
  for (int n = 0; n < 10; ++n) {
    const Eigen::Matrix<double, D, 1> q = random_config(model, u);
    CHECK(kinematics::jacobian(model, data, q, j));
    LONGS_EQUAL(D, static_cast<int>(j.cols()));
    for (int c = 0; c < D; ++c) {
      Eigen::Matrix<double, D, 1> plus = q, minus = q;
      plus[c] += h;
      minus[c] -= h;
      const Eigen::Isometry3d a = fk(model, plus), b = fk(model, minus);
      const Eigen::Vector3d v = (a.translation() - b.translation()) / (2 * h);
      const Eigen::Vector3d w = rotation_vector(a.linear() * b.linear().transpose()) / (2 * h);
      for (int r = 0; r < 3; ++r) {
        DOUBLES_EQUAL(v[r], j(r, c), 1e-7);
        DOUBLES_EQUAL(w[r], j(3 + r, c), 1e-7);
      }
    }
  }
}

}  // namespace

TEST_GROUP(ArmJacobian){};

TEST(ArmJacobian, Xarm7) {
  check_jacobian(arms().xarm7, 11);
}
TEST(ArmJacobian, Panda) {
  check_jacobian(arms().panda, 12);
}
TEST(ArmJacobian, Gr1Left) {
  check_jacobian(arms().gr1_left, 13);
}
TEST(ArmJacobian, Gr1Right) {
  check_jacobian(arms().gr1_right, 14);
}
TEST(ArmJacobian, H1Left) {
  check_jacobian(arms().h1_left, 15);
}
TEST(ArmJacobian, H1Right) {
  check_jacobian(arms().h1_right, 16);
}
TEST(ArmJacobian, Z1) {
  check_jacobian(arms().z1, 17);
}
