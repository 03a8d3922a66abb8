#pragma once
// Arm inverse kinematics: damped least squares (Levenberg-Marquardt) on the weighted pose error,
// with singularity-robust damping, joint limits enforced inside every step, iteration and time
// caps, random restarts for cold starts and a status. Templated on the chain's number of
// variables (4..7): every matrix is fixed-size, so solve() never allocates.
//
// Per iteration, with J the 6 x n geometric Jacobian (base frame) and W = diag(wp I3, wo I3):
//   e  = [p* - p; log(R* R^T)]             (position error, rotation vector; base frame)
//   E  = 1/2 |W e|^2
//   λ  = mu E + λs + λ0                      (Sugihara's error-scaled LM damping, plus a
//                                            singularity term from the manipulability)
//   λs = λmax (1 - w / w0)^2 for w < w0, w = sqrt(det(J^T W^2 J))   (Nakamura-Hanafusa)
//   dq = (Ĵ^T W^2 Ĵ + λ I)^-1 Ĵ^T W^2 e      (Ĵ: J with the columns of joints pinned at a limit
//                                            that the step would push further out set to 0)
//   q' = clamp(q + dq, lower, upper)         accepted if E(q') < E(q); else mu grows and retries.

#include "firmware_like/clock.hpp"
#include "pipeline/kinematics/forward_kinematics.hpp"
#include "pipeline/kinematics/model.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ace::ik {

enum class IkStatus {
  kConverged,    // within both tolerances
  kBestEffort,   // caps reached or no further progress; q is the best found, within limits
  kUnreachable,  // the best found still misses the target position by more than unreachable_m
  kInvalid,      // target or seed not finite / wrong size; q_out is the (clamped) seed or unchanged
};

const char* ik_status_name(IkStatus status);

struct IkParams {
  double position_tolerance = 1e-5;     // [m]
  double orientation_tolerance = 1e-4;  // [rad] (0.0057 deg)
  double position_weight = 1.0;         // [1/m]
  // [1/rad]. Seen against position_weight, 0.2 weighs 1 rad like 0.2 m. Arms with fewer than
  // 6 variables set this far lower (position first): see for_dof().
  double orientation_weight = 0.2;
  // When false, converged means the position tolerance alone (the orientation is still pulled
  // toward the target with orientation_weight).
  bool require_orientation = true;
  int max_iterations = 60;           // per solve, over all restarts
  int restart_after = 25;            // iterations without convergence before a random restart
  Nanos max_time = 0;                // 0: no time cap; else checked every iteration
  double mu = 1.0;                   // initial error-scaled damping factor
  double lambda0 = 1e-9;             // floor of the damping
  double lambda_max = 1e-2;          // singular damping at w = 0
  double manipulability_threshold = 1e-3;  // w0 (of the weighted Jacobian)
  double unreachable_m = 5e-3;       // position miss above which a non-converged result is unreachable

  // Defaults per arm size: with fewer than 6 variables a full pose is generally not reachable,
  // so position comes first and orientation is a weak secondary goal.
  static IkParams for_dof(int dof) {
    IkParams p;
    if (dof < 6) {
      p.orientation_weight = 0.01;
      p.require_orientation = false;
    }
    return p;
  }
};

struct IkResult {
  IkStatus status = IkStatus::kInvalid;
  int iterations = 0;
  int restarts = 0;
  double position_error = std::numeric_limits<double>::infinity();     // [m]
  double orientation_error = std::numeric_limits<double>::infinity();  // [rad]
};

template <int Dof>
class ArmIk {
  static_assert(Dof >= 4 && Dof <= 7, "arm chains have 4 to 7 variables");

 public:
  using Model = kinematics::Model<Dof>;
  using Config = Eigen::Matrix<double, Dof, 1>;
  using Pose = Eigen::Isometry3d;

  // The model must have exactly Dof variables (checked: returns false otherwise).
  bool configure(const Model& model, const IkParams& params) {
    if (model.dof() != Dof) return false;
    model_ = &model;
    params_ = params;
    lower_ = model.lower();
    upper_ = model.upper();
    for (int i = 0; i < Dof; ++i) {
      // Continuous joints: restarts sample one turn either side.
      span_lower_[i] = std::isfinite(lower_[i]) ? lower_[i] : -M_PI;
      span_upper_[i] = std::isfinite(upper_[i]) ? upper_[i] : M_PI;
    }
    return true;
  }

  const IkParams& params() const { return params_; }

  // Solves for target (base_T_tip) from seed (the last solution: warm start). q_out is always
  // finite and within the limits unless the status is kInvalid with a non-finite seed.
  IkResult solve(const Pose& target, const Config& seed, Config& q_out) {
    IkResult result;
    if (model_ == nullptr || !target.matrix().allFinite() || !seed.allFinite()) return result;
    const Nanos deadline = params_.max_time > 0 ? monotonic_now() + params_.max_time : 0;
    target_rotation_ = target.linear();
    target_position_ = target.translation();
    Eigen::Matrix<double, 6, 1> w;
    w << params_.position_weight, params_.position_weight, params_.position_weight,
        params_.orientation_weight, params_.orientation_weight, params_.orientation_weight;
    weight_sq_ = w.cwiseProduct(w);

    Config q = seed.cwiseMax(lower_).cwiseMin(upper_);
    Eval current;
    evaluate(q, current);
    Config best_q = q;
    Eval best = current;
    double mu = params_.mu;
    int since_restart = 0;

    while (!converged(current) && result.iterations < params_.max_iterations) {
      if (deadline != 0 && monotonic_now() >= deadline) break;
      ++result.iterations;
      ++since_restart;
      Config trial;
      step(q, current, mu, trial);
      Eval next;
      evaluate(trial, next);
      if (next.energy < current.energy) {
        q = trial;
        current = next;
        mu = std::max(mu * 0.5, 1e-6);
      } else {
        mu = std::min(mu * 4.0, 1e6);
      }
      if (current.energy < best.energy) {
        best = current;
        best_q = q;
      }
      const bool stuck = mu >= 1e6 || since_restart >= params_.restart_after;
      if (!converged(current) && stuck && result.iterations < params_.max_iterations) {
        random_config(q);
        evaluate(q, current);
        mu = params_.mu;
        since_restart = 0;
        ++result.restarts;
      }
    }
    if (current.energy < best.energy) {
      best = current;
      best_q = q;
    }
    q_out = best_q;
    result.position_error = best.position_error;
    result.orientation_error = best.orientation_error;
    if (converged(best)) {
      result.status = IkStatus::kConverged;
    } else if (best.position_error > params_.unreachable_m) {
      result.status = IkStatus::kUnreachable;
    } else {
      result.status = IkStatus::kBestEffort;
    }
    return result;
  }

  // Limits the step from q_previous to q_target so that no joint moves faster than its velocity
  // limit over period_s, scaling the whole step (keeping its direction in joint space).
  // velocity_scale (0, 1] derates every limit. Returns the applied scale (1: unchanged).
  double limit_velocity(const Config& q_previous, const Config& q_target, double period_s,
                        Config& q_out, double velocity_scale = 1.0) const {
    double scale = 1.0;
    const Config delta = q_target - q_previous;
    for (int i = 0; i < Dof; ++i) {
      const double max_step = model_->velocity_limit()[i] * velocity_scale * period_s;
      const double step = std::abs(delta[i]);
      if (step > max_step) scale = std::min(scale, max_step / step);
    }
    if (!(scale >= 0.0)) scale = 0.0;  // NaN step or bad period: hold still
    q_out = q_previous + scale * delta;
    return scale;
  }

  // Seed for restarts; fixed so runs are reproducible.
  void set_random_seed(std::uint64_t seed) { rng_ = seed != 0 ? seed : 0x9E3779B97F4A7C15ull; }

 private:
  struct Eval {
    Eigen::Matrix<double, 6, 1> error;
    Eigen::Matrix<double, 6, Dof> jacobian;
    double energy = std::numeric_limits<double>::infinity();
    double position_error = std::numeric_limits<double>::infinity();
    double orientation_error = std::numeric_limits<double>::infinity();
  };

  bool converged(const Eval& e) const {
    return e.position_error <= params_.position_tolerance &&
           (!params_.require_orientation || e.orientation_error <= params_.orientation_tolerance);
  }

  void evaluate(const Config& q, Eval& out) {
    kinematics::jacobian(*model_, data_, q, jacobian_);
    out.jacobian = jacobian_;
    out.error.template head<3>() = target_position_ - data_.tip_position;
    const Eigen::Matrix3d r = target_rotation_ * data_.tip_rotation.transpose();
    const Eigen::AngleAxisd aa(r);
    out.error.template tail<3>() = aa.angle() * aa.axis();
    out.position_error = out.error.template head<3>().norm();
    out.orientation_error = std::abs(aa.angle());
    out.energy = 0.5 * out.error.dot(weight_sq_.cwiseProduct(out.error));
    if (!std::isfinite(out.energy)) out.energy = std::numeric_limits<double>::infinity();
  }

  void step(const Config& q, const Eval& e, double mu, Config& trial) const {
    const Eigen::Matrix<double, 6, Dof> wj = weight_sq_.asDiagonal() * e.jacobian;
    Eigen::Matrix<double, Dof, Dof> jtj = e.jacobian.transpose() * wj;
    Config g = wj.transpose() * e.error;
    // Manipulability of the weighted Jacobian: det(J^T W^2 J) = w^2.
    const double w = std::sqrt(std::max(0.0, jtj.determinant()));
    double lambda = mu * e.energy + params_.lambda0;
    if (w < params_.manipulability_threshold) {
      const double r = 1.0 - w / params_.manipulability_threshold;
      lambda += params_.lambda_max * r * r;
    }
    Config dq = solve_damped(jtj, g, lambda);
    // A joint at its limit that the step pushes outward is taken out of this step, so the other
    // joints carry the motion instead of the clamp throwing it away.
    bool pinned = false;
    for (int i = 0; i < Dof; ++i) {
      const bool out_low = q[i] <= lower_[i] && dq[i] < 0;
      const bool out_high = q[i] >= upper_[i] && dq[i] > 0;
      if (out_low || out_high) {
        jtj.row(i).setZero();
        jtj.col(i).setZero();
        g[i] = 0;
        pinned = true;
      }
    }
    if (pinned) dq = solve_damped(jtj, g, lambda);
    trial = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
  }

  static Config solve_damped(const Eigen::Matrix<double, Dof, Dof>& jtj, const Config& g,
                             double lambda) {
    Eigen::Matrix<double, Dof, Dof> a = jtj;
    a.diagonal().array() += lambda;
    Config dq = a.ldlt().solve(g);
    if (!dq.allFinite()) dq.setZero();
    return dq;
  }

  void random_config(Config& q) {
    for (int i = 0; i < Dof; ++i) {
      rng_ ^= rng_ << 13;
      rng_ ^= rng_ >> 7;
      rng_ ^= rng_ << 17;
      const double u = static_cast<double>(rng_ >> 11) * (1.0 / 9007199254740992.0);
      q[i] = span_lower_[i] + u * (span_upper_[i] - span_lower_[i]);
    }
  }

  const Model* model_ = nullptr;
  IkParams params_;
  Config lower_ = Config::Zero();
  Config upper_ = Config::Zero();
  Config span_lower_ = Config::Zero();
  Config span_upper_ = Config::Zero();
  Eigen::Matrix<double, 6, 1> weight_sq_ = Eigen::Matrix<double, 6, 1>::Ones();
  Eigen::Matrix3d target_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d target_position_ = Eigen::Vector3d::Zero();
  kinematics::Data<Dof> data_;
  typename Model::Jacobian jacobian_;
  std::uint64_t rng_ = 0x9E3779B97F4A7C15ull;
};

}  // namespace ace::ik
