#pragma once
// The whole teleoperation pipeline of `ace run`, assembled from a RunConfig:
//
//   control loop (rate_hz):  exo left -> exo right -> motion (mapper + IK) -> robot left/right
//   vision loops (camera rate), one per camera: hand left | hand right (keypoints + retargeting)
//
// joined by rings (wrist poses, commands) and latest-value channels (hands). build() creates
// everything, including the in-process emulators and mocks of the simulated rig; start()
// configures and activates every stage and starts the loops; nothing allocates after that.

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/run/app_faults.hpp"
#include "app/run/arm_solver.hpp"
#include "app/run/exo_calibration.hpp"
#include "app/run/exo_stage.hpp"
#include "app/run/hand_stage.hpp"
#include "app/run/latency.hpp"
#include "app/run/live_figures.hpp"
#include "app/run/logged_backend.hpp"
#include "app/run/messages.hpp"
#include "app/run/motion_stage.hpp"
#include "app/run/robot_stage.hpp"
#include "app/run/ros_tap_stage.hpp"
#include "app/run/run_config.hpp"
#include "app/run/tap_stage.hpp"
#include "firmware_like/executive.hpp"
#include "firmware_like/fault.hpp"
#include "firmware_like/loop.hpp"
#include "hal/dynamixel/emulator.hpp"
#include "hal/robot/robot_backend.hpp"
#include "hal/xarm/mock_server.hpp"

namespace ace::app {

class Pipeline {
 public:
  Pipeline();
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Also decides each exoskeleton arm's calibration (app/run/exo_calibration.hpp).
  Status build(const RunConfig& config);
  // For the operator at start: which calibration each serial arm uses, or that it has none.
  const std::vector<std::string>& calibration_notes() const noexcept { return calibration_notes_; }
  // For the recorder: sent commands (both arms) go to this ring. Call before start().
  SentCommandRing& enable_recording();
  // For observers outside the loops (the renderer): each enabled robot arm publishes its
  // measured state every control cycle; null for a disabled arm. Call before start().
  RobotStateChannel* enable_state_channel(int robot_side);
  // The console's own: the same states in a second channel (one reader each), and the motion
  // stage's mapped targets and safety spheres. Call before start().
  RobotStateChannel* enable_console_state_channel(int robot_side);
  TargetChannel* enable_target_channel();
  // The console's camera view: exoskeleton arm `exo_side`'s tracked frames, subsampled, with
  // their landmarks, at most one per `interval`; null for a scripted hand. Before start().
  PreviewChannel* enable_camera_preview(int exo_side, Nanos interval);
  // For the recorder's exoskeleton and hand streams and the gRPC stream: adds the TapStage as
  // the control loop's last stage. Once, after build(), before start().
  Status enable_tap(const TapOutputs& outputs);
  // For the ROS 2 topics: adds the RosTapStage, which writes `channel` every `every` control
  // cycles. Once, after build(), before start().
  Status enable_ros_tap(ros2::RosFrameChannel& channel, std::uint64_t every);
  // What the live status line shows about recording (keys included); same thread as
  // format_status(). Empty: "off".
  void set_record_status(const char* text) noexcept;
  Status start();
  void stop() noexcept;

  // Any thread.
  void trigger_estop() noexcept;
  void request_start() noexcept;
  // True when the run cannot go on (robot link lost); reason() says why.
  bool failed() const noexcept;
  std::string failure() const;

  // One status line (no newline), allocation-free.
  void format_status(char* out, std::size_t size, double elapsed_s) noexcept;
  // The console's plots: loop rates and the latency channels' newest and peak values. Same
  // thread as format_status() and after it (it reuses the control snapshot that one read).
  LiveFigures sample_live_figures() noexcept;
  void print_summary(std::FILE* out);
  Status write_telemetry(const std::string& path, double duration_s) const;

  // Inspection (tests, benchmark). Sides: exo arm for emulators and hands, robot arm otherwise.
  const RunConfig& config() const noexcept { return config_; }
  AppFaults& faults() noexcept { return faults_; }
  const LatencyTelemetry& telemetry() const noexcept { return *telemetry_; }
  Loop& control_loop() noexcept { return *control_; }
  // The first camera's vision loop (right, else left); nullptr without cameras.
  Loop* vision_loop() noexcept { return const_cast<Loop*>(first_vision_loop()); }
  // Exoskeleton arm `exo_side`'s own vision loop; nullptr without a hand stage there.
  Loop* vision_loop(int exo_side) noexcept {
    return vision_[static_cast<std::size_t>(exo_side)].get();
  }
  std::uint64_t allocations_after_start() const noexcept;
  std::uint64_t ring_drops() const noexcept;
  dxl::Emulator* exo_emulator(int exo_side) noexcept {
    return emulators_[static_cast<std::size_t>(exo_side)].get();
  }
  ExoStage* exo_stage(int exo_side) noexcept {
    return exo_[static_cast<std::size_t>(exo_side)].get();
  }
  HandStage* hand_stage(int exo_side) noexcept {
    return hands_[static_cast<std::size_t>(exo_side)].get();
  }
  MotionStage& motion() noexcept { return *motion_; }
  TapStage* tap() noexcept { return tap_.get(); }
  RobotStage* robot_stage(int robot_side) noexcept {
    return robots_[static_cast<std::size_t>(robot_side)].get();
  }
  xarm::MockServer* xarm_mock(int robot_side) noexcept {
    return mocks_[static_cast<std::size_t>(robot_side)].get();
  }
  // The simulated robot (hal/sim) behind a command log; null for other backends.
  LoggedBackend* sim_arm(int robot_side) noexcept {
    return sims_[static_cast<std::size_t>(robot_side)];
  }
  ArmSolver* solver(int robot_side) noexcept {
    return solvers_[static_cast<std::size_t>(robot_side)].get();
  }

 private:
  Status build_exo(int e);
  Status build_robot_arm(int r);

  RunConfig config_;
  std::vector<std::string> calibration_notes_;
  AppFaults faults_;
  FaultWord loop_faults_;
  std::unique_ptr<LatencyTelemetry> telemetry_;
  MonotonicClock clock_;
  std::array<std::unique_ptr<dxl::Emulator>, 2> emulators_;
  std::array<std::unique_ptr<xarm::MockServer>, 2> mocks_;
  std::array<std::unique_ptr<robot::RobotBackend>, 2> backends_;
  std::array<LoggedBackend*, 2> sims_{};
  std::array<int, 2> hand_joints_{};
  std::array<std::unique_ptr<ArmSolver>, 2> solvers_;
  std::array<std::unique_ptr<WristRing>, 2> wrist_rings_;
  std::array<std::unique_ptr<HandChannel>, 2> hand_channels_;
  std::array<std::unique_ptr<CommandRing>, 2> command_rings_;
  std::unique_ptr<SentCommandRing> record_ring_;
  std::array<std::unique_ptr<RobotStateChannel>, 2> state_channels_;
  std::array<std::unique_ptr<RobotStateChannel>, 2> console_state_channels_;
  std::unique_ptr<TargetChannel> target_channel_;
  std::array<std::unique_ptr<PreviewChannel>, 2> preview_channels_;
  std::array<std::unique_ptr<ExoStage>, 2> exo_;
  std::array<std::unique_ptr<HandStage>, 2> hands_;
  std::unique_ptr<MotionStage> motion_;
  std::array<std::unique_ptr<RobotStage>, 2> robots_;
  std::unique_ptr<TapStage> tap_;
  std::unique_ptr<RosTapStage> ros_tap_;
  std::array<char, 160> record_status_{};
  std::unique_ptr<Loop> control_;
  std::array<std::unique_ptr<Loop>, 2> vision_;  // per exoskeleton arm's camera
  std::unique_ptr<Executive> executive_;
  LoopSnapshot control_snapshot_{};
  double control_rate_hz_ = 0.0;
  std::array<LoopSnapshot, 2> vision_snapshots_{};
  std::array<double, 2> vision_rates_hz_{};
  FaultSiteMask lost_cameras_;
  std::string plan_note_;  // why the plan placed the control loop where it did, or ""
  const Loop* first_vision_loop() const noexcept;
  Status set_thread_plan();

  bool built_ = false;
  bool started_ = false;
};

}  // namespace ace::app
