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
    point.revolute = true;
    point.link_count = point.model.joint_count();
    for (int i = 0; i < point.model.joint_count(); ++i) {
      const ChainModel::Joint& joint = point.model.joint(i);
      Link& link = point.links[static_cast<std::size_t>(i)];
      link.rotation = joint.rotation;
      link.translation = joint.translation;
      link.multiplier = joint.multiplier;
      link.offset = joint.offset;
      link.global = point.global[static_cast<std::size_t>(joint.variable)];
      link.prismatic = joint.prismatic;
      point.revolute = point.revolute && !joint.prismatic;
    }
    point.tip_translation = point.model.tip_translation();
    if (!pass(point, HandConfig::Zero(dof_))) {
      return Status::error(context + ": forward kinematics of frame '" + frames[p] + "' failed");
    }
    point.fixed_position = point.position;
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

bool HandKinematics::pass(Point& point, const HandConfig& q) const {
  // The running frame as plain scalars (column-major rotation), so it stays in registers.
  double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double x = 0.0, y = 0.0, z = 0.0;
  for (int i = 0; i < point.link_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Link& link = point.links[k];
    const double* f = link.rotation.data();
    const double* t = link.translation.data();
    const double value = link.multiplier * q[link.global] + link.offset;
    if (!std::isfinite(value)) return false;
    double g[9];   // r times the fixed rotation
    if (i == 0) {  // r is the identity
      x = t[0], y = t[1], z = t[2];
      for (int e = 0; e < 9; ++e) g[e] = f[e];
    } else {
      x += r[0] * t[0] + r[3] * t[1] + r[6] * t[2];
      y += r[1] * t[0] + r[4] * t[1] + r[7] * t[2];
      z += r[2] * t[0] + r[5] * t[1] + r[8] * t[2];
      for (int c = 0; c < 3; ++c) {
        g[3 * c + 0] = r[0] * f[3 * c] + r[3] * f[3 * c + 1] + r[6] * f[3 * c + 2];
        g[3 * c + 1] = r[1] * f[3 * c] + r[4] * f[3 * c + 1] + r[7] * f[3 * c + 2];
        g[3 * c + 2] = r[2] * f[3 * c] + r[5] * f[3 * c + 1] + r[8] * f[3 * c + 2];
      }
    }
    point.origin[k] = Eigen::Vector3d(x, y, z);
    point.axis[k] = Eigen::Vector3d(g[6], g[7], g[8]);
    if (link.prismatic) {
      x += value * g[6], y += value * g[7], z += value * g[8];
      for (int e = 0; e < 9; ++e) r[e] = g[e];
    } else {
      double sine = 0.0, cosine = 1.0;
      kinematics::fast_sincos(value, sine, cosine);
      for (int e = 0; e < 3; ++e) {
        r[e] = cosine * g[e] + sine * g[3 + e];
        r[3 + e] = cosine * g[3 + e] - sine * g[e];
        r[6 + e] = g[6 + e];
      }
    }
  }
  const double* t = point.tip_translation.data();
  point.position = Eigen::Vector3d(x + r[0] * t[0] + r[3] * t[1] + r[6] * t[2],
                                   y + r[1] * t[0] + r[4] * t[1] + r[7] * t[2],
                                   z + r[2] * t[0] + r[5] * t[1] + r[8] * t[2]);
  return true;
}

bool HandKinematics::evaluate_point(int p, const HandConfig& q, Eigen::Vector3d& position,
                                    PointJacobian* jacobian) {
  Point& point = points_[static_cast<std::size_t>(p)];
  if (point.link_count == 0) {  // the palm: computed once in build()
    position = point.fixed_position;
    if (jacobian != nullptr) jacobian->setZero(3, dof_);
    return true;
  }
  if (!pass(point, q)) return false;
  position = point.position;
  if (jacobian != nullptr) {
    jacobian->setZero(3, dof_);
    for (int i = 0; i < point.link_count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Link& link = point.links[k];
      if (link.prismatic) {
        jacobian->col(link.global) += link.multiplier * point.axis[k];
      } else {
        jacobian->col(link.global) +=
            link.multiplier * point.axis[k].cross(point.position - point.origin[k]);
      }
    }
  }
  return true;
}

bool HandKinematics::evaluate_point_along(int p, const HandConfig& q, int j,
                                          Eigen::Vector3d& position, Eigen::Vector3d& first,
                                          Eigen::Vector3d& second) {
  Point& point = points_[static_cast<std::size_t>(p)];
  first.setZero();
  second.setZero();
  if (point.link_count == 0) {
    position = point.fixed_position;
    return true;
  }
  if (!point.revolute || !pass(point, q)) return false;
  position = point.position;
  // d2p/dtheta_i dtheta_k = w_i x (w_k x (p - o_k)) for i before or equal to k.
  std::array<Eigen::Vector3d, kMaxChainJoints> lever{};
  for (int k = 0; k < point.link_count; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const Link& link = point.links[kk];
    if (link.global != j) continue;
    lever[kk] = link.multiplier * point.axis[kk].cross(point.position - point.origin[kk]);
    first += lever[kk];
    for (int i = 0; i <= k; ++i) {
      const auto ki = static_cast<std::size_t>(i);
      const Link& before = point.links[ki];
      if (before.global != j) continue;
      const Eigen::Vector3d s = before.multiplier * point.axis[ki].cross(lever[kk]);
      second += i == k ? s : 2.0 * s;
    }
  }
  return true;
}

bool HandKinematics::add_curvature(int p, const Eigen::Vector3d& c,
                                   const std::array<int, kMaxHandJoints>& local,
                                   JointSquare& hessian) const {
  const Point& point = points_[static_cast<std::size_t>(p)];
  if (!point.revolute) return false;
  const int count = point.link_count;
  // c . (w_i x (w_k x (p - o_k))) = (c x w_i) . (w_k x (p - o_k)): one cross product per
  // joint for each side, then a dot product per pair.
  std::array<Eigen::Vector3d, kMaxChainJoints> left{};
  std::array<Eigen::Vector3d, kMaxChainJoints> right{};
  std::array<int, kMaxChainJoints> index{};
  for (int i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Link& link = point.links[k];
    index[k] = local[static_cast<std::size_t>(link.global)];
    left[k] = link.multiplier * c.cross(point.axis[k]);
    right[k] = link.multiplier * point.axis[k].cross(point.position - point.origin[k]);
  }
  for (int i = 0; i < count; ++i) {
    const auto ki = static_cast<std::size_t>(i);
    const int a = index[ki];
    if (a < 0) continue;
    for (int k = i; k < count; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int b = index[kk];
      if (b < 0) continue;
      const double s = left[ki].dot(right[kk]);
      hessian(a, b) += s;
      if (k != i) hessian(b, a) += s;
    }
  }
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
