#pragma once
// A robot hand as a set of serial chains, one from the model's root link to each frame the
// retargeting objective uses (fingertips, the palm), sharing one global joint vector: the
// optimised (actuated) joints. Mimic joints stay inside the chains, so positions and
// Jacobians already include them. Built once; evaluate() and expand() never allocate.

#include "firmware_like/status.hpp"
#include "pipeline/kinematics/forward_kinematics.hpp"
#include "pipeline/kinematics/model.hpp"
#include "pipeline/kinematics/spec.hpp"

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ace::retarget {

inline constexpr int kMaxHandJoints = 8;      // optimised joints
inline constexpr int kMaxHandPoints = 12;     // distinct frames
inline constexpr int kMaxChainJoints = 8;     // movable joints on one root-to-frame chain
inline constexpr int kMaxHandAllJoints = 16;  // movable joints of the model, mimics included

using HandConfig = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHandJoints, 1>;
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxHandJoints>;
using FullConfig = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxHandAllJoints, 1>;

// A movable joint of the model as the optimised joints drive it: value = multiplier *
// q[leader] + offset (multiplier 1, offset 0 for the optimised joints themselves).
struct DrivenJoint {
  std::string name;
  int leader = 0;
  double multiplier = 1.0;
  double offset = 0.0;
  double lower = 0.0;  // the joint's own limits from the model file
  double upper = 0.0;
  bool mimic = false;
};

class HandKinematics {
 public:
  // frames: tip names of the model; joints: the global joint vector, by name. Every variable
  // of every chain must be one of the joints. With respect_mimic_limits each joint's box is
  // narrowed so that the mimic joints it drives stay within their own limits.
  Status build(const kinematics::ModelSpec& spec, const std::vector<std::string>& frames,
               const std::vector<std::string>& joints, bool respect_mimic_limits = true);

  int dof() const { return dof_; }
  int point_count() const { return point_count_; }
  const HandConfig& lower() const { return lower_; }
  const HandConfig& upper() const { return upper_; }
  const std::string& joint_name(int j) const { return joint_names_[static_cast<std::size_t>(j)]; }

  // Positions (root frame) of every frame and, when jacobians is non-null, their 3 x dof
  // linear Jacobians. False when q has the wrong size or is not finite.
  bool evaluate(const HandConfig& q, Eigen::Vector3d* positions, PointJacobian* jacobians);
  // The same for frame p alone (q is not checked here).
  bool evaluate_point(int p, const HandConfig& q, Eigen::Vector3d& position,
                      PointJacobian* jacobian);
  // Bit j set: optimised joint j moves frame p.
  std::uint32_t point_joints(int p) const { return points_[static_cast<std::size_t>(p)].mask; }

  // Every movable joint on the chains (optimised and mimic), in model-file order, and their
  // values for q: what a simulator or a URDF-driven viewer needs.
  int driven_count() const { return driven_count_; }
  const DrivenJoint& driven(int i) const { return driven_[static_cast<std::size_t>(i)]; }
  void expand(const HandConfig& q, FullConfig& values) const;

 private:
  using ChainModel = kinematics::Model<kMaxChainJoints>;
  struct Point {
    ChainModel model;
    kinematics::Data<kMaxChainJoints> data;
    ChainModel::Config q_local;
    ChainModel::Jacobian jacobian;
    std::array<int, kMaxChainJoints> global{};  // local variable -> global joint index
    std::uint32_t mask = 0;
  };
  std::array<Point, kMaxHandPoints> points_{};
  std::array<std::string, kMaxHandJoints> joint_names_{};
  std::array<DrivenJoint, kMaxHandAllJoints> driven_{};
  HandConfig lower_;
  HandConfig upper_;
  int dof_ = 0;
  int point_count_ = 0;
  int driven_count_ = 0;
};

}  // namespace ace::retarget
