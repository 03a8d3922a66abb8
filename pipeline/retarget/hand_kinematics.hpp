#pragma once
// A robot hand as a set of serial chains, one from the model's root link to each frame the
// retargeting objective uses (fingertips, the palm), sharing one global joint vector: the
// optimised (actuated) joints. Mimic joints stay inside the chains, so positions and
// Jacobians already include them. Built once; evaluate() never allocates.

#include "firmware_like/status.hpp"
#include "pipeline/kinematics/forward_kinematics.hpp"
#include "pipeline/kinematics/model.hpp"
#include "pipeline/kinematics/spec.hpp"

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

namespace ace::retarget {

inline constexpr int kMaxHandJoints = 8;   // optimised joints
inline constexpr int kMaxHandPoints = 12;  // distinct frames
inline constexpr int kMaxChainJoints = 8;  // movable joints on one root-to-frame chain

using HandConfig = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHandJoints, 1>;
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxHandJoints>;

class HandKinematics {
 public:
  // frames: tip names of the model; joints: the global joint vector, by name. Every variable
  // of every chain must be one of the joints.
  Status build(const kinematics::ModelSpec& spec, const std::vector<std::string>& frames,
               const std::vector<std::string>& joints);

  int dof() const { return dof_; }
  int point_count() const { return point_count_; }
  const HandConfig& lower() const { return lower_; }
  const HandConfig& upper() const { return upper_; }
  const std::string& joint_name(int j) const { return joint_names_[static_cast<std::size_t>(j)]; }

  // Positions (root frame) of every frame and, when jacobians is non-null, their 3 x dof
  // linear Jacobians. False when q has the wrong size or is not finite.
  bool evaluate(const HandConfig& q, Eigen::Vector3d* positions, PointJacobian* jacobians);

 private:
  using ChainModel = kinematics::Model<kMaxChainJoints>;
  struct Point {
    ChainModel model;
    kinematics::Data<kMaxChainJoints> data;
    ChainModel::Config q_local;
    ChainModel::Jacobian jacobian;
    std::array<int, kMaxChainJoints> global{};  // local variable -> global joint index
  };
  std::array<Point, kMaxHandPoints> points_{};
  std::array<std::string, kMaxHandJoints> joint_names_{};
  HandConfig lower_;
  HandConfig upper_;
  int dof_ = 0;
  int point_count_ = 0;
};

}  // namespace ace::retarget
