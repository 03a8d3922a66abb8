#pragma once
// The links of the command safety chain, each usable and testable on its own. They work on
// flat joint vectors (arm joints first, then hand joints) of at most kMaxChainJoints entries.

#include <array>
#include <atomic>
#include <cstddef>
#include <limits>
#include <span>

#include "firmware_like/clock.hpp"
#include "hal/robot/command_chain_reason.hpp"
#include "hal/robot/robot_types.hpp"

namespace ace::robot {

constexpr std::size_t kMaxChainJoints = kMaxArmJoints + kMaxHandJoints;

// Per-joint limits; an infinite value disables that limit.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();  // [rad] (or [m])
  double upper = std::numeric_limits<double>::infinity();
  double max_velocity = std::numeric_limits<double>::infinity();      // [rad/s]
  double max_acceleration = std::numeric_limits<double>::infinity();  // [rad/s^2]
};

// Finite check: true when no entry is NaN or infinite.
bool all_finite(std::span<const double> values) noexcept;

// Position limits: clamps each entry into [lower, upper]; true when any entry moved.
bool clamp_to_limits(std::span<double> q, std::span<const JointLimits> limits) noexcept;

// Velocity and acceleration limits between consecutive commands at a fixed period. Remembers the
// last output position and the velocity that led to it.
class RateLimiter {
 public:
  // Starts at rest at `q`.
  void reset(std::span<const double> q) noexcept;
  // Replaces each target with the nearest position reachable in one period `dt` [s]: the step
  // velocity is clamped to +-max_velocity, then its change to +-max_acceleration * dt. Returns
  // VelocityLimited / AccelerationLimited bits for the limits that acted.
  ChainReasons limit(std::span<double> target, std::span<const JointLimits> limits,
                     double dt) noexcept;
  // Hold: decelerates toward rest as fast as max_acceleration allows (at once when infinite)
  // and writes the resulting positions to `out`.
  void brake(std::span<double> out, std::span<const JointLimits> limits, double dt) noexcept;
  // Accepts `q` as the last output after a later link changed it (keeps the velocity consistent).
  void override_last(std::span<const double> q, double dt) noexcept;

  std::span<const double> position() const noexcept { return {q_.data(), n_}; }
  std::span<const double> velocity() const noexcept { return {v_.data(), n_}; }

 private:
  std::size_t n_ = 0;
  std::array<double, kMaxChainJoints> q_{};
  std::array<double, kMaxChainJoints> v_{};
};

// Command watchdog: a command counts from when it was stamped, or from when it was first seen
// if its stamp lies in the future (a wrong stamp must not keep the watchdog quiet).
class CommandWatchdog {
 public:
  void set_timeout(Nanos timeout) noexcept { timeout_ = timeout; }
  // Treats `now` as the time of the last fresh command (at enable).
  void arm(Nanos stamp, Nanos now) noexcept;
  // True when the newest command is older than the timeout.
  bool expired(Nanos stamp, Nanos now) noexcept;

 private:
  Nanos timeout_ = 0;
  Nanos last_stamp_ = 0;
  Nanos last_effective_ = 0;
};

// Safe enable: the largest per-joint distance between the first command and the measurement.
double max_abs_difference(std::span<const double> a, std::span<const double> b) noexcept;

// E-stop: set from any thread, cleared only by an explicit reset.
class EStopLatch {
 public:
  void trigger() noexcept { latched_.store(true, std::memory_order_release); }
  void reset() noexcept { latched_.store(false, std::memory_order_release); }
  bool latched() const noexcept { return latched_.load(std::memory_order_acquire); }

 private:
  std::atomic<bool> latched_{false};
};

}  // namespace ace::robot
