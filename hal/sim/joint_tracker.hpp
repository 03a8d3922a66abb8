#pragma once
// Exact tracking of joint targets the way a position-controlled robot moves: each joint heads
// for its target as fast as its velocity and acceleration limits allow, and arrives at rest
// (a time-optimal bang-bang profile per joint, integrated at a fixed step). An infinite
// acceleration limit makes the joint move at its velocity limit from the first step.
//
// Allocation-free; every call is bounded by kMaxSubsteps integration steps.

#include <array>
#include <cstddef>
#include <span>

#include "hal/robot/command_chain_links.hpp"

namespace ace::sim {

class JointTracker {
 public:
  static constexpr std::size_t kMaxJoints = robot::kMaxChainJoints;
  // Longer advances are integrated with proportionally longer steps.
  static constexpr std::size_t kMaxSubsteps = 2000;

  // `limits.size()` joints, at rest at `q` (clamped into the position limits); the target is q.
  void reset(std::span<const double> q, std::span<const robot::JointLimits> limits) noexcept;
  // New targets (clamped into the position limits). Returns false (and keeps the old targets)
  // when the size is wrong or an entry is not finite.
  bool set_target(std::span<const double> target) noexcept;
  // Decelerate to rest as fast as the acceleration limits allow; the rest point becomes the
  // target.
  void brake() noexcept;
  // Advances the motion by `seconds` in steps of at most `step` seconds.
  void advance(double seconds, double step) noexcept;

  std::size_t size() const noexcept { return n_; }
  std::span<const double> position() const noexcept { return {q_.data(), n_}; }
  std::span<const double> velocity() const noexcept { return {v_.data(), n_}; }
  std::span<const double> target() const noexcept { return {target_.data(), n_}; }
  bool at_rest() const noexcept;

 private:
  void substep(double dt) noexcept;

  std::size_t n_ = 0;
  std::array<robot::JointLimits, kMaxJoints> limits_{};
  std::array<double, kMaxJoints> q_{};
  std::array<double, kMaxJoints> v_{};
  std::array<double, kMaxJoints> target_{};
};

}  // namespace ace::sim
