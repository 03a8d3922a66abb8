#include "app/run/web_scene.hpp"

#include "app/run/json_out.hpp"
#include "app/run/motion_stage.hpp"
#include "app/run/pipeline.hpp"

namespace ace::app {

Status WebScene::attach(Pipeline& pipeline) {
  const RunConfig& config = pipeline.config();
  for (int r = 0; r < 2; ++r) {
    if (pipeline.robot_stage(r) == nullptr) continue;
    Arm& arm = arms_[static_cast<std::size_t>(r)];
    const RobotArmSettings& settings = config.arm[r];
    // The IK's model and tip; the time bound only matters to solve(), which this never calls.
    if (Status s = make_arm_solver(settings.model, settings.tip, kNanosPerMilli, arm.kinematics);
        !s) {
      return std::move(s).context(std::string("console: robot.") + (r == 0 ? "left" : "right"));
    }
    arm.base = arm_base_pose(settings);
    arm.states = pipeline.enable_console_state_channel(r);
  }
  targets_ = pipeline.enable_target_channel();
  if (targets_ == nullptr) return Status::error("console: the pipeline has no motion stage");
  return Status::ok();
}

void WebScene::append_json(std::string& out) {
  using json_out::field;
  using json_out::key;
  if (targets_ == nullptr) return;
  (void)targets_->read_new(target_);
  key(out, "scene");
  out += "{\"frame\":\"robot root\",\"arms\":[";
  for (int r = 0; r < 2; ++r) {
    Arm& arm = arms_[static_cast<std::size_t>(r)];
    if (!arm.kinematics) continue;
    const bool measured = arm.states->read_new(arm.last) || arm.states->has_read();
    if (out.back() != '[') out += ',';
    out += '{';
    field(out, "arm", std::string(r == 0 ? "left" : "right"));
    field(out, "measured", measured);
    const int dof = arm.kinematics->dof();
    key(out, "joints");
    json_out::numbers(out, arm.last.arm.data(), measured ? dof : 0);
    // Base, every joint origin, the tip.
    std::array<Eigen::Vector3d, kMaxArmDof + 1> origins;
    key(out, "points");
    out += '[';
    if (measured && arm.kinematics->joint_origins(arm.last.arm.data(), origins.data())) {
      const Eigen::Vector3d base = arm.base.translation();
      json_out::numbers(out, base.data(), 3);
      for (int i = 0; i <= dof; ++i) {
        const Eigen::Vector3d p = arm.base * origins[static_cast<std::size_t>(i)];
        out += ',';
        json_out::numbers(out, p.data(), 3);
      }
    }
    out += ']';
    const TargetSnapshot::Arm& t = target_.arm[static_cast<std::size_t>(r)];
    key(out, "target");
    out += '{';
    field(out, "active", t.active);
    field(out, "outside_sphere", t.outside_sphere);
    key(out, "position");
    json_out::numbers(out, t.position.data(), 3);
    key(out, "rotation");
    json_out::numbers(out, t.rotation.data(), 9);
    out += '}';
    key(out, "sphere");
    out += '{';
    key(out, "center");
    json_out::numbers(out, t.sphere_center.data(), 3);
    field(out, "radius", t.sphere_radius);
    out += "}}";
  }
  out += "]}";
}

}  // namespace ace::app
