#include "pipeline/retarget/vector_retargeter.hpp"

#include "firmware_like/clock.hpp"
#include "pipeline/kinematics/model_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ace::retarget {

namespace {

using Square =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxHandJoints, kMaxHandJoints>;

HandConfig clipped(const HandConfig& q, const HandConfig& lower, const HandConfig& upper) {
  return q.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace

Status VectorRetargeter::configure(const RetargetConfig& config) {
  kinematics::ModelSpec spec;
  if (Status s = kinematics::load_model_file(config.model_file, spec); !s) return s;
  return configure(spec, config);
}

Status VectorRetargeter::configure(const kinematics::ModelSpec& spec,
                                   const RetargetConfig& config) {
  const std::string context = "retargeting for '" + spec.name + "'";
  if (config.vectors.empty() || config.vectors.size() > static_cast<std::size_t>(kMaxVectors)) {
    return Status::error(context + ": between 1 and " + std::to_string(kMaxVectors) +
                         " vectors are supported");
  }
  if (!(config.scale > 0.0) || !std::isfinite(config.scale)) {
    return Status::error(context + ": scale must be finite and > 0");
  }
  if (!(config.huber_delta > 0.0) || !std::isfinite(config.huber_delta)) {
    return Status::error(context + ": huber_delta must be finite and > 0");
  }
  if (!(config.smoothness >= 0.0) || !std::isfinite(config.smoothness)) {
    return Status::error(context + ": smoothness must be finite and >= 0");
  }
  if (config.max_iterations < 1 || !(config.time_budget_us > 0.0)) {
    return Status::error(context + ": max_iterations and time_budget_us must be positive");
  }
  const PinchConfig& pinch = config.pinch;
  const std::size_t pinch_count = pinch.enabled ? pinch.pairs.size() : 0;
  if (config.vectors.size() + pinch_count > static_cast<std::size_t>(kMaxVectors)) {
    return Status::error(context + ": vectors plus pinch pairs must not exceed " +
                         std::to_string(kMaxVectors));
  }
  if (pinch.enabled) {
    if (pinch.pairs.empty()) return Status::error(context + ": pinch terms need pairs");
    if (!(pinch.project_distance > 0.0) || !(pinch.escape_distance >= pinch.project_distance) ||
        !std::isfinite(pinch.escape_distance)) {
      return Status::error(context + ": pinch distances need 0 < project <= escape");
    }
    if (!(pinch.eta >= 0.0) || !(pinch.projected_weight >= 0.0) || !(pinch.free_weight >= 0.0) ||
        !std::isfinite(pinch.eta + pinch.projected_weight + pinch.free_weight)) {
      return Status::error(context + ": pinch eta and weights must be finite and >= 0");
    }
  }
  std::vector<std::string> frames;
  auto frame_index = [&frames](const std::string& name) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (frames[i] == name) return static_cast<int>(i);
    }
    frames.push_back(name);
    return static_cast<int>(frames.size() - 1);
  };
  auto valid_keypoint = [](int k) { return k >= 0 && k < hand::kHandLandmarks; };
  vector_count_ = static_cast<int>(config.vectors.size());
  term_count_ = vector_count_ + static_cast<int>(pinch_count);
  for (int i = 0; i < term_count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    VectorPair pair;
    if (i < vector_count_) {
      pair = config.vectors[k];
      if (!(pair.weight >= 0.0) || !std::isfinite(pair.weight)) {
        return Status::error(context + ": vector " + std::to_string(i) +
                             ": weight must be finite and >= 0");
      }
    } else {
      const PinchPair& p = pinch.pairs[k - config.vectors.size()];
      pair = {p.robot_finger, p.robot_thumb, p.human_finger, p.human_thumb, pinch.free_weight};
    }
    if (!valid_keypoint(pair.human_origin) || !valid_keypoint(pair.human_task)) {
      return Status::error(context + ": term " + std::to_string(i) +
                           ": human keypoint indices must be in 0.." +
                           std::to_string(hand::kHandLandmarks - 1));
    }
    origin_point_[k] = frame_index(pair.robot_origin);
    task_point_[k] = frame_index(pair.robot_task);
    human_origin_[k] = pair.human_origin;
    human_task_[k] = pair.human_task;
    weights_[k] = pair.weight;
    pinched_[k] = false;
    targets_[k].setZero();
  }
  if (Status s = kinematics_.build(spec, frames, config.target_joints, config.respect_mimic_limits);
      !s) {
    return s;
  }
  config_ = config;
  for (PointJacobian& j : point_jacobians_) j.setZero(3, dof());
  for (Terms& t : terms_) {
    for (PointJacobian& j : t.jacobian) j.setZero(3, dof());
  }
  reset();
  return Status::ok();
}

void VectorRetargeter::reset() {
  q_prev_ = 0.5 * (lower() + upper());
  have_prev_ = false;
  pinched_.fill(false);
}

bool VectorRetargeter::set_targets(const hand::HandPoints& keypoints) {
  std::array<Eigen::Vector3d, kMaxVectors> human{};
  for (int i = 0; i < term_count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const hand::Point3& a = keypoints[static_cast<std::size_t>(human_origin_[k])];
    const hand::Point3& b = keypoints[static_cast<std::size_t>(human_task_[k])];
    human[k] = Eigen::Vector3d(double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z);
    if (!human[k].allFinite()) return false;  // nothing changes on bad input
  }
  const PinchConfig& pinch = config_.pinch;
  for (int i = 0; i < term_count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    targets_[k] = config_.scale * human[k];
    if (i < vector_count_) continue;
    // Hysteresis: engage below project_distance, release above escape_distance.
    const double distance = human[k].norm();
    bool& on = pinched_[k - static_cast<std::size_t>(vector_count_)];
    if (distance < pinch.project_distance) on = true;
    if (distance > pinch.escape_distance) on = false;
    weights_[k] = on ? pinch.projected_weight : pinch.free_weight;
    if (on) {
      targets_[k].setZero();
      if (distance > 0.0) targets_[k] = (pinch.eta / distance) * human[k];
    }
  }
  return true;
}

bool VectorRetargeter::evaluate(const HandConfig& q, const HandConfig& q_prev, bool with_jacobian,
                                Terms& t) {
  if (!kinematics_.evaluate(q, positions_.data(),
                            with_jacobian ? point_jacobians_.data() : nullptr)) {
    return false;
  }
  const double delta = config_.huber_delta;
  const double inv_n = 1.0 / term_count_;
  double sum = 0.0;
  for (int i = 0; i < term_count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto o = static_cast<std::size_t>(origin_point_[k]);
    const auto p = static_cast<std::size_t>(task_point_[k]);
    t.residual[k] = positions_[p] - positions_[o] - targets_[k];
    const double d = t.residual[k].norm();
    const double w = weights_[k] * inv_n;
    if (d < delta) {
      sum += w * (0.5 * d * d / delta);
      t.weight[k] = w / delta;
    } else {
      sum += w * (d - 0.5 * delta);
      t.weight[k] = w / d;
    }
    if (with_jacobian) t.jacobian[k] = point_jacobians_[p] - point_jacobians_[o];
  }
  t.value = sum + config_.smoothness * (q - q_prev).squaredNorm();
  return true;
}

double VectorRetargeter::objective(const HandConfig& q, const HandConfig& q_prev,
                                   HandConfig* gradient) {
  Terms& t = terms_[0];
  if (q_prev.size() != dof() || !evaluate(q, q_prev, gradient != nullptr, t)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (gradient != nullptr) {
    *gradient = 2.0 * config_.smoothness * (q - q_prev);
    for (int i = 0; i < term_count_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      gradient->noalias() += t.weight[k] * (t.jacobian[k].transpose() * t.residual[k]);
    }
  }
  return t.value;
}

bool VectorRetargeter::solve(const HandConfig& q_start, const HandConfig& q_prev,
                             HandConfig& q_out) {
  const Nanos started = monotonic_now();
  const auto budget = static_cast<Nanos>(config_.time_budget_us * 1000.0);
  stats_ = SolveStats{};
  const int n = dof();
  if (q_start.size() != n || q_prev.size() != n || !q_start.allFinite() || !q_prev.allFinite()) {
    stats_.stop = StopReason::kInvalidInput;
    return false;
  }
  const HandConfig& lo = lower();
  const HandConfig& hi = upper();
  const double lambda2 = 2.0 * config_.smoothness;

  HandConfig q = clipped(q_start, lo, hi);
  int current = 0;
  if (!evaluate(q, q_prev, true, terms_[0])) {
    stats_.stop = StopReason::kInvalidInput;
    return false;
  }
  stats_.evaluations = 1;
  double damping = -1.0;  // set from the first Hessian's scale
  StopReason stop = StopReason::kIterationCap;

  HandConfig gradient;
  Square hessian;
  Square reduced;
  HandConfig reduced_rhs;
  std::array<int, kMaxHandJoints> free_index{};
  Eigen::LLT<Square> llt(n);

  while (stats_.iterations < config_.max_iterations) {
    const Terms& t = terms_[static_cast<std::size_t>(current)];
    gradient = lambda2 * (q - q_prev);
    hessian = Square::Identity(n, n) * lambda2;
    for (int i = 0; i < term_count_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double w = t.weight[k];
      gradient.noalias() += w * (t.jacobian[k].transpose() * t.residual[k]);
      hessian.noalias() += w * (t.jacobian[k].transpose() * t.jacobian[k]);
    }
    // Joints on a bound with the gradient pushing outward stay there this iteration.
    int free_count = 0;
    double projected = 0.0;
    for (int j = 0; j < n; ++j) {
      const bool at_lower = q[j] <= lo[j] && gradient[j] > 0.0;
      const bool at_upper = q[j] >= hi[j] && gradient[j] < 0.0;
      if (at_lower || at_upper) continue;
      free_index[static_cast<std::size_t>(free_count++)] = j;
      projected = std::max(projected, std::abs(gradient[j]));
    }
    if (free_count == 0 || projected < config_.gradient_tolerance) {
      stop = StopReason::kConverged;
      break;
    }
    if (damping < 0.0) damping = 1e-4 * hessian.diagonal().maxCoeff();

    reduced.resize(free_count, free_count);
    reduced_rhs.resize(free_count);
    for (int a = 0; a < free_count; ++a) {
      const int ja = free_index[static_cast<std::size_t>(a)];
      reduced_rhs[a] = -gradient[ja];
      for (int b = 0; b < free_count; ++b) {
        reduced(a, b) = hessian(ja, free_index[static_cast<std::size_t>(b)]);
      }
    }
    bool accepted = false;
    bool tiny_step = false;
    while (stats_.iterations < config_.max_iterations) {
      ++stats_.iterations;
      Square damped = reduced;
      damped.diagonal().array() += damping;
      llt.compute(damped);
      if (llt.info() != Eigen::Success) {
        damping *= 10.0;
        continue;
      }
      const HandConfig step = llt.solve(reduced_rhs);
      HandConfig trial = q;
      for (int a = 0; a < free_count; ++a) {
        const int j = free_index[static_cast<std::size_t>(a)];
        trial[j] = std::clamp(q[j] + step[a], lo[j], hi[j]);
      }
      const double moved = (trial - q).cwiseAbs().maxCoeff();
      Terms& next = terms_[static_cast<std::size_t>(1 - current)];
      ++stats_.evaluations;
      if (evaluate(trial, q_prev, true, next) && next.value < t.value) {
        accepted = true;
        tiny_step =
            moved < config_.step_tolerance || t.value - next.value < config_.value_tolerance;
        q = trial;
        current = 1 - current;
        damping = std::max(damping * (1.0 / 3.0), 1e-12);
        break;
      }
      if (moved < config_.step_tolerance) {
        tiny_step = true;
        break;
      }
      damping *= 4.0;
      if (monotonic_now() - started > budget) break;
    }
    if (tiny_step) {
      stop = accepted ? StopReason::kConverged : StopReason::kNoDecrease;
      break;
    }
    if (monotonic_now() - started > budget) {
      stop = StopReason::kTimeCap;
      break;
    }
  }
  stats_.objective = terms_[static_cast<std::size_t>(current)].value;
  stats_.stop = stop;
  q_out = q;
  return true;
}

bool VectorRetargeter::retarget(const hand::HandPoints& keypoints, HandConfig& q_out) {
  const HandConfig anchor = q_prev_;  // mid-range before the first frame
  if (!set_targets(keypoints) || !solve(anchor, anchor, q_out)) {
    q_out = anchor;
    stats_.stop = StopReason::kInvalidInput;
    return false;
  }
  q_prev_ = q_out;
  have_prev_ = true;
  return true;
}

}  // namespace ace::retarget
