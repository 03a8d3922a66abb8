// Configuration defaults (the reference's values) and validation messages naming the key.

#include "pipeline/mapping/mapping_config.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <string>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {
void check_rejected(const MappingConfig& c, const char* key) {
  const ace::Status s = validate(c);
  CHECK_FALSE(s.is_ok());
  if (s.message().find(key) == std::string::npos) FAIL(s.message().c_str());
}
}  // namespace

TEST_GROUP(MappingConfig){};

TEST(MappingConfig, DefaultsAreTheReferenceValuesAndValid) {
  const MappingConfig c;
  CHECK_TRUE(validate(c).is_ok());
  CHECK_TRUE(c.mode == Mode::normal);
  // server__franka_gripper.yml
  check_vec({-0.5, 0.3, 0.3}, c.left.initial_position, 0.0);
  check_vec({0.5, 0.3, 0.3}, c.right.workspace_center, 0.0);
  DOUBLES_EQUAL(0.3, c.right.workspace_radius, 0.0);
  check_vec({1.5, 1.5, 1.5}, c.left.position_scale, 0.0);
  check_vec({2.0, 2.0, 2.0}, c.left.rotation_scale, 0.0);
  check_vec({-3, -3, -3}, c.left.rotation_min, 0.0);
  check_vec({3, 3, 3}, c.left.rotation_max, 0.0);
  DOUBLES_EQUAL(20.0, c.left.rotation_offset_deg.x(), 0.0);
  DOUBLES_EQUAL(0.0, c.left.position_min.z(), 0.0);
  DOUBLES_EQUAL(0.3, c.left.position_max.z(), 0.0);
  check_mat(rows({0, 0, -1, 1, 0, 0, 0, -1, 0}), c.left.initial_rotation, 0.0);
  check_mat(rows({0, 0, -1, -1, 0, 0, 0, 1, 0}), c.right.initial_rotation, 0.0);
  check_mat(rows({0, 1, 0, -1, 0, 0, 0, 0, 1}), c.robot_from_target, 0.0);
  DOUBLES_EQUAL(0.5, c.left.filter.alpha, 0.0);
  DOUBLES_EQUAL(0.05, c.left.gripper.closed_distance, 0.0);
  DOUBLES_EQUAL(0.08, c.left.gripper.open_distance, 0.0);
  CHECK_EQUAL(50, c.start.frames);
  DOUBLES_EQUAL(15.0, c.start.flat_max_deg, 0.0);
}

TEST(MappingConfig, EveryReferenceConfigurationValidates) {
  const ReferenceRobot robots[4] = {ReferenceRobot::xarm_ability, ReferenceRobot::franka_gripper,
                                    ReferenceRobot::h1_inspire, ReferenceRobot::gr1_gripper};
  for (ReferenceRobot r : robots) {
    for (Mode m : {Mode::normal, Mode::mirror}) {
      const ace::Status s = validate(reference_config(r, m));
      if (!s) FAIL(s.message().c_str());
    }
  }
}

TEST(MappingConfig, ReferenceValuesMatchTheShippedFiles) {
  // server__h1_inspire_mirror.yml: left_wrist block.
  const MappingConfig h1m = reference_config(ReferenceRobot::h1_inspire, Mode::mirror);
  check_vec({-0.32, -0.1, 0.145}, h1m.left.initial_position, 0.0);
  check_vec({0.33, 0.05, 0.45}, h1m.left.workspace_center, 0.0);
  check_mat(rows({0, 0, 1, 1, 0, 0, 0, 1, 0}), h1m.left.initial_rotation, 0.0);
  // server__xarm_ability.yml
  const MappingConfig xa = reference_config(ReferenceRobot::xarm_ability, Mode::normal);
  DOUBLES_EQUAL(-10.0, xa.right.rotation_offset_deg.x(), 0.0);
  DOUBLES_EQUAL(0.5, xa.right.workspace_radius, 0.0);
  // server__gr1_gripper.yml: pos_scale 1, radius 0.23, z clamp kept.
  const MappingConfig gr = reference_config(ReferenceRobot::gr1_gripper, Mode::normal);
  check_vec({1, 1, 1}, gr.right.position_scale, 0.0);
  DOUBLES_EQUAL(0.23, gr.right.workspace_radius, 0.0);
  DOUBLES_EQUAL(0.3, gr.right.position_max.z(), 0.0);
}

TEST(MappingConfig, RejectionsNameTheKey) {
  MappingConfig c;
  c.left.workspace_radius = -1.0;
  check_rejected(c, "left.radius");

  c = MappingConfig();
  c.right.filter.alpha = 0.0;
  check_rejected(c, "right.filter.alpha");

  c = MappingConfig();
  c.right.filter.kind = FilterKind::one_euro;
  c.right.filter.min_cutoff = 0.0;
  check_rejected(c, "right.filter.min_cutoff");

  c = MappingConfig();
  c.left.position_min.z() = 0.5;
  check_rejected(c, "left.position_limit.z");

  c = MappingConfig();
  c.left.workspace_center.z() = 0.45;  // above the z limit 0.3
  check_rejected(c, "left.center");

  c = MappingConfig();
  c.left.initial_rotation(0, 0) = 2.0;
  check_rejected(c, "left.wrist_init_rot");

  c = MappingConfig();
  c.right.position_scale.y() = 0.0;
  check_rejected(c, "right.pos_scale");

  c = MappingConfig();
  c.left.rotation_scale.y() = -1.0;
  check_rejected(c, "left.pitch_scale");

  c = MappingConfig();
  c.right.rotation_min.z() = 1.0;
  c.right.rotation_max.z() = 0.5;
  check_rejected(c, "right.yaw_limit");

  c = MappingConfig();
  c.left.rotation_offset_deg.x() = 400.0;
  check_rejected(c, "left.roll_offset");

  c = MappingConfig();
  c.left.gripper.open_distance = 0.04;
  check_rejected(c, "left.gripper.open_distance");

  c = MappingConfig();
  c.right.initial_position = {0.5, 0.3, -0.2};  // outside the z limit
  check_rejected(c, "right.wrist_init_pos");

  c = MappingConfig();
  c.start.frames = 0;
  check_rejected(c, "start.frames");

  c = MappingConfig();
  c.ramp_cycles = 0;
  check_rejected(c, "ramp_cycles");

  c = MappingConfig();
  c.left.enabled = c.right.enabled = false;
  check_rejected(c, "enabled");
}

TEST(MappingConfig, BimanualNeedsReachableContactPoints) {
  MappingConfig c = reference_config(ReferenceRobot::h1_inspire, Mode::bimanual);
  check_rejected(c, "left.contact_target_point");  // unset (0, 0, 0) is out of reach
  c.left.contact_target_point = {-0.05, 0.05, 0.45};
  c.right.contact_target_point = {0.05, 0.05, 0.45};
  CHECK_TRUE(validate(c).is_ok());
  c.right.enabled = false;
  check_rejected(c, "bimanual");
}
