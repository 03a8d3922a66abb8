#include "hal/sim/mujoco_world.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#ifdef ACE_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace ace::sim {

#ifdef ACE_HAVE_MUJOCO

struct MujocoWorld::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::string xml;
  std::vector<kinematics::ChainJoint> joints;  // chain order = MJCF "j<i>"
  std::vector<int> qpos;                       // per chain joint
  std::vector<int> leader;                     // per variable: a chain joint that it drives
  std::vector<int> hand_qpos;
  int hand = 0;
  int arm_actuators = 0;

  ~Impl() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }
};

MujocoWorld::MujocoWorld() = default;
MujocoWorld::~MujocoWorld() = default;

Status MujocoWorld::load(const kinematics::Chain& chain, const MjcfOptions& options) {
  auto impl = std::make_unique<Impl>();
  if (Status s = build_mjcf(chain, options, impl->xml); !s) return s;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "arm.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(impl->xml.size())) != 0) {
    return Status::error("mujoco: cannot hold the model in memory");
  }
  const int f = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[f], impl->xml.data(), impl->xml.size());
  char error[1000] = "";
  impl->m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  // MuJoCo keeps the parsed XML of the last load for mj_saveLastXML; we never save it.
  mj_freeLastXML();
  if (impl->m == nullptr) {
    return Status::error("mujoco: model of '" + chain.model_name + "' does not load: " + error);
  }
  impl->d = mj_makeData(impl->m);
  impl->joints = chain.joints;
  impl->leader.assign(chain.variables.size(), -1);
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const int id = mj_name2id(impl->m, mjOBJ_JOINT, ("j" + std::to_string(i)).c_str());
    impl->qpos.push_back(impl->m->jnt_qposadr[id]);
    const auto v = static_cast<std::size_t>(chain.joints[i].variable);
    if (v < impl->leader.size() && impl->leader[v] < 0 && chain.joints[i].multiplier != 0.0) {
      impl->leader[v] = static_cast<int>(i);
    }
  }
  impl->hand = options.hand_joints;
  const auto add_hand = [&](const std::string& joint) {
    const int id = mj_name2id(impl->m, mjOBJ_JOINT, joint.c_str());
    impl->hand_qpos.push_back(impl->m->jnt_qposadr[id]);
  };
  if (impl->hand == 1) {
    add_hand("finger_l");
    add_hand("finger_r");
  } else {
    for (int k = 0; k < impl->hand; ++k) add_hand("h" + std::to_string(k));
  }
  impl->arm_actuators = static_cast<int>(chain.joints.size());
  mj_forward(impl->m, impl->d);
  impl_ = std::move(impl);
  return Status::ok();
}

bool MujocoWorld::loaded() const noexcept {
  return impl_ != nullptr;
}
int MujocoWorld::arm_variables() const noexcept {
  return impl_ ? static_cast<int>(impl_->leader.size()) : 0;
}
int MujocoWorld::hand_joints() const noexcept {
  return impl_ ? impl_->hand : 0;
}

namespace {

// One chain joint's value from the variables.
double joint_value(const kinematics::ChainJoint& j, std::span<const double> arm) noexcept {
  const auto v = static_cast<std::size_t>(j.variable);
  return v < arm.size() ? j.multiplier * arm[v] + j.offset : 0.0;
}

// Gripper fingers slide open; hand fingers curl as they close.
double hand_value(int hand, std::span<const double> values, std::size_t k) noexcept {
  const double open = std::clamp(values.empty() ? 1.0 : values[hand == 1 ? 0 : k], 0.0, 1.0);
  return hand == 1 ? open * kFingerTravel : (1.0 - open) * kFingerCurl;
}

}  // namespace

void MujocoWorld::set_pose(std::span<const double> arm, std::span<const double> hand) noexcept {
  if (!impl_) return;
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    impl_->d->qpos[impl_->qpos[i]] = joint_value(impl_->joints[i], arm);
  }
  for (std::size_t k = 0; k < impl_->hand_qpos.size(); ++k) {
    impl_->d->qpos[impl_->hand_qpos[k]] = hand_value(impl_->hand, hand, k);
  }
  mju_zero(impl_->d->qvel, impl_->m->nv);
  mj_forward(impl_->m, impl_->d);
}

void MujocoWorld::set_targets(std::span<const double> arm, std::span<const double> hand) noexcept {
  if (!impl_) return;
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    impl_->d->ctrl[i] = joint_value(impl_->joints[i], arm);
  }
  for (std::size_t k = 0; k < impl_->hand_qpos.size(); ++k) {
    impl_->d->ctrl[static_cast<std::size_t>(impl_->arm_actuators) + k] =
        hand_value(impl_->hand, hand, k);
  }
}

void MujocoWorld::step(int steps) noexcept {
  if (!impl_) return;
  for (int s = 0; s < steps; ++s) mj_step(impl_->m, impl_->d);
}

void MujocoWorld::arm_values(std::span<double> out) const noexcept {
  if (!impl_) return;
  for (std::size_t v = 0; v < out.size() && v < impl_->leader.size(); ++v) {
    const int i = impl_->leader[v];
    if (i < 0) continue;
    const kinematics::ChainJoint& j = impl_->joints[static_cast<std::size_t>(i)];
    out[v] = (impl_->d->qpos[impl_->qpos[static_cast<std::size_t>(i)]] - j.offset) / j.multiplier;
  }
}

double MujocoWorld::time() const noexcept {
  return impl_ ? impl_->d->time : 0.0;
}
const mjModel_* MujocoWorld::mj_model() const noexcept {
  return impl_ ? impl_->m : nullptr;
}
mjData_* MujocoWorld::mj_data() noexcept {
  return impl_ ? impl_->d : nullptr;
}
const std::string& MujocoWorld::xml() const noexcept {
  static const std::string empty;
  return impl_ ? impl_->xml : empty;
}

#else  // no MuJoCo in this build

struct MujocoWorld::Impl {
  std::string xml;
};
MujocoWorld::MujocoWorld() = default;
MujocoWorld::~MujocoWorld() = default;
Status MujocoWorld::load(const kinematics::Chain&, const MjcfOptions&) {
  return Status::error("mujoco: this build has no MuJoCo (host builds link libmujoco)");
}
bool MujocoWorld::loaded() const noexcept {
  return false;
}
int MujocoWorld::arm_variables() const noexcept {
  return 0;
}
int MujocoWorld::hand_joints() const noexcept {
  return 0;
}
void MujocoWorld::set_pose(std::span<const double>, std::span<const double>) noexcept {}
void MujocoWorld::set_targets(std::span<const double>, std::span<const double>) noexcept {}
void MujocoWorld::step(int) noexcept {}
void MujocoWorld::arm_values(std::span<double>) const noexcept {}
double MujocoWorld::time() const noexcept {
  return 0.0;
}
const mjModel_* MujocoWorld::mj_model() const noexcept {
  return nullptr;
}
mjData_* MujocoWorld::mj_data() noexcept {
  return nullptr;
}
const std::string& MujocoWorld::xml() const noexcept {
  static const std::string empty;
  return empty;
}

#endif

}  // namespace ace::sim
