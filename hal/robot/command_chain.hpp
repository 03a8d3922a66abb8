#pragma once
// The command safety chain that sits between the pipeline and every robot backend. In order:
//   e-stop latch -> enabled? -> watchdog -> joint counts -> finite check -> position clamp ->
//   velocity and acceleration rate limit -> final clamp
// A rejected command (non-finite, wrong counts) or a stale one (watchdog, Hold) is replaced by
// a hold: the joints decelerate to rest within the acceleration limit from the last output.
//
// configure() may allocate; enable(), step(), trigger_estop() never do.

#include <array>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/robot/command_chain_links.hpp"
#include "hal/robot/command_chain_reason.hpp"
#include "hal/robot/robot_types.hpp"

namespace ace::robot {

// What the robot can do when commands stop: keep the last target (Hold), or only stop.
enum class WatchdogAction : std::uint8_t { Hold, Stop };

struct ChainConfig {
  std::uint8_t arm_count = 0;
  std::uint8_t hand_count = 0;
  std::array<JointLimits, kMaxArmJoints> arm{};
  std::array<JointLimits, kMaxHandJoints> hand{};
  double period_s = 0.01;      // loop period: the time between two step() calls
  Nanos watchdog_timeout = 0;  // > 0
  WatchdogAction watchdog_action = WatchdogAction::Hold;
  double enable_threshold = 0.0;  // [rad] largest allowed |first - measured| per joint
};

enum class ChainAction : std::uint8_t {
  Send,   // `out` holds the target to send this cycle
  Stop,   // ask the backend for a safe stop now; the chain blocks afterwards
  Block,  // send nothing
};

struct ChainResult {
  ChainAction action = ChainAction::Block;
  ChainReasons reasons = 0;
};

class CommandChain {
 public:
  Status configure(const ChainConfig& config);

  // Safe enable. Refuses (Block, EnableTooFar) when `first` is farther than the threshold from
  // `measured` in any arm joint; otherwise arms the chain and writes the first target, which is
  // the measured position itself, to `out`. Hand joints the state does not measure start at the
  // first command's (clamped) hand targets.
  ChainResult enable(const RobotState& measured, const RobotCommand& first, Nanos now,
                     RobotCommand& out) noexcept;
  // One cycle: sanitises `latest` (the newest command the pipeline has) into `out`.
  ChainResult step(const RobotCommand& latest, Nanos now, RobotCommand& out) noexcept;
  // Blocks commands until enable() is called again.
  void disable() noexcept { enabled_ = false; }

  // Any thread. The next step() returns Stop once, then Block until reset_estop() and enable().
  void trigger_estop() noexcept { estop_.trigger(); }
  void reset_estop() noexcept;

  bool enabled() const noexcept { return enabled_; }
  bool estop_latched() const noexcept { return estop_.latched(); }
  const ChainConfig& config() const noexcept { return config_; }

 private:
  std::size_t joints() const noexcept { return config_.arm_count + config_.hand_count; }
  void pack(const RobotCommand& c, std::span<double> flat) const noexcept;
  void unpack(std::span<const double> flat, Nanos now, RobotCommand& out) const noexcept;
  ChainResult hold(ChainReasons reasons, Nanos now, RobotCommand& out) noexcept;

  ChainConfig config_{};
  std::array<JointLimits, kMaxChainJoints> limits_{};
  RateLimiter limiter_;
  CommandWatchdog watchdog_;
  EStopLatch estop_;
  bool enabled_ = false;
  bool stop_issued_ = false;
};

}  // namespace ace::robot
