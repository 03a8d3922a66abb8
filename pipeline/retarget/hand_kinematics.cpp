#include "pipeline/retarget/hand_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace ace::retarget {

Status HandKinematics::build(const kinematics::ModelSpec& spec,
                             const std::vector<std::string>& frames,
                             const std::vector<std::string>& joints, bool respect_mimic_limits) {
  const std::string context = "hand model '" + spec.name + "'";
  if (joints.empty() || joints.size() > static_cast<std::size_t>(kMaxHandJoints)) {
    return Status::error(context + ": between 1 and " + std::to_string(kMaxHandJoints) +
                         " optimised joints are supported, got " + std::to_string(joints.size()));
  }
  if (frames.empty() || frames.size() > static_cast<std::size_t>(kMaxHandPoints)) {
    return Status::error(context + ": between 1 and " + std::to_string(kMaxHandPoints) +
                         " frames are supported, got " + std::to_string(frames.size()));
  }
  dof_ = static_cast<int>(joints.size());
  point_count_ = static_cast<int>(frames.size());
  driven_count_ = 0;
  std::vector<int> driven_order;  // index of each driven joint in spec.joints
  lower_ = HandConfig::Constant(dof_, -INFINITY);
  upper_ = HandConfig::Constant(dof_, INFINITY);
  std::vector<bool> seen(joints.size(), false);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (std::size_t k = 0; k < j; ++k) {
      if (joints[k] == joints[j]) {
        return Status::error(context + ": joint '" + joints[j] + "' is listed twice");
      }
    }
    joint_names_[j] = joints[j];
  }
  for (std::size_t p = 0; p < frames.size(); ++p) {
    Point& point = points_[p];
    point.mask = 0;
    kinematics::BuildOptions options;
    options.tip = frames[p];
    if (Status s = point.model.build(spec, options); !s) return s;
    if (point.model.tip_name() != frames[p]) {
      return Status::error(context + ": no frame (tip) named '" + frames[p] + "'");
    }
    for (int v = 0; v < point.model.dof(); ++v) {
      int global = -1;
      for (int j = 0; j < dof_; ++j) {
        if (joint_names_[static_cast<std::size_t>(j)] == point.model.variable_name(v)) global = j;
      }
      if (global < 0) {
        return Status::error(context + ": joint '" + point.model.variable_name(v) +
                             "' moves frame '" + frames[p] +
                             "' but is not an optimised joint (mimic joints are not listed; "
                             "their leaders are)");
      }
      point.global[static_cast<std::size_t>(v)] = global;
      point.mask |= 1u << global;
      lower_[global] = point.model.lower()[v];
      upper_[global] = point.model.upper()[v];
      seen[static_cast<std::size_t>(global)] = true;
    }
    for (int i = 0; i < point.model.joint_count(); ++i) {
      const std::string& name = point.model.joint_name(i);
      bool known = false;
      for (int d = 0; d < driven_count_; ++d)
        known = known || driven_[static_cast<std::size_t>(d)].name == name;
      if (known) continue;
      if (driven_count_ == kMaxHandAllJoints) {
        return Status::error(context + ": more than " + std::to_string(kMaxHandAllJoints) +
                             " movable joints");
      }
      const auto js =
          std::find_if(spec.joints.begin(), spec.joints.end(),
                       [&name](const kinematics::JointSpec& j) { return j.name == name; });
      if (js == spec.joints.end()) {
        return Status::error(context + ": chain joint '" + name + "' is not in the model");
      }
      const ChainModel::Joint& cj = point.model.joint(i);
      DrivenJoint& d = driven_[static_cast<std::size_t>(driven_count_++)];
      d.name = name;
      d.leader = point.global[static_cast<std::size_t>(cj.variable)];
      d.multiplier = cj.multiplier;
      d.offset = cj.offset;
      d.lower = js->lower;
      d.upper = js->upper;
      d.mimic = js->has_mimic;
      driven_order.push_back(static_cast<int>(js - spec.joints.begin()));
    }
    point.q_local = ChainModel::Config::Zero(point.model.dof());
    point.jacobian = ChainModel::Jacobian::Zero(6, point.model.dof());
  }
  // Model-file order, so the expanded vector reads like the file.
  for (int a = 1; a < driven_count_; ++a) {
    for (int b = a; b > 0 && driven_order[static_cast<std::size_t>(b - 1)] >
                                 driven_order[static_cast<std::size_t>(b)];
         --b) {
      std::swap(driven_order[static_cast<std::size_t>(b - 1)],
                driven_order[static_cast<std::size_t>(b)]);
      std::swap(driven_[static_cast<std::size_t>(b - 1)], driven_[static_cast<std::size_t>(b)]);
    }
  }
  if (respect_mimic_limits) {
    for (int i = 0; i < driven_count_; ++i) {
      const DrivenJoint& d = driven_[static_cast<std::size_t>(i)];
      if (!d.mimic || d.multiplier == 0.0 || !std::isfinite(d.lower) || !std::isfinite(d.upper)) {
        continue;
      }
      double a = (d.lower - d.offset) / d.multiplier;
      double b = (d.upper - d.offset) / d.multiplier;
      if (a > b) std::swap(a, b);
      lower_[d.leader] = std::max(lower_[d.leader], a);
      upper_[d.leader] = std::min(upper_[d.leader], b);
      if (!(lower_[d.leader] <= upper_[d.leader])) {
        return Status::error(context + ": mimic joint '" + d.name + "' cannot stay within " +
                             "its limits for any value of '" +
                             joint_names_[static_cast<std::size_t>(d.leader)] + "'");
      }
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (!seen[j]) {
      return Status::error(context + ": joint '" + joints[j] + "' moves none of the frames");
    }
    if (!std::isfinite(lower_[static_cast<int>(j)]) ||
        !std::isfinite(upper_[static_cast<int>(j)])) {
      return Status::error(context + ": joint '" + joints[j] + "' needs finite limits");
    }
  }
  return Status::ok();
}

bool HandKinematics::evaluate(const HandConfig& q, Eigen::Vector3d* positions,
                              PointJacobian* jacobians) {
  if (q.size() != dof_ || !q.allFinite()) return false;
  for (int p = 0; p < point_count_; ++p) {
    if (!evaluate_point(p, q, positions[p], jacobians == nullptr ? nullptr : &jacobians[p])) {
      return false;
    }
  }
  return true;
}

bool HandKinematics::evaluate_point(int p, const HandConfig& q, Eigen::Vector3d& position,
                                    PointJacobian* jacobian) {
  Point& point = points_[static_cast<std::size_t>(p)];
  const int n = point.model.dof();
  for (int v = 0; v < n; ++v) point.q_local[v] = q[point.global[static_cast<std::size_t>(v)]];
  if (jacobian == nullptr) {
    if (!kinematics::forward_kinematics(point.model, point.data, point.q_local)) return false;
  } else {
    if (!kinematics::jacobian(point.model, point.data, point.q_local, point.jacobian)) {
      return false;
    }
    jacobian->setZero(3, dof_);
    for (int v = 0; v < n; ++v) {
      jacobian->col(point.global[static_cast<std::size_t>(v)]) += point.jacobian.col(v).head<3>();
    }
  }
  position = point.data.tip_position;
  return true;
}

void HandKinematics::expand(const HandConfig& q, FullConfig& values) const {
  values.resize(driven_count_);
  for (int i = 0; i < driven_count_; ++i) {
    const DrivenJoint& d = driven_[static_cast<std::size_t>(i)];
    values[i] = d.multiplier * q[d.leader] + d.offset;
  }
}

}  // namespace ace::retarget
