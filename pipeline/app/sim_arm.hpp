#pragma once
// An in-process kinematic robot arm behind the robot backend interface: each joint follows its
// last target at up to its speed limit, integrated from the CLOCK_MONOTONIC time of each poll.
// It stands in for platforms without a wire-level mock in this build, and it keeps the last
// commands it received so tests can check exactly what reached the robot. Faults: a cut link
// (every call fails with peer_closed, as a dropped connection does).

#include <array>
#include <atomic>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "hal/robot/robot_backend.hpp"

namespace ace::app {

struct SimArmConfig {
  std::uint8_t arm_count = 7;
  std::uint8_t hand_count = 0;
  std::array<double, robot::kMaxArmJoints> initial{};
  double joint_speed = 3.0;  // [rad/s]
};

class SimArm final : public robot::RobotBackend {
 public:
  static constexpr std::size_t kLog = 4096;
  struct Logged {
    Nanos received = 0;
    robot::RobotCommand command;
  };

  explicit SimArm(const SimArmConfig& config) : config_(config) {}
  ~SimArm() override { finalize(); }

  // Any thread: the link goes down (true) or comes back (false).
  void cut_link(bool cut) noexcept { cut_.store(cut, std::memory_order_relaxed); }

  // Read after the loops stopped.
  std::uint64_t commands() const noexcept { return commands_; }
  std::uint64_t stops() const noexcept { return stops_; }
  // The i-th most recent command (0: the newest); i < min(commands(), kLog).
  const Logged& recent(std::size_t i) const noexcept { return log_[(commands_ - 1 - i) % kLog]; }
  const robot::RobotState& state() const noexcept { return state_; }

 protected:
  Status on_configure() override;
  Status on_activate() override { return Status::ok(); }
  Status on_deactivate() override { return Status::ok(); }
  void on_cleanup() noexcept override {}
  robot::RobotError on_send(const robot::RobotCommand& command) noexcept override;
  robot::RobotError on_poll(robot::RobotState& out) noexcept override;
  robot::RobotError on_safe_stop() noexcept override;

 private:
  void integrate(Nanos now) noexcept;

  SimArmConfig config_;
  std::atomic<bool> cut_{false};
  robot::RobotState state_{};
  robot::RobotCommand target_{};
  Nanos last_integrated_ = 0;
  std::array<Logged, kLog> log_{};
  std::uint64_t commands_ = 0;
  std::uint64_t stops_ = 0;
};

}  // namespace ace::app
