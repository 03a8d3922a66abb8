#pragma once
// Control loop, after the exoskeleton: both arms' wrist poses and the newest hand frames
// through the mode mapper (Eq. 1, modes, safety sphere), IK per robot arm (warm-started from
// its last solution), and the hand or gripper targets; one command per robot arm goes to its
// robot stage. A stale wrist sends nothing new, so the robot stage's watchdog holds the arm;
// a lost hand keeps the hand's last targets.

#include <array>
#include <atomic>
#include <memory>

#include "app/run/app_faults.hpp"
#include "app/run/arm_solver.hpp"
#include "app/run/exo_stage.hpp"
#include "app/run/latency.hpp"
#include "app/run/messages.hpp"
#include "app/run/robot_stage.hpp"
#include "app/run/run_config.hpp"
#include "firmware_like/stage.hpp"
#include "pipeline/mapping/mode_mapper.hpp"

namespace ace::app {

struct MotionInputs {
  WristRing* wrist[2] = {nullptr, nullptr};  // by exoskeleton side
  ExoStage* exo[2] = {nullptr, nullptr};
  HandChannel* hand[2] = {nullptr, nullptr};        // by exoskeleton side (camera)
  CommandRing* command[2] = {nullptr, nullptr};     // by robot side
  ArmSolver* solver[2] = {nullptr, nullptr};        // by robot side
  const RobotStage* robot[2] = {nullptr, nullptr};  // IK seeds: the measured joints
  int hand_joints[2] = {0, 0};                      // by robot side: the hand's joint count
};

class MotionStage final : public Stage {
 public:
  MotionStage(const RunConfig& config, MotionInputs io, AppFaults& faults,
              LatencyTelemetry& telemetry);
  const char* name() const noexcept override { return "motion"; }
  Status configure() override;
  Status activate() override;
  void step(const CycleInfo& cycle) noexcept override;

  // Any thread; applied at the next step (operator keys).
  void request_start() noexcept { start_request_.store(true, std::memory_order_relaxed); }
  // Any thread, not the loop (it validates, which may allocate): a runtime mode switch,
  // applied at the next step (ModeMapper::request_mode). Refused when the configuration or
  // the robot arms cannot do the mode.
  Status request_mode(mapping::Mode mode);
  mapping::Mode mode() const noexcept {
    return static_cast<mapping::Mode>(mode_.load(std::memory_order_relaxed));
  }
  // Same thread as step() (stages after this one): this cycle's inputs.
  const WristMsg& wrist(int exo_side) const noexcept {
    return wrist_[static_cast<std::size_t>(exo_side)];
  }
  const HandMsg& hand(int exo_side) const noexcept {
    return hand_[static_cast<std::size_t>(exo_side)];
  }

  // Same thread as step() only; other threads read the target channel.
  const mapping::MappingOutput& last_output() const noexcept { return out_; }
  // The observer seam: every cycle's mapped targets and safety spheres go to this channel
  // when set (before start).
  void set_target_channel(TargetChannel* channel) noexcept { targets_ = channel; }
  // Any thread (relaxed): the console shows it while the loop runs.
  std::uint64_t outside_sphere_cycles() const noexcept {
    return outside_sphere_.load(std::memory_order_relaxed);
  }
  bool started() const noexcept { return started_.load(std::memory_order_relaxed); }
  // Tracking began on request_start() (the s key, --no-gesture, gRPC), not on the gesture.
  bool started_on_request() const noexcept {
    return started_on_request_.load(std::memory_order_relaxed);
  }

 private:
  void hand_targets(int robot_side, int exo_side, ArmCommand& cmd) noexcept;
  void publish_targets(Nanos now) noexcept;

  const RunConfig& config_;
  MotionInputs io_;
  AppFaults& faults_;
  LatencyTelemetry& telemetry_;
  mapping::ModeMapper mapper_;
  std::array<ArmSolver*, 2> solvers_{};
  std::array<Eigen::Isometry3d, 2> base_inverse_;
  std::array<std::array<double, kMaxArmDof>, 2> q_{};
  std::array<WristMsg, 2> wrist_{};
  std::array<HandMsg, 2> hand_{};
  std::array<bool, 2> have_hand_{};
  // Per robot arm: the hand targets last sent and where they came from.
  std::array<ArmCommand, 2> last_{};
  mapping::MappingInput in_;
  mapping::MappingOutput out_;
  std::array<SequenceCounter, 2> seq_;
  std::atomic<bool> start_request_{false};
  std::atomic<int> mode_request_{-1};
  std::atomic<int> mode_{0};
  std::atomic<bool> started_{false};
  std::atomic<bool> started_on_request_{false};
  bool start_requested_ = false;  // loop thread: a request reached the mapper
  std::atomic<std::uint64_t> outside_sphere_{0};
  Nanos last_start_ = 0;
  TargetChannel* targets_ = nullptr;
  // Per mode and robot arm: the safety sphere in the robot root frame (centre, radius).
  std::array<std::array<Eigen::Vector4d, 2>, 3> spheres_{};
};

// The arm's base in the robot root frame (RobotArmSettings::base_position, base_rpy).
Eigen::Isometry3d arm_base_pose(const RobotArmSettings& arm);

}  // namespace ace::app
