#include "app/run/motion_stage.hpp"

#include <Eigen/Geometry>

#include "app/run/scripted_hand.hpp"

namespace ace::app {

Eigen::Isometry3d arm_base_pose(const RobotArmSettings& a) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(a.base_rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(a.base_rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(a.base_rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = a.base_position;
  return t;
}

namespace {

// The exoskeleton arm that drives robot arm r.
int driving_exo(mapping::Mode mode, int r) {
  for (int e = 0; e < 2; ++e) {
    if (static_cast<int>(mapping::robot_side(mode, static_cast<mapping::Side>(e))) == r) return e;
  }
  return r;
}

}  // namespace

MotionStage::MotionStage(const RunConfig& config, MotionInputs io, AppFaults& faults,
                         LatencyTelemetry& telemetry)
    : config_(config), io_(io), faults_(faults), telemetry_(telemetry) {}

Status MotionStage::request_mode(mapping::Mode mode) {
  const std::string name = std::string("mode ") + mapping::to_string(mode);
  // The robot arms first: on a one-arm rig that is the reason a mode cannot run.
  for (int e = 0; e < 2; ++e) {
    const bool enabled = e == 0 ? config_.mapping.left.enabled : config_.mapping.right.enabled;
    const int r = static_cast<int>(mapping::robot_side(mode, static_cast<mapping::Side>(e)));
    if (enabled && io_.command[r] == nullptr)
      return Status::error(name + ": there is no " + (r == 0 ? "left" : "right") +
                           " robot arm (the " + (e == 0 ? "left" : "right") +
                           " exoskeleton arm would drive it in this mode)");
  }
  if (mode == mapping::Mode::bimanual) {
    for (const mapping::ArmMappingConfig* a : {&config_.mapping.left, &config_.mapping.right}) {
      if (a->enabled && a->contact_operator_point.isZero() && a->contact_target_point.isZero()) {
        return Status::error(name + ": this configuration sets no contact points (mapping." +
                             (a == &config_.mapping.left ? "left" : "right") +
                             ".contact_operator_point and contact_target_point, docs/mapping.md)");
      }
    }
  }
  // The run's configuration is immutable; the mapper's own copy belongs to the loop.
  if (Status s = mapping::validate(mapping::mode_config(config_.mapping, mode)); !s)
    return std::move(s).context(name);
  mode_request_.store(static_cast<int>(mode), std::memory_order_relaxed);
  return Status::ok();
}

Status MotionStage::configure() {
  if (Status s = mapper_.configure(config_.mapping); !s) return std::move(s).context("mapping");
  apply_workspace_calibrations(config_, mapper_);
  mode_.store(static_cast<int>(config_.mapping.mode), std::memory_order_relaxed);
  for (int r = 0; r < 2; ++r) {
    solvers_[static_cast<std::size_t>(r)] = io_.command[r] != nullptr ? io_.solver[r] : nullptr;
    if (io_.command[r] != nullptr && io_.solver[r] == nullptr) {
      return Status::error("motion: robot arm without kinematics");
    }
    if (solvers_[static_cast<std::size_t>(r)] != nullptr) {
      base_inverse_[static_cast<std::size_t>(r)] = arm_base_pose(config_.arm[r]).inverse();
    }
  }
  // A mode switch takes the sphere of the arm that drove the robot arm before (mode_config).
  for (int m = 0; m < 3; ++m) {
    const mapping::MappingConfig c =
        mapping::mode_config(config_.mapping, static_cast<mapping::Mode>(m));
    for (int r = 0; r < 2; ++r) {
      const mapping::ArmMappingConfig& a = r == 0 ? c.left : c.right;
      const Eigen::Vector3d centre = c.robot_from_target * a.workspace_center;
      spheres_[static_cast<std::size_t>(m)][static_cast<std::size_t>(r)] =
          Eigen::Vector4d(centre.x(), centre.y(), centre.z(), a.workspace_radius);
    }
  }
  return Status::ok();
}

void MotionStage::publish_targets(Nanos now) noexcept {
  if (targets_ == nullptr) return;
  TargetSnapshot s;
  s.started = out_.started;
  s.stamp = now;
  const int mode = mode_.load(std::memory_order_relaxed);
  for (int r = 0; r < 2; ++r) {
    const mapping::ArmTarget& t = out_.arm[r];
    TargetSnapshot::Arm& a = s.arm[static_cast<std::size_t>(r)];
    a.active = t.active && solvers_[static_cast<std::size_t>(r)] != nullptr;
    a.outside_sphere = t.outside_sphere;
    for (int i = 0; i < 3; ++i) a.position[static_cast<std::size_t>(i)] = t.robot.position[i];
    for (int i = 0; i < 9; ++i)
      a.rotation[static_cast<std::size_t>(i)] = t.robot.rotation.data()[i];
    const Eigen::Vector4d& sphere =
        spheres_[static_cast<std::size_t>(mode)][static_cast<std::size_t>(r)];
    a.sphere_center = {sphere.x(), sphere.y(), sphere.z()};
    a.sphere_radius = sphere.w();
  }
  targets_->write(s);
}

Status MotionStage::activate() {
  for (auto& w : wrist_) w = WristMsg{};
  have_hand_ = {false, false};
  for (int r = 0; r < 2; ++r) {
    last_[static_cast<std::size_t>(r)] = ArmCommand{};
    ArmSolver* solver = solvers_[static_cast<std::size_t>(r)];
    if (solver == nullptr) continue;
    last_[static_cast<std::size_t>(r)].command.arm_count = static_cast<std::uint8_t>(solver->dof());
    last_[static_cast<std::size_t>(r)].command.hand_count =
        static_cast<std::uint8_t>(io_.hand_joints[r]);
    // Seed IK with the measured joints, inside the model's limits.
    const robot::RobotState* measured =
        io_.robot[r] != nullptr ? &io_.robot[r]->initial_state() : nullptr;
    for (int i = 0; i < solver->dof(); ++i) {
      double q = measured != nullptr && i < measured->arm_count
                     ? measured->arm[static_cast<std::size_t>(i)]
                     : 0.0;
      q = std::min(std::max(q, solver->lower(i)), solver->upper(i));
      q_[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)] = q;
    }
  }
  last_start_ = 0;
  return Status::ok();
}

void MotionStage::hand_targets(int r, int e, ArmCommand& c) noexcept {
  const EndEffector effector = config_.arm[r].end_effector;
  const HandMsg& h = hand_[static_cast<std::size_t>(e)];
  const bool valid = in_.exo[e].hand_valid;
  const bool fresh = valid && h.header.seq != c.hand_seq;
  switch (effector) {
    case EndEffector::none:
      c.command.hand_count = 0;
      return;
    case EndEffector::gripper:
      c.command.hand_count = 1;
      c.command.hand[0] = out_.gripper[r];  // the mapper holds it while the hand is lost
      break;
    case EndEffector::ability_hand:
    case EndEffector::inspire_hand:
      c.command.hand_count = static_cast<std::uint8_t>(io_.hand_joints[r]);
      if (fresh && h.payload.joint_count == io_.hand_joints[r]) {
        for (std::size_t j = 0; j < h.payload.joint_count; ++j)
          c.command.hand[j] = h.payload.joints[j];
      }
      break;
  }
  if (fresh) {
    c.hand_capture = h.header.stamp_ns;
    c.hand_seq = h.header.seq;
  }
}

void MotionStage::step(const CycleInfo& cycle) noexcept {
  const Nanos now = cycle.start;
  if (start_request_.exchange(false, std::memory_order_relaxed)) {
    mapper_.request_start();
    start_requested_ = true;
  }
  if (const int m = mode_request_.exchange(-1, std::memory_order_relaxed); m >= 0) {
    mapper_.request_mode(static_cast<mapping::Mode>(m));
  }
  const Nanos hand_stale = static_cast<Nanos>(config_.hand_stale_after_ms * 1e6);
  // A scripted hand is a function of time, published by the vision loop: not yet published, or
  // late because that loop missed periods under load (its overruns count that), it is a late
  // simulated stage, not a hand out of view. Only the script hiding it (the h key) loses it.
  const bool scripted = config_.hand_source == HandSource::scripted;
  bool any_stale = false, any_bus = false, any_lost = false, any_late = false;
  for (int e = 0; e < 2; ++e) {
    mapping::ExoArmInput& x = in_.exo[e];
    x.wrist_valid = false;
    if (io_.wrist[e] != nullptr) {
      WristMsg m;
      bool got = false;
      while (io_.wrist[e]->try_pop(m)) {
        wrist_[static_cast<std::size_t>(e)] = m;
        got = true;
      }
      const WristSample& w = wrist_[static_cast<std::size_t>(e)].payload;
      x.wrist_valid = got && w.valid;
      any_stale = any_stale || !x.wrist_valid;
      any_bus = any_bus || (io_.exo[e] != nullptr && io_.exo[e]->bus_fault());
      any_late = any_late || (io_.exo[e] != nullptr && io_.exo[e]->sim_late());
      for (int i = 0; i < 3; ++i) {
        x.wrist.position[i] = w.position[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k)
          x.wrist.rotation(i, k) = w.rotation[static_cast<std::size_t>(3 * i + k)];
      }
    }
    x.hand_valid = false;
    if (io_.hand[e] != nullptr) {
      HandMsg h;
      if (io_.hand[e]->read_new(h)) {
        hand_[static_cast<std::size_t>(e)] = h;
        have_hand_[static_cast<std::size_t>(e)] = true;
      }
      const HandMsg& last = hand_[static_cast<std::size_t>(e)];
      const bool have = have_hand_[static_cast<std::size_t>(e)];
      x.hand_valid =
          have && last.payload.present && (scripted || now - last.header.stamp_ns <= hand_stale);
      any_lost = any_lost || (scripted ? have && !last.payload.present : !x.hand_valid);
      for (std::size_t i = 0; i < 21; ++i) {
        x.hand[i] = Eigen::Vector3d(last.payload.keypoints[i][0], last.payload.keypoints[i][1],
                                    last.payload.keypoints[i][2]);
      }
    }
  }
  faults_.set(AppFault::ExoStale, any_stale);
  faults_.set(AppFault::ExoBus, any_bus);
  faults_.set(AppFault::SimLate, any_late);
  faults_.set(AppFault::HandLost, any_lost);

  in_.dt = last_start_ != 0 ? static_cast<double>(now - last_start_) * 1e-9
                            : static_cast<double>(cycle.period) * 1e-9;
  last_start_ = now;
  const Nanos m0 = monotonic_now();
  mapper_.step(in_, out_);
  mode_.store(static_cast<int>(mapper_.mode()), std::memory_order_relaxed);
  telemetry_[Latency::mapping].record(now, monotonic_now() - m0);
  if (out_.started && !started_.load(std::memory_order_relaxed)) {
    started_on_request_.store(start_requested_, std::memory_order_relaxed);
  }
  started_.store(out_.started, std::memory_order_relaxed);

  bool outside = false, unreachable = false;
  for (int r = 0; r < 2; ++r) {
    if (io_.command[r] == nullptr || !solvers_[static_cast<std::size_t>(r)]) continue;
    const int e = driving_exo(mapper_.mode(), r);
    ArmCommand& c = last_[static_cast<std::size_t>(r)];
    // A stale wrist sends nothing new: the robot stage's watchdog then holds the arm.
    if (!in_.exo[e].wrist_valid || !out_.arm[r].active) continue;
    const mapping::ArmTarget& t = out_.arm[r];
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = t.robot.rotation;
    target.translation() = t.robot.position;
    const Eigen::Isometry3d local = base_inverse_[static_cast<std::size_t>(r)] * target;
    ArmSolver& solver = *solvers_[static_cast<std::size_t>(r)];
    double* q = q_[static_cast<std::size_t>(r)].data();
    const Nanos i0 = monotonic_now();
    const ik::IkResult result = solver.solve(local, q, q);
    telemetry_[Latency::ik].record(now, monotonic_now() - i0);
    c.ik_unreachable = result.status == ik::IkStatus::kUnreachable;
    c.outside_sphere = t.outside_sphere;
    if (t.outside_sphere) {
      outside_sphere_.store(outside_sphere_.load(std::memory_order_relaxed) + 1,
                            std::memory_order_relaxed);
    }
    outside = outside || t.outside_sphere;
    unreachable = unreachable || c.ik_unreachable;
    c.command.arm_count = static_cast<std::uint8_t>(solver.dof());
    for (int i = 0; i < solver.dof(); ++i) c.command.arm[static_cast<std::size_t>(i)] = q[i];
    c.command.stamp = wrist_[static_cast<std::size_t>(e)].header.stamp_ns;
    c.arm_valid = true;
    hand_targets(r, e, c);
    c.base = BaseVelocity{};
    if (config_.base == BaseControl::hand_gestures && in_.exo[0].hand_valid) {
      hand::HandPoints k;
      for (std::size_t i = 0; i < 21; ++i) {
        k[i] = {hand_[0].payload.keypoints[i][0], hand_[0].payload.keypoints[i][1],
                hand_[0].payload.keypoints[i][2]};
      }
      const ScriptedPose g = classify_gesture(k);
      c.base.vx = g == ScriptedPose::fist    ? config_.base_speed
                  : g == ScriptedPose::pinch ? -config_.base_speed
                                             : 0.0;
    }
    CommandMsg msg;
    msg.header = seq_[static_cast<std::size_t>(r)].next(c.command.stamp);
    msg.payload = c;
    if (!io_.command[r]->try_push(msg)) faults_.raise(AppFault::RingDrop);
  }
  faults_.set(AppFault::SphereClamped, outside);
  faults_.set(AppFault::IkUnreachable, unreachable);
  publish_targets(now);
}

}  // namespace ace::app
