#include "pipeline/mapping/mapping_config.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace ace::mapping {

namespace {

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Status fail(const std::string& key, const std::string& what) {
  return Status::error("mapping key '" + key + "' " + what);
}

bool is_rotation(const Eigen::Matrix3d& r) {
  return r.allFinite() && (r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         std::abs(r.determinant() - 1.0) < 1e-6;
}

Status check_filter(const FilterConfig& f, const std::string& p) {
  switch (f.kind) {
    case FilterKind::none:
      return Status::ok();
    case FilterKind::exponential:
      if (!(f.alpha > 0.0 && f.alpha <= 1.0))
        return fail(p + "filter.alpha", "must lie in (0, 1] (got " + fmt(f.alpha) + ")");
      return Status::ok();
    case FilterKind::one_euro:
      if (!(f.min_cutoff > 0.0 && std::isfinite(f.min_cutoff)))
        return fail(p + "filter.min_cutoff", "must be > 0 Hz (got " + fmt(f.min_cutoff) + ")");
      if (!(f.d_cutoff > 0.0 && std::isfinite(f.d_cutoff)))
        return fail(p + "filter.d_cutoff", "must be > 0 Hz (got " + fmt(f.d_cutoff) + ")");
      if (!(f.beta >= 0.0 && std::isfinite(f.beta)))
        return fail(p + "filter.beta", "must be >= 0 (got " + fmt(f.beta) + ")");
      if (!(f.beta_rotation >= 0.0 && std::isfinite(f.beta_rotation)))
        return fail(p + "filter.beta_rotation", "must be >= 0 (got " + fmt(f.beta_rotation) + ")");
      return Status::ok();
  }
  return fail(p + "filter.kind", "is not a known filter");
}

Status check_gripper(const GripperConfig& g, const std::string& p) {
  if (!(g.closed_distance >= 0.0 && std::isfinite(g.closed_distance)))
    return fail(p + "gripper.closed_distance",
                "must be a distance >= 0 m (got " + fmt(g.closed_distance) + ")");
  if (!(g.open_distance > g.closed_distance && std::isfinite(g.open_distance)))
    return fail(p + "gripper.open_distance",
                "must be greater than gripper.closed_distance (got " + fmt(g.open_distance) + ")");
  if (!(g.hysteresis >= 0.0 && g.hysteresis < g.open_distance - g.closed_distance))
    return fail(p + "gripper.hysteresis",
                "must lie in [0, open_distance - closed_distance) (got " + fmt(g.hysteresis) + ")");
  return Status::ok();
}

Eigen::Vector3d mirrored(const Eigen::Vector3d& v, Mode mode) {
  return mode == Mode::mirror ? Eigen::Vector3d(-v.x(), -v.y(), v.z()) : v;
}

}  // namespace

Status validate(const ArmMappingConfig& a, const char* side) {
  const std::string p = std::string(side) + ".";
  if (!a.initial_position.allFinite())
    return fail(p + "wrist_init_pos", "must be finite (got " + fmt(a.initial_position) + ")");
  if (!is_rotation(a.initial_rotation))
    return fail(p + "wrist_init_rot", "must be a rotation matrix (orthonormal, det +1)");
  if (!(a.position_scale.allFinite() && (a.position_scale.array() > 0.0).all()))
    return fail(p + "pos_scale", "must be > 0 on every axis (got " + fmt(a.position_scale) + ")");
  static const char* const kAxis[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(a.rotation_scale[i]) && a.rotation_scale[i] >= 0.0))
      return fail(p + kAxis[i] + "_scale", "must be >= 0 (got " + fmt(a.rotation_scale[i]) + ")");
    const double lo = a.rotation_min[i];
    const double hi = a.rotation_max[i];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi && lo >= -std::numbers::pi &&
          hi <= std::numbers::pi))
      return fail(p + kAxis[i] + "_limit",
                  "must be [min, max] with -pi <= min <= max <= pi (got [" + fmt(lo) + ", " +
                      fmt(hi) + "])");
    if (!(std::abs(a.rotation_offset_deg[i]) <= 180.0))
      return fail(p + kAxis[i] + "_offset",
                  "must lie in [-180, 180] deg (got " + fmt(a.rotation_offset_deg[i]) + ")");
  }
  static const char* const kPos[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (std::isnan(a.position_min[i]) || std::isnan(a.position_max[i]) ||
        a.position_min[i] > a.position_max[i])
      return fail(p + "position_limit." + kPos[i], "must be [min, max] with min <= max (got [" +
                                                       fmt(a.position_min[i]) + ", " +
                                                       fmt(a.position_max[i]) + "])");
  }
  if (!(a.workspace_radius > 0.0 && std::isfinite(a.workspace_radius)))
    return fail(p + "radius", "must be > 0 m (got " + fmt(a.workspace_radius) + ")");
  if (!a.workspace_center.allFinite())
    return fail(p + "center", "must be finite (got " + fmt(a.workspace_center) + ")");
  // Clamping to the box and then projecting onto the sphere satisfies both only when the
  // centre lies in the box (the segment centre -> clamped point stays in the box).
  for (int i = 0; i < 3; ++i) {
    if (a.workspace_center[i] < a.position_min[i] || a.workspace_center[i] > a.position_max[i])
      return fail(p + "center", "(" + fmt(a.workspace_center) +
                                    ") must lie inside position_limit." + kPos[i] + " [" +
                                    fmt(a.position_min[i]) + ", " + fmt(a.position_max[i]) + "]");
  }
  if (!a.contact_operator_point.allFinite() || !a.contact_target_point.allFinite())
    return fail(p + "contact_operator_point", "and contact_target_point must be finite");
  if (Status s = check_filter(a.filter, p); !s) return s;
  return check_gripper(a.gripper, p);
}

Status validate(const StartGestureConfig& s) {
  if (s.frames < 1) return fail("start.frames", "must be >= 1 (got " + fmt(s.frames) + ")");
  if (!(s.max_step_position > 0.0))
    return fail("start.max_step_position", "must be > 0 m (got " + fmt(s.max_step_position) + ")");
  if (!(s.max_step_rotation_deg > 0.0))
    return fail("start.max_step_rotation_deg",
                "must be > 0 deg (got " + fmt(s.max_step_rotation_deg) + ")");
  if (!(s.flat_min_rad >= 0.0 && s.flat_min_rad < s.flat_max_deg * std::numbers::pi / 180.0))
    return fail("start.flat_min_rad", "must lie in [0, flat_max_deg) (got " + fmt(s.flat_min_rad) +
                                          " rad, flat_max_deg " + fmt(s.flat_max_deg) + ")");
  if (!(s.flat_max_deg <= 90.0))
    return fail("start.flat_max_deg", "must be <= 90 deg (got " + fmt(s.flat_max_deg) + ")");
  return Status::ok();
}

Status validate(const MappingConfig& c) {
  if (c.mode != Mode::normal && c.mode != Mode::mirror && c.mode != Mode::bimanual)
    return fail("mode", "must be normal, mirror or bimanual");
  if (!c.left.enabled && !c.right.enabled)
    return fail("left.enabled", "and right.enabled are both false");
  if (c.mode == Mode::bimanual && !(c.left.enabled && c.right.enabled))
    return fail("mode", "bimanual needs both arms enabled");
  const ArmMappingConfig* arms[2] = {&c.left, &c.right};
  const char* names[2] = {"left", "right"};
  for (int i = 0; i < 2; ++i) {
    if (!arms[i]->enabled) continue;
    if (Status s = validate(*arms[i], names[i]); !s) return s;
    // The pose held before the start must itself be safe.
    const Eigen::Vector3d held = mirrored(arms[i]->initial_position, c.mode);
    const double d = (held - arms[i]->workspace_center).norm();
    if (d > arms[i]->workspace_radius)
      return fail(std::string(names[i]) + ".wrist_init_pos",
                  "lies " + fmt(d) + " m from center, outside radius " +
                      fmt(arms[i]->workspace_radius) + " (mode " + to_string(c.mode) + ")");
    if (c.mode == Mode::bimanual) {
      const double dc = (arms[i]->contact_target_point - arms[i]->workspace_center).norm();
      if (dc > arms[i]->workspace_radius)
        return fail(std::string(names[i]) + ".contact_target_point",
                    "(" + fmt(arms[i]->contact_target_point) + ") lies " + fmt(dc) +
                        " m from center, outside radius " + fmt(arms[i]->workspace_radius) +
                        ": the hands could never meet");
    }
    if ((held.array() < arms[i]->position_min.array()).any() ||
        (held.array() > arms[i]->position_max.array()).any())
      return fail(std::string(names[i]) + ".wrist_init_pos",
                  "(" + fmt(held) + " in the target frame) lies outside position_limit");
  }
  if (Status s = validate(c.start); !s) return s;
  if (c.hold_cycles < 0)
    return fail("hold_cycles", "must be >= 0 (got " + fmt(c.hold_cycles) + ")");
  if (c.ramp_cycles < 1)
    return fail("ramp_cycles", "must be >= 1 (got " + fmt(c.ramp_cycles) + ")");
  if (!is_rotation(c.robot_from_target))
    return fail("robot_from_target", "must be a rotation matrix (orthonormal, det +1)");
  return Status::ok();
}

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::normal:
      return "normal";
    case Mode::mirror:
      return "mirror";
    case Mode::bimanual:
      return "bimanual";
  }
  return "unknown";
}

namespace {

struct ReferenceArmValues {
  Eigen::Vector3d init;
  Eigen::Vector3d center;
  double radius;
};

struct ReferenceRobotValues {
  double pos_scale;
  double roll_offset_deg;
  double z_max;  // reference z clamp ceiling, or the sphere top where 0.3 contradicts it
  ReferenceArmValues normal[2];  // left, right
  ReferenceArmValues mirror[2];
};

ReferenceRobotValues values(ReferenceRobot robot) {
  using V = Eigen::Vector3d;
  switch (robot) {
    case ReferenceRobot::xarm_ability:
      return {1.5,
              -10.0,
              1.0,
              {{V(-0.4, 0.35, 0.2), V(-0.25, 0.35, 0.5), 0.5},
               {V(0.4, 0.35, 0.2), V(0.25, 0.35, 0.5), 0.5}},
              {{V(-0.4, -0.35, 0.2), V(0.25, 0.35, 0.5), 1.0},
               {V(0.4, -0.35, 0.2), V(-0.25, 0.35, 0.5), 1.0}}};
    case ReferenceRobot::franka_gripper:
      return {
          1.5,
          20.0,
          0.3,
          {{V(-0.5, 0.3, 0.3), V(-0.5, 0.3, 0.3), 0.3}, {V(0.5, 0.3, 0.3), V(0.5, 0.3, 0.3), 0.3}},
          {{V(-0.5, -0.4, 0.3), V(0.5, 0.4, 0.3), 0.3},
           {V(0.5, -0.4, 0.3), V(-0.5, 0.4, 0.3), 0.3}}};
    case ReferenceRobot::h1_inspire:
      return {1.5,
              20.0,
              0.95,
              {{V(-0.32, 0.1, 0.145), V(-0.33, 0.05, 0.45), 0.5},
               {V(0.32, 0.1, 0.145), V(0.33, 0.05, 0.45), 0.5}},
              {{V(-0.32, -0.1, 0.145), V(0.33, 0.05, 0.45), 0.5},
               {V(0.32, -0.1, 0.145), V(-0.33, 0.05, 0.45), 0.5}}};
    case ReferenceRobot::gr1_gripper:
      return {1.0,
              20.0,
              0.3,
              {{V(-0.2, 0.2, 0.0), V(-0.2, 0.15, 0.2), 0.23},
               {V(0.2, 0.2, 0.0), V(0.2, 0.15, 0.2), 0.23}},
              {{V(-0.2, -0.2, 0.0), V(0.2, 0.15, 0.2), 0.23},
               {V(0.2, -0.2, 0.0), V(-0.2, 0.15, 0.2), 0.23}}};
  }
  return values(ReferenceRobot::franka_gripper);
}

}  // namespace

ArmMappingConfig reference_arm(ReferenceRobot robot, Mode mode, Side side) {
  const ReferenceRobotValues v = values(robot);
  const int s = side == Side::left ? 0 : 1;
  const ReferenceArmValues& arm = mode == Mode::mirror ? v.mirror[s] : v.normal[s];
  ArmMappingConfig a;
  a.initial_position = arm.init;
  a.workspace_center = arm.center;
  a.workspace_radius = arm.radius;
  a.position_scale.setConstant(v.pos_scale);
  a.rotation_offset_deg = Eigen::Vector3d(v.roll_offset_deg, 0.0, 0.0);
  a.position_max.z() = v.z_max;
  // wrist_init_rot rows, the same for every robot.
  if (mode == Mode::mirror) {
    a.initial_rotation = side == Side::left
                             ? (Eigen::Matrix3d() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished()
                             : (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  } else {
    a.initial_rotation = side == Side::left
                             ? (Eigen::Matrix3d() << 0, 0, -1, 1, 0, 0, 0, -1, 0).finished()
                             : (Eigen::Matrix3d() << 0, 0, -1, -1, 0, 0, 0, 1, 0).finished();
  }
  // The reference has no bimanual mode: contact points stay unset (0) and must be measured.
  return a;
}

MappingConfig reference_config(ReferenceRobot robot, Mode mode) {
  MappingConfig c;
  c.mode = mode;
  c.left = reference_arm(robot, mode, Side::left);
  c.right = reference_arm(robot, mode, Side::right);
  return c;
}

}  // namespace ace::mapping
