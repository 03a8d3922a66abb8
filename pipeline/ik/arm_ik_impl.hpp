#pragma once
// Definitions of ArmIk's member functions. Included only by the arm_ik_dof<N>.cpp files, which
// instantiate the solver for each arm size; everything else sees the declarations in arm_ik.hpp.

#include "pipeline/ik/arm_ik.hpp"

namespace ace::ik {

template <int Dof>
Status ArmIk<Dof>::configure(const Model& model, const IkParams& params) {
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

template <int Dof>
IkResult ArmIk<Dof>::solve(const Pose& target, const Config& seed, Config& q_out) {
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
    if (stuck && !done(current) && params_.restarts && result.iterations < params_.max_iterations) {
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

template <int Dof>
double ArmIk<Dof>::limit_velocity(const Config& q_previous, const Config& q_target, double period_s,
                                  Config& q_out, double velocity_scale) const {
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

template <int Dof>
void ArmIk<Dof>::evaluate(Eval& e) {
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

template <int Dof>
Eigen::Vector3d ArmIk<Dof>::rotation_log(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond quat(r);
  if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
  const Eigen::Vector3d v = quat.vec();
  const double n = v.norm();
  if (n < 1e-12) return 2.0 * v;
  return v * (2.0 * std::atan2(n, quat.w()) / n);
}

template <int Dof>
void ArmIk<Dof>::step(const Eval& e, double mu, Config& q_next) {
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

template <int Dof>
void ArmIk<Dof>::full_step(const Jac& j, const Eval& e, double mu, Config& dq) {
  const Jac jw = weight_.asDiagonal() * j;
  const Vec6 ew = weight_.cwiseProduct(e.error);
  Eigen::Matrix<double, 6, 6> a = jw * jw.transpose();
  const double lambda = mu * e.energy + params_.lambda0;
  const Vec6 y = damped_solve<6>(a, ew, lambda, singular_full_);
  dq = jw.transpose() * y;
}

template <int Dof>
void ArmIk<Dof>::hierarchical_step(const Jac& j, const Eval& e, double mu, Config& dq) {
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

template <int Dof>
template <int N>
void ArmIk<Dof>::factor_damped(const Eigen::Matrix<double, N, N>& a, double lambda,
                               double error_norm, Eigen::Matrix<double, N, 1>& vector,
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

template <int Dof>
template <int N>
Eigen::Matrix<double, N, 1> ArmIk<Dof>::damped_solve(const Eigen::Matrix<double, N, N>& a,
                                                     const Eigen::Matrix<double, N, 1>& rhs,
                                                     double lambda,
                                                     Eigen::Matrix<double, N, 1>& vector) {
  Eigen::LLT<Eigen::Matrix<double, N, N>> llt;
  factor_damped<N>(a, lambda, rhs.norm(), vector, llt);
  Eigen::Matrix<double, N, 1> y = llt.solve(rhs);
  if (!y.allFinite()) y.setZero();
  return y;
}

template <int Dof>
void ArmIk<Dof>::random_config(Config& q) {
  for (int i = 0; i < Dof; ++i) {
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 7;
    rng_ ^= rng_ << 17;
    const double u = static_cast<double>(rng_ >> 11) * (1.0 / 9007199254740992.0);
    q[i] = span_lower_[i] + u * (span_upper_[i] - span_lower_[i]);
  }
}

}  // namespace ace::ik
