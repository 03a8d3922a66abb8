#include "app/run/joint_names.hpp"

#include "pipeline/retarget/vector_retargeter.hpp"
#include "robots/kinematics/model.hpp"
#include "robots/kinematics/model_yaml.hpp"

namespace ace::app {

std::vector<std::string> arm_joint_names(const RobotArmSettings& a, int dof) {
  std::vector<std::string> names;
  kinematics::ModelSpec spec;
  kinematics::BuildOptions options;
  options.tip = a.tip;
  kinematics::Model<8> model;
  if (kinematics::load_model_file(a.model, spec) && model.build(spec, options)) {
    for (int i = 0; i < model.dof() && i < dof; ++i) names.push_back(model.joint_name(i));
  }
  while (static_cast<int>(names.size()) < dof)
    names.push_back("joint_" + std::to_string(names.size() + 1));
  return names;
}

std::vector<std::string> hand_joint_names(const RobotArmSettings& a, int side, int count) {
  std::vector<std::string> names;
  if (a.end_effector == EndEffector::gripper) names.push_back("gripper");
  if (a.end_effector == EndEffector::ability_hand || a.end_effector == EndEffector::inspire_hand) {
    const retarget::Side s = side == 0 ? retarget::Side::kLeft : retarget::Side::kRight;
    retarget::VectorRetargeter probe;
    if (probe.configure(a.end_effector == EndEffector::ability_hand
                            ? retarget::ability_hand_config(s)
                            : retarget::inspire_hand_config(s))) {
      for (int j = 0; j < probe.dof() && j < count; ++j) names.push_back(probe.joint_name(j));
    }
  }
  while (static_cast<int>(names.size()) < count)
    names.push_back("hand_joint_" + std::to_string(names.size() + 1));
  return names;
}

// The xArm reports none for its Ability hands; the simulated robot, the H1's Inspire hands (on
// CAN/serial or through rt/inspire/state over DDS) and the Z1 gripper report theirs.
bool hand_measured(const RunConfig& config, int side) {
  switch (config.backend) {
    case BackendKind::xarm:
    case BackendKind::xarm_mock:
      return false;
    case BackendKind::h1_can:
      return !config.arm[side].h1.hand_device.empty();
    case BackendKind::h1_dds:
      return config.arm[side].end_effector == EndEffector::inspire_hand;
    case BackendKind::sim:
    case BackendKind::b1z1_udp:
      return true;
  }
  return false;
}

}  // namespace ace::app
