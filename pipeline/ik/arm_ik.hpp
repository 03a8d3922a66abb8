#pragma once
// Arm inverse kinematics: Levenberg-Marquardt (damped least squares) on the pose error, with
// error-scaled damping plus singularity damping from an estimate of the smallest singular value,
// joint limits enforced inside every step (active set), a step-size limit, iteration and time
// caps, random restarts for cold starts, a status and joint-velocity limiting of the output.
// Templated on the chain's number of variables (4..7): every matrix is fixed-size, so solve()
// never allocates. The algorithm and its parameters are described in docs/ik.md.
//
// Two task formulations:
//  - full pose (6 or more variables): one weighted task e = W [p* - p; log(R* R^T)], solved in
//    task space, dq = Jw^T (Jw Jw^T + λ I6)^-1 e with Jw = W J;
//  - position first (fewer than 6 variables, e.g. H1's 4-DoF arm): the position task is solved
//    first, dq1 = Jp^T (Jp Jp^T + λp I3)^-1 ep, and the orientation task only in what is left,
//    dq2 = (Jo N)^T ((Jo N)(Jo N)^T + λo I3)^-1 (eo - Jo dq1), N = I - Jp^T (Jp Jp^T + λp I3)^-1
//    Jp.
// Damping per task: λ = mu E + λ0, E = |e|^2 / 2 (Sugihara's error-scaled LM damping),
// plus λs = λmax (1 - σ^2/ε^2) min(1, |e|/e_s) along the smallest singular direction when the
// smallest singular value σ of the task Jacobian is below ε (Maciejewski-Klein numerical
// filtering, Chiaverini's damping law). mu halves on an accepted step and grows 4x on a rejected
// one.

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "pipeline/kinematics/forward_kinematics.hpp"
#include "pipeline/kinematics/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace ace::ik {

enum class IkStatus {
  kConverged,    // within the tolerances
  kBestEffort,   // a cap was reached or progress stopped; q is the best found, within limits
  kUnreachable,  // the best found still misses the target position by more than unreachable_m;
                 // q is that best-effort solution (closest found, within limits)
  kInvalid,      // target or seed not finite, or solver not configured; q_out is untouched
};

const char* ik_status_name(IkStatus status);

struct IkParams {
  double position_tolerance = 1e-5;     // [m]
  double orientation_tolerance = 1e-4;  // [rad] (0.0057 deg)
  double position_weight = 1.0;         // [1/m]
  // [1/rad]. Against position_weight, 0.2 weighs 1 rad like 0.2 m (full-pose formulation).
  double orientation_weight = 0.2;
  // Position first (the hierarchical formulation); for_dof() sets it below 6 variables. Then
  // converged means the position tolerance; orientation is optimised in the position task's null
  // space and reported.
  bool position_first = false;
  int max_iterations = 100;            // per solve, over all restarts
  int restart_after = 20;              // iterations from one start before a random restart
  Nanos max_time = 0;                  // 0: no time cap; else checked every iteration
  double max_step = 0.5;               // [rad] or [m]: largest joint change per iteration
  double mu = 1.0;                     // initial error-scaled damping factor
  double lambda0 = 1e-10;              // damping floor
  double lambda_max = 1e-4;            // singularity damping at σ = 0
  double singular_threshold = 0.01;    // ε, smallest weighted singular value below which λs acts
  double singular_error_scale = 0.01;  // task error (weighted) below which λs scales down
  double unreachable_m = 5e-3;         // position miss above which a result is unreachable
  bool restarts = true;                // random restarts when stuck (cold starts need them)

  // Defaults per arm size: with fewer than 6 variables a full pose is generally not reachable,
  // so the position comes first.
  static IkParams for_dof(int dof) {
    IkParams p;
    p.position_first = dof < 6;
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

  // Set-up: the model must have exactly Dof variables and stay alive while this solver is used.
  Status configure(const Model& model, const IkParams& params) {
    if (model.dof() != Dof) {
      return Status::error("ik: model '" + model.name() + "' has " + std::to_string(model.dof()) +
                           " variables, this solver is built for " + std::to_string(Dof));
    }
    if (!(params.position_tolerance > 0) || !(params.orientation_tolerance > 0) ||
        !(params.position_weight > 0) || !(params.orientation_weight >= 0) ||
        params.max_iterations < 1 || params.restart_after < 1 || !(params.max_step > 0) ||
        !(params.mu > 0) || !(params.lambda0 > 0) || !(params.lambda_max >= 0) ||
        !(params.singular_threshold >= 0) || !(params.singular_error_scale > 0) ||
        !(params.unreachable_m > 0) || params.max_time < 0) {
      return Status::error(
          "ik: parameters out of range (tolerances, weights, steps and damping "
          "must be positive, iteration counts at least 1)");
    }
    model_ = &model;
    params_ = params;
    lower_ = model.lower();
    upper_ = model.upper();
    for (int i = 0; i < Dof; ++i) {
      // Continuous joints: restarts sample one turn either side.
      span_lower_[i] = std::isfinite(lower_[i]) ? lower_[i] : -M_PI;
      span_upper_[i] = std::isfinite(upper_[i]) ? upper_[i] : M_PI;
    }
    weight_ << params.position_weight, params.position_weight, params.position_weight,
        params.orientation_weight, params.orientation_weight, params.orientation_weight;
    return Status::ok();
  }

  const IkParams& params() const { return params_; }

  // Solves for target (base_T_tip) from seed (the last solution: warm start). Unless the status
  // is kInvalid, q_out is finite, within the limits and the best configuration found.
  IkResult solve(const Pose& target, const Config& seed, Config& q_out) {
    IkResult result;
    if (model_ == nullptr || !target.matrix().allFinite() || !seed.allFinite()) return result;
    const Nanos deadline = params_.max_time > 0 ? monotonic_now() + params_.max_time : 0;
    target_rotation_ = target.linear();
    target_position_ = target.translation();

    Eval current;
    current.q = seed.cwiseMax(lower_).cwiseMin(upper_);
    evaluate(current);
    Eval best = current;
    Eval trial;
    double mu = params_.mu;
    int since_restart = 0;
    int stalls = 0;

    while (!done(current) && result.iterations < params_.max_iterations) {
      if (deadline != 0 && monotonic_now() >= deadline) break;
      ++result.iterations;
      ++since_restart;
      step(current, mu, trial.q);
      evaluate(trial);
      if (better(trial, current)) {
        const double gain = rank(current) - rank(trial);
        stalls = gain < 1e-4 * rank(current) ? stalls + 1 : 0;
        current = trial;
        mu = std::max(mu * 0.5, 1e-8);
        if (rank(current) < rank(best)) best = current;
      } else {
        mu = std::min(mu * 4.0, 1e8);
        ++stalls;
      }
      const bool stuck = mu >= 1e8 || stalls >= 4 || since_restart >= params_.restart_after;
      if (stuck && params_.position_first && position_ok(current)) break;  // secondary goal done
      if (stuck && !done(current) && params_.restarts &&
          result.iterations < params_.max_iterations) {
        random_config(current.q);
        evaluate(current);
        if (rank(current) < rank(best)) best = current;
        mu = params_.mu;
        since_restart = 0;
        stalls = 0;
        ++result.restarts;
      }
    }
    q_out = best.q;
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
  // velocity_scale (0, 1] derates every limit. Returns the applied scale (1: unchanged; 0: a
  // non-finite input or period, q_out = q_previous).
  double limit_velocity(const Config& q_previous, const Config& q_target, double period_s,
                        Config& q_out, double velocity_scale = 1.0) const {
    double scale = 1.0;
    const Config delta = q_target - q_previous;
    for (int i = 0; i < Dof; ++i) {
      const double max_step = model_->velocity_limit()[i] * velocity_scale * period_s;
      const double step = std::abs(delta[i]);
      if (!(step <= max_step)) scale = step > 0 ? std::min(scale, max_step / step) : 0.0;
    }
    if (!(scale >= 0.0) || !std::isfinite(scale) || !delta.allFinite()) scale = 0.0;
    q_out = scale > 0.0 ? Config(q_previous + scale * delta) : q_previous;
    return scale;
  }

  // Seed for restarts; fixed by default so runs are reproducible.
  void set_random_seed(std::uint64_t seed) { rng_ = seed != 0 ? seed : 0x9E3779B97F4A7C15ull; }

 private:
  using Jac = Eigen::Matrix<double, 6, Dof>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  struct Eval {
    Config q = Config::Zero();
    Vec6 error = Vec6::Zero();  // [p* - p; log(R* R^T)], base frame, unweighted
    Jac jacobian = Jac::Zero();
    double energy = std::numeric_limits<double>::infinity();  // |W e|^2 / 2
    double position_error = std::numeric_limits<double>::infinity();
    double orientation_error = std::numeric_limits<double>::infinity();
  };

  bool position_ok(const Eval& e) const { return e.position_error <= params_.position_tolerance; }
  bool converged(const Eval& e) const {
    return position_ok(e) &&
           (params_.position_first || e.orientation_error <= params_.orientation_tolerance);
  }
  // Done iterating: converged, and in position-first mode also the orientation tolerance met
  // (otherwise the null-space orientation goal keeps iterating until it stalls).
  bool done(const Eval& e) const {
    return position_ok(e) && e.orientation_error <= params_.orientation_tolerance;
  }
  // Scalar merit: the weighted energy; position first ranks by position error until it is
  // within tolerance, then by orientation error.
  double rank(const Eval& e) const {
    if (!params_.position_first) return e.energy;
    return position_ok(e) ? e.orientation_error : 10.0 + e.position_error;
  }
  bool better(const Eval& trial, const Eval& current) const {
    if (!std::isfinite(trial.energy)) return false;
    if (!params_.position_first) return trial.energy < current.energy;
    if (trial.position_error < current.position_error &&
        !(position_ok(current) && trial.orientation_error > current.orientation_error)) {
      return true;
    }
    const double slack = std::max(current.position_error, 0.5 * params_.position_tolerance);
    return trial.position_error <= slack && trial.orientation_error < current.orientation_error;
  }

  void evaluate(Eval& e) {
    if (!kinematics::jacobian(*model_, data_, e.q, jacobian_)) {
      e.energy = std::numeric_limits<double>::infinity();
      return;
    }
    e.jacobian = jacobian_;
    e.error.template head<3>() = target_position_ - data_.tip_position;
    e.error.template tail<3>() = rotation_log(target_rotation_ * data_.tip_rotation.transpose());
    e.position_error = e.error.template head<3>().norm();
    e.orientation_error = e.error.template tail<3>().norm();
    e.energy = 0.5 * weight_.cwiseProduct(e.error).squaredNorm();
    if (!std::isfinite(e.energy)) e.energy = std::numeric_limits<double>::infinity();
  }

  // Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix, via its quaternion.
  static Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
    Eigen::Quaterniond quat(r);
    if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
    const Eigen::Vector3d v = quat.vec();
    const double n = v.norm();
    if (n < 1e-12) return 2.0 * v;
    return v * (2.0 * std::atan2(n, quat.w()) / n);
  }

  void step(const Eval& e, double mu, Config& q_next) {
    Config dq;
    bool pinned[Dof] = {};
    // First pass free; then joints at a limit that the step pushes further out are taken out
    // of the step, so the other joints carry the motion instead of the clamp discarding it.
    for (int pass = 0; pass < 2; ++pass) {
      Jac j = e.jacobian;
      for (int i = 0; i < Dof; ++i) {
        if (pinned[i]) j.col(i).setZero();
      }
      if (params_.position_first) {
        hierarchical_step(j, e, mu, dq);
      } else {
        full_step(j, e, mu, dq);
      }
      bool changed = false;
      for (int i = 0; i < Dof; ++i) {
        const bool out_low = e.q[i] <= lower_[i] && dq[i] < 0;
        const bool out_high = e.q[i] >= upper_[i] && dq[i] > 0;
        if ((out_low || out_high) && !pinned[i]) pinned[i] = changed = true;
      }
      if (!changed) break;
    }
    for (int i = 0; i < Dof; ++i) {
      if (pinned[i]) dq[i] = 0;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > params_.max_step) dq *= params_.max_step / largest;
    if (!dq.allFinite()) dq.setZero();
    q_next = (e.q + dq).cwiseMax(lower_).cwiseMin(upper_);
  }

  // Full pose: dq = Jw^T (Jw Jw^T + λ I6)^-1 W e.
  void full_step(const Jac& j, const Eval& e, double mu, Config& dq) {
    const Jac jw = weight_.asDiagonal() * j;
    const Vec6 ew = weight_.cwiseProduct(e.error);
    Eigen::Matrix<double, 6, 6> a = jw * jw.transpose();
    const double lambda = mu * e.energy + params_.lambda0;
    const Vec6 y = damped_solve<6>(a, ew, lambda, singular_full_);
    dq = jw.transpose() * y;
  }

  // Position first, orientation in the position task's (damped) null space.
  void hierarchical_step(const Jac& j, const Eval& e, double mu, Config& dq) {
    const Eigen::Matrix<double, 3, Dof> jp = j.template topRows<3>();
    const Eigen::Matrix<double, 3, Dof> jo = j.template bottomRows<3>();
    const Eigen::Vector3d ep = e.error.template head<3>();
    const Eigen::Vector3d eo = e.error.template tail<3>();
    const double lambda_p = mu * 0.5 * ep.squaredNorm() + params_.lambda0;
    Eigen::Matrix3d a = jp * jp.transpose();
    Eigen::LLT<Eigen::Matrix3d> llt;
    factor_damped<3>(a, lambda_p, ep.norm(), singular_position_, llt);
    const Config dq1 = jp.transpose() * llt.solve(ep);
    // N = I - Jp^T A^-1 Jp (A damped: N is the damped projector onto the null space).
    const Eigen::Matrix<double, Dof, Dof> n =
        Eigen::Matrix<double, Dof, Dof>::Identity() - jp.transpose() * llt.solve(jp);
    const Eigen::Matrix<double, 3, Dof> jon = jo * n;
    Eigen::Matrix3d b = jon * jon.transpose();
    const double lambda_o = mu * 0.5 * eo.squaredNorm() + params_.lambda0;
    const Eigen::Vector3d rhs = eo - jo * dq1;
    const Eigen::Vector3d y = damped_solve<3>(b, rhs, lambda_o, singular_orientation_);
    dq = dq1 + jon.transpose() * y;
  }

  // Factors a + λ I, plus singularity damping λs v v^T along the estimated smallest singular
  // direction v when its eigenvalue (σ^2 of the task Jacobian) is below ε^2 (numerical
  // filtering: the other directions keep their full step). λs is scaled down with the task
  // error below singular_error_scale, so it bounds the large steps a near-singular Jacobian
  // makes while leaving the final convergence quadratic. v comes from two steps of inverse
  // iteration on the factor needed for the solve anyway, started from the previous call's v.
  template <int N>
  void factor_damped(const Eigen::Matrix<double, N, N>& a, double lambda, double error_norm,
                     Eigen::Matrix<double, N, 1>& vector,
                     Eigen::LLT<Eigen::Matrix<double, N, N>>& llt) {
    Eigen::Matrix<double, N, N> damped = a;
    damped.diagonal().array() += lambda;
    llt.compute(damped);
    const double eps2 = params_.singular_threshold * params_.singular_threshold;
    if (eps2 <= 0 || params_.lambda_max <= 0) return;
    if (!(vector.squaredNorm() > 0.5) || !vector.allFinite()) {
      vector.setConstant(1.0 / std::sqrt(static_cast<double>(N)));
    }
    for (int k = 0; k < 2; ++k) {
      vector = llt.solve(vector);
      const double norm = vector.norm();
      if (!(norm > 0) || !std::isfinite(norm)) {
        vector.setConstant(1.0 / std::sqrt(static_cast<double>(N)));
        return;
      }
      vector /= norm;
    }
    const double sigma2 = vector.dot(a * vector);  // Rayleigh quotient of a: >= σ_min^2
    if (!(sigma2 < eps2)) return;
    const double scale = std::min(1.0, error_norm / params_.singular_error_scale);
    const double lambda_s = params_.lambda_max * (1.0 - std::max(sigma2, 0.0) / eps2) * scale;
    if (!(lambda_s > 0)) return;
    damped.noalias() += lambda_s * vector * vector.transpose();
    llt.compute(damped);
  }

  template <int N>
  Eigen::Matrix<double, N, 1> damped_solve(const Eigen::Matrix<double, N, N>& a,
                                           const Eigen::Matrix<double, N, 1>& rhs, double lambda,
                                           Eigen::Matrix<double, N, 1>& vector) {
    Eigen::LLT<Eigen::Matrix<double, N, N>> llt;
    factor_damped<N>(a, lambda, rhs.norm(), vector, llt);
    Eigen::Matrix<double, N, 1> y = llt.solve(rhs);
    if (!y.allFinite()) y.setZero();
    return y;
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
  Vec6 weight_ = Vec6::Ones();
  Eigen::Matrix3d target_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d target_position_ = Eigen::Vector3d::Zero();
  // Inverse-iteration vectors of the smallest singular direction, per task, kept across calls.
  Vec6 singular_full_ = Vec6::Zero();
  Eigen::Vector3d singular_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d singular_orientation_ = Eigen::Vector3d::Zero();
  kinematics::Data<Dof> data_;
  typename Model::Jacobian jacobian_;
  std::uint64_t rng_ = 0x9E3779B97F4A7C15ull;
};

}  // namespace ace::ik
