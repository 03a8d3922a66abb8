#pragma once
// Control loop, last: one robot arm. Takes the newest command, passes it through the command
// safety chain (e-stop latch, safe enable, watchdog hold, limits, rate limits) and hands the
// result to the backend every `send_every` cycles; polls the robot's state each cycle. A link
// failure stops the robot (safe_stop) and latches robot_link_lost with the backend's reason.
// Latencies: encoder capture -> command sent, camera capture -> hand command sent.

#include <atomic>
#include <functional>

#include "app/run/app_faults.hpp"
#include "app/run/latency.hpp"
#include "app/run/messages.hpp"
#include "firmware_like/latest_value.hpp"
#include "firmware_like/stage.hpp"
#include "hal/robot/command_chain.hpp"
#include "hal/robot/robot_backend.hpp"

namespace ace::app {

// What the stage reports to an optional observer each time a command went out (the seam
// for episode recording and streaming; called on the control thread, must not block).
struct SentCommand {
  int arm = 0;  // robot side
  Nanos sent = 0;
  robot::RobotCommand command;  // after the safety chain
  ArmCommand requested;         // what the motion stage asked for
  robot::RobotState measured;
};
using SentCommandMsg = Stamped<SentCommand>;
using SentCommandRing = SpscRing<SentCommandMsg, 1024>;

// The newest measured state of one arm, for an observer outside the loops (the renderer of
// `ace run --render`). Hand joints the robot does not report carry the last hand command sent.
using RobotStateChannel = LatestValue<robot::RobotState>;

// A backend that also walks a mobile base (B1 + Z1). The stage hands it the command's base
// velocity with each arm command it sends: a held (stale) command sends zero, so the base
// stands whenever the arm holds.
class BaseDrive {
 public:
  virtual ~BaseDrive() = default;
  // Control thread; must not block or allocate. `stamp`: when the velocity was computed.
  virtual robot::RobotError drive_base(const BaseVelocity& velocity, Nanos stamp) noexcept = 0;
};

struct RobotStageConfig {
  const char* name = "robot";
  int side = 0;
  robot::ChainConfig chain;
  int send_every = 1;  // control cycles per command
  Nanos setup_timeout = 2 * kNanosPerSecond;
  // How long the backend itself waits before calling a silent joint lost (0: no such bound). A
  // frozen measurement is the link's to report: the tracking rule waits at least twice this.
  Nanos backend_stale_after = 0;
};

class RobotStage final : public Stage {
 public:
  RobotStage(RobotStageConfig config, robot::RobotBackend& backend, CommandRing& in,
             AppFaults& faults, LatencyTelemetry& telemetry)
      : config_(config), backend_(backend), in_(in), faults_(faults), telemetry_(telemetry) {}
  const char* name() const noexcept override { return config_.name; }
  Status configure() override;
  Status activate() override;
  void step(const CycleInfo& cycle) noexcept override;
  void deactivate() noexcept override;
  void shutdown() noexcept override;

  // Any thread.
  void trigger_estop() noexcept { chain_.trigger_estop(); }
  // The recorder seam: sent commands go to this ring when set (before start).
  void set_record_ring(SentCommandRing* ring) noexcept { record_ = ring; }
  // The observer seam: every polled state goes to this channel when set (before start).
  void set_state_channel(RobotStateChannel* channel) noexcept { states_ = channel; }
  // A second observer (the console), each channel having one reader.
  void set_console_state_channel(RobotStateChannel* channel) noexcept { console_states_ = channel; }
  // The base seam: set before start for a backend that drives a base.
  void set_base_drive(BaseDrive* base) noexcept { base_ = base; }

  // State at configure (IK seed); valid after configure().
  const robot::RobotState& initial_state() const noexcept { return initial_; }
  // Read after the loops stopped, or as relaxed snapshots.
  bool link_lost() const noexcept { return link_lost_.load(std::memory_order_acquire); }
  robot::RobotError link_error() const noexcept {
    return link_error_.load(std::memory_order_relaxed);
  }
  bool stopped() const noexcept { return stopped_.load(std::memory_order_relaxed); }
  std::uint64_t sent() const noexcept { return sent_.load(std::memory_order_relaxed); }
  // Control cycles the watchdog held the arm in; any thread (the status line).
  std::uint64_t holds() const noexcept { return holds_.load(std::memory_order_relaxed); }
  // Safe enable refusals and the last one's worst joint (0-based) and distance from the
  // measured position [rad], so the operator learns what to match or which threshold to change.
  struct EnableRefusal {
    std::uint64_t count = 0;
    int joint = -1;
    double distance = 0.0;
  };
  EnableRefusal enable_refusal() const noexcept {
    return {refusals_.load(std::memory_order_relaxed),
            refused_joint_.load(std::memory_order_relaxed),
            refused_distance_.load(std::memory_order_relaxed)};
  }
  double enable_threshold() const noexcept { return config_.chain.enable_threshold; }
  // The first target of the last refused enable; read after the loops stopped.
  const robot::RobotCommand& refused_target() const noexcept { return refused_target_; }
  robot::ChainReasons reasons_seen() const noexcept { return reasons_seen_; }
  const robot::RobotCommand& last_sent() const noexcept { return out_; }
  const robot::RobotState& state() const noexcept { return state_; }
  const robot::CommandChain& chain() const noexcept { return chain_; }
  // The chain's configuration (known from construction, before configure()).
  const robot::ChainConfig& chain_config() const noexcept { return config_.chain; }
  // Live figures for the status line (relaxed atomics, any thread): the newest latencies.
  Nanos last_encoder_to_command() const noexcept {
    return live_e2e_.load(std::memory_order_relaxed);
  }
  Nanos last_camera_to_hand() const noexcept { return live_hand_.load(std::memory_order_relaxed); }

 private:
  void lose_link(robot::RobotError e) noexcept;

  RobotStageConfig config_;
  robot::RobotBackend& backend_;
  CommandRing& in_;
  AppFaults& faults_;
  LatencyTelemetry& telemetry_;
  robot::CommandChain chain_;
  robot::RobotState state_{};
  robot::RobotState initial_{};
  robot::RobotCommand out_{};
  CommandMsg latest_{};
  bool have_command_ = false;
  std::uint64_t last_sent_seq_ = 0;
  std::uint64_t last_hand_seq_ = 0;
  std::atomic<bool> link_lost_{false};
  std::atomic<bool> stopped_{false};
  std::atomic<robot::RobotError> link_error_{robot::RobotError::None};
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> holds_{0};
  std::atomic<std::uint64_t> refusals_{0};
  std::atomic<int> refused_joint_{-1};
  std::atomic<double> refused_distance_{0.0};
  robot::RobotCommand refused_target_{};
  robot::ChainReasons reasons_seen_ = 0;
  void publish_state() noexcept;

  SentCommandRing* record_ = nullptr;
  RobotStateChannel* states_ = nullptr;
  RobotStateChannel* console_states_ = nullptr;
  BaseDrive* base_ = nullptr;
  SequenceCounter record_seq_;
  std::atomic<Nanos> live_e2e_{0};
  std::atomic<Nanos> live_hand_{0};
};

}  // namespace ace::app
