#pragma once
// The simulated xArm controller behind the mock server: the state machine of the port-502
// commands and the joints tracking servo_j targets. No sockets, no threads; the server feeds it
// requests and time.
//
// Behaviour modelled on the public SDK and documentation (docs/robots.md lists the guesses):
//   * motion needs MOTION_EN(8,1), SET_MODE(1) and then SET_STATE(0); SET_MODE drops the state
//     back to stopped, so a SET_STATE(0) is needed after it;
//   * servo_j is refused with the invalid bit outside mode 1 and with the not-ready bit when not
//     enabled or not started; the newest accepted target wins;
//   * a target outside the joint limits raises error 23, a step larger than max_servo_step
//     raises error 24; an error stops the arm and disables the motors until CLEAN_ERR and a new
//     bring-up;
//   * every reply carries the error/warning bits while codes are uncleared and the not-ready
//     bit while motion is impossible.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/xarm/control_frame.hpp"
#include "hal/xarm/registers.hpp"
#include "hal/xarm/report.hpp"

namespace ace::xarm {

struct MockControllerOptions {
  std::array<JointRange, kJoints> limits = kXarm7Limits;
  double max_joint_speed = 3.14;  // [rad/s] tracking speed of each joint
  double max_servo_step = 0.3;    // [rad] largest accepted jump from the current position
  std::array<double, kJoints> initial_joints{};
};

class MockController {
 public:
  explicit MockController(const MockControllerOptions& options = {});

  // Handles one request; writes the reply into `out` and returns its size (0: no reply, as for
  // heartbeats and foreign protocol ids).
  std::size_t handle(const Request& request, std::span<std::uint8_t> out) noexcept;
  // Moves the joints toward the target for `dt` seconds.
  void advance(double dt) noexcept;
  Report report() const noexcept;

  // Enters the error state with `code` (as the real controller does on a fault).
  void inject_error(std::uint8_t code) noexcept;
  void inject_warning(std::uint8_t code) noexcept { warning_ = code; }

  ControllerState state() const noexcept { return state_; }
  std::uint8_t mode() const noexcept { return mode_; }
  bool motion_enabled() const noexcept { return enable_bits_ == kAllJoints; }
  std::uint8_t error_code() const noexcept { return error_; }
  std::uint8_t warning_code() const noexcept { return warning_; }
  const std::array<double, kJoints>& joints() const noexcept { return q_; }
  const std::array<double, kJoints>& target() const noexcept { return target_; }
  std::uint64_t servo_commands() const noexcept { return servo_commands_; }
  std::uint64_t heartbeats() const noexcept { return heartbeats_; }

 private:
  static constexpr std::uint8_t kAllJoints = 0x7F;

  bool can_move() const noexcept;
  std::uint8_t status_bits() const noexcept;
  std::uint8_t handle_motion_enable(std::span<const std::uint8_t> p) noexcept;
  std::uint8_t handle_set_mode(std::span<const std::uint8_t> p) noexcept;
  std::uint8_t handle_set_state(std::span<const std::uint8_t> p) noexcept;
  std::uint8_t handle_servo_j(std::span<const std::uint8_t> p) noexcept;

  MockControllerOptions options_;
  ControllerState state_ = ControllerState::Stopped;
  std::uint8_t mode_ = 0;
  std::uint8_t enable_bits_ = 0;
  std::uint8_t error_ = 0;
  std::uint8_t warning_ = 0;
  std::array<double, kJoints> q_{};
  std::array<double, kJoints> target_{};
  std::uint64_t servo_commands_ = 0;
  std::uint64_t heartbeats_ = 0;
};

}  // namespace ace::xarm
