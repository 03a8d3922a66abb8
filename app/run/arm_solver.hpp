#pragma once
// One robot arm's kinematics for the control loop: the arm model, its FK and the IK solver,
// behind one interface whatever the arm's number of joints (4 to 7). make_arm_solver() loads
// and builds everything (allocates); solve() and fk() never allocate.

#include <Eigen/Geometry>

#include <memory>
#include <string>

#include "firmware_like/status.hpp"
#include "pipeline/ik/arm_ik.hpp"

namespace ace::app {

inline constexpr int kMaxArmDof = 7;

class ArmSolver {
 public:
  virtual ~ArmSolver() = default;
  virtual int dof() const noexcept = 0;
  // target: base_T_tip in the arm's base frame. seed and q_out hold dof() values.
  virtual ik::IkResult solve(const Eigen::Isometry3d& target, const double* seed,
                             double* q_out) noexcept = 0;
  virtual bool fk(const double* q, Eigen::Isometry3d& out) noexcept = 0;
  // The origin of every joint frame, base to tip, then the tip: dof() + 1 points in the base
  // frame. False for non-finite joints.
  virtual bool joint_origins(const double* q, Eigen::Vector3d* out) noexcept = 0;
  virtual double lower(int i) const noexcept = 0;
  virtual double upper(int i) const noexcept = 0;
  virtual double velocity_limit(int i) const noexcept = 0;
};

// Loads an ace-model/1 arm file and builds the chain to `tip` (empty: the first tip).
// `max_time` bounds each solve so that the control loop keeps its period.
Status make_arm_solver(const std::string& model_file, const std::string& tip, Nanos max_time,
                       std::unique_ptr<ArmSolver>& out);

}  // namespace ace::app
