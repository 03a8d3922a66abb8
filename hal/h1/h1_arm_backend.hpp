#pragma once
// H1-class arm (MIT-mode joint motors on CAN) with an Inspire hand (serial), as one robot
// backend.
//
// configure: validates the config, checks the bus is on, sends every motor the exit-motor-mode
//   frame (never enables anything) and waits for each joint's reply; opens the hand's port and
//   reads its angles once, so that the hand's first target is where it is.
// activate: enter motor mode, wait for fresh replies, then the first target sent is the
//   measured position (safe enable); the hand's target is its measured angles.
// send: joint targets (zero velocity and feed-forward) to every motor; hand targets in [0, 1]
//   (0 closed, 1 open) to the hand's 0..1000 angles.
// poll: reads every motor reply and steps the hand's transaction machine. Inactive, it also
//   sends the damping frame: harmless out of motor mode, the safe stop inside it, and it makes
//   the motors answer so that their state stays readable.
// deactivate / safe_stop: the damping frame (kp = 0, damping kd); the hand holds its angles.
// Faults (fault() names them): a stale joint, a silent or corrupt hand, a lost hand port, the
// hand's ERROR register reporting a fault (RobotState::robot_error = actuator index << 8 | its
// error bits, for the first actuator with any), a bus-off or refusing CAN controller. Recovery:
// reset() -> configure() (refused while the bus is still off) -> an explicit activate().

#include <array>
#include <atomic>
#include <cstdint>

#include "hal/can/can_transport.hpp"
#include "hal/h1/h1_config.hpp"
#include "hal/h1/h1_fault.hpp"
#include "hal/inspire/inspire_client.hpp"
#include "hal/mit/mit_joint_bus.hpp"
#include "hal/robot/robot_backend.hpp"
#include "hal/serial/serial_port.hpp"

namespace ace::h1 {

class H1ArmBackend final : public robot::RobotBackend {
 public:
  // `bus` (SocketCAN or the loopback bus) must outlive the backend.
  H1ArmBackend(H1Config config, can::Transport& bus) : config_(std::move(config)), bus_(bus) {}
  ~H1ArmBackend() override { finalize(); }

  H1Fault fault() const noexcept { return fault_; }
  // Inactive only: asks the hand to clear its ERROR register (CLEAR_ERROR), an operator's
  // decision once the cause is gone; the next ERROR read shows whether it took.
  Status clear_hand_errors();
  std::size_t arm_joints() const noexcept { return config_.joints.size(); }
  std::size_t hand_joints() const noexcept { return config_.has_hand() ? inspire::kActuators : 0; }
  const mit::MitJointBus& joints() const noexcept { return joints_; }
  const inspire::InspireClient& hand() const noexcept { return hand_; }
  const H1Config& config() const noexcept { return config_; }

 protected:
  Status on_configure() override;
  Status on_activate() override;
  Status on_deactivate() override;
  void on_cleanup() noexcept override;
  robot::RobotError on_send(const robot::RobotCommand& command) noexcept override;
  robot::RobotError on_poll(robot::RobotState& out) noexcept override;
  robot::RobotError on_safe_stop() noexcept override;

 private:
  Clock& clock() noexcept { return config_.clock != nullptr ? *config_.clock : monotonic_; }
  // Waits (bounded by setup_timeout) until every joint has answered more often than `before`.
  bool wait_for_replies(const std::array<std::uint64_t, mit::MitJointBus::kMaxJoints>& before);
  std::array<std::uint64_t, mit::MitJointBus::kMaxJoints> reply_counts() const noexcept;
  // Maps a refused frame to its fault; None when nothing was refused.
  robot::RobotError check_refused(int refused, std::uint64_t tx_full_before) noexcept;
  robot::RobotError bus_off_check() noexcept;
  robot::RobotError check_hand(Nanos now) noexcept;
  std::int32_t hand_error_code_ = 0;
  robot::RobotError raise(H1Fault f, robot::RobotError e) noexcept;
  // Staleness counts from the first request a joint has not answered yet, so that a slow poll
  // cadence (Inactive) is not taken for a silent motor.
  void note_requests(Nanos now) noexcept;
  void note_replies() noexcept;
  bool any_joint_silent(Nanos now) const noexcept;
  Status fail_setup(H1Fault f, robot::RobotError e, std::string message);

  H1Config config_;
  can::Transport& bus_;
  MonotonicClock monotonic_;
  mit::MitJointBus joints_;
  serial::SerialPort port_;
  inspire::InspireClient hand_;
  std::array<std::uint16_t, inspire::kActuators> hand_targets_{};
  std::array<double, mit::MitJointBus::kMaxJoints> position_{};
  std::array<double, mit::MitJointBus::kMaxJoints> zeros_{};
  std::array<Nanos, mit::MitJointBus::kMaxJoints> unanswered_since_{};  // 0: nothing pending
  std::array<std::uint64_t, mit::MitJointBus::kMaxJoints> replies_seen_{};
  std::uint64_t seen_replies_ = 0;
  std::uint64_t seen_hand_updates_ = 0;
  std::uint64_t bad_replies_at_good_ = 0;
  std::uint64_t port_lost_seen_ = 0;
  Nanos hand_started_at_ = 0;
  std::uint64_t sequence_ = 0;
  bool motor_mode_ = false;
  // Written by the loop, read by any thread (status, the run summary).
  std::atomic<H1Fault> fault_{H1Fault::None};
};

}  // namespace ace::h1
