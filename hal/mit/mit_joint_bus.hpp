#pragma once
// Host side of a bus of MIT-mode joint motors (the H1-class arm backend's transport layer):
// joint-space targets to motor frames and motor replies to joint-space measurements, with a
// per-joint sign and offset, per-motor ranges, and staleness tracking. Every per-cycle call is
// non-blocking and allocation-free.

#include <array>
#include <cstdint>
#include <span>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/can/can_transport.hpp"
#include "hal/mit/mit_codec.hpp"

namespace ace::mit {

struct JointConfig {
  std::uint8_t motor_id = 1;
  MitRanges ranges;
  double sign = 1.0;        // motor = sign * joint + offset
  double offset = 0.0;      // rad
  double kp = 20.0;         // position gain while tracking
  double kd = 1.0;          // damping gain while tracking
  double damping_kd = 1.0;  // the gain of the safe-stop damping command (kp = 0)
};

struct JointMeasurement {
  double position = 0;  // joint frame, rad
  double velocity = 0;  // rad/s
  double torque = 0;    // N·m
  Nanos stamp = 0;      // when the reply was received; 0 before the first one
  std::uint64_t replies = 0;
};

class MitJointBus {
 public:
  static constexpr std::size_t kMaxJoints = 12;

  // Set-up: validates every joint (ranges, sign ±1, finite gains, unique ids) and installs a
  // receive filter for the motors' reply identifier.
  Status configure(can::Transport& bus, std::span<const JointConfig> joints, Nanos stale_after);

  std::size_t joint_count() const noexcept { return count_; }

  // Per-cycle calls. Each returns the number of frames the transport refused this call.
  int enter_motor_mode() noexcept;
  int exit_motor_mode() noexcept;
  // Position/velocity targets and feed-forward torque, in the joint frame (spans of
  // joint_count() values; a shorter span sends nothing and returns -1).
  int send_targets(std::span<const double> position, std::span<const double> velocity,
                   std::span<const double> torque) noexcept;
  // kp = 0 and each joint's damping_kd: the joints go soft and brake, the safe stop.
  int send_damping() noexcept;
  // Reads every waiting reply.
  void poll(Nanos now) noexcept;

  const JointMeasurement& measurement(std::size_t joint) const noexcept { return meas_[joint]; }
  // True when the joint has not answered within stale_after (or never).
  bool stale(std::size_t joint, Nanos now) const noexcept;
  bool any_stale(Nanos now) const noexcept;
  const can::Transport* transport() const noexcept { return bus_; }

 private:
  int send_payload(std::size_t joint, const Payload& payload) noexcept;

  can::Transport* bus_ = nullptr;
  std::array<JointConfig, kMaxJoints> joints_{};
  std::array<JointMeasurement, kMaxJoints> meas_{};
  std::size_t count_ = 0;
  Nanos stale_after_ = 0;
};

}  // namespace ace::mit
