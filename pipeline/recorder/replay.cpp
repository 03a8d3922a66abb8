#include "pipeline/recorder/replay.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ace::recorder {

namespace {

Status robot_failed(robot::RobotBackend& robot, robot::RobotError e, const char* during) {
  (void)robot.safe_stop();
  return Status::error(std::string("robot error during ") + during + ": " +
                       robot::robot_error_name(e) + " (" + robot::robot_error_message(e) + ")");
}

bool stopping(StopQuery stop) {
  return stop != nullptr && stop();
}

void fill(robot::RobotCommand& cmd, const double* row, const ReplayOptions& o) {
  cmd.arm_count = static_cast<std::uint8_t>(o.arm_joints);
  cmd.hand_count = static_cast<std::uint8_t>(o.hand_joints);
  for (std::size_t j = 0; j < o.arm_joints; ++j) cmd.arm[j] = row[j];
  for (std::size_t j = 0; j < o.hand_joints; ++j) cmd.hand[j] = row[o.arm_joints + j];
}

}  // namespace

Status replay_actions(const ActionTrack& track, robot::RobotBackend& robot, Clock& clock,
                      const ReplayOptions& o, ReplayReport& report, StopQuery stop) {
  report = ReplayReport{};
  report.rows = track.rows();
  report.recorded_s = track.duration_s();
  if (track.rows() == 0) return Status::error("the episode has no actions");
  if (o.arm_joints == 0 || o.arm_joints > robot::kMaxArmJoints ||
      o.hand_joints > robot::kMaxHandJoints || o.arm_joints + o.hand_joints > track.width)
    return Status::error("the episode's actions have " + std::to_string(track.width) +
                         " columns; cannot send " + std::to_string(o.arm_joints) + " arm and " +
                         std::to_string(o.hand_joints) + " hand targets from them");
  if (!(o.speed > 0) || !(o.max_rate_hz > 0) || !(o.approach_s >= 0))
    return Status::error("speed and rate must be positive, approach time not negative");
  if (robot.lifecycle() != robot::Lifecycle::Active)
    return Status::error("the robot must be active to replay");
  const Nanos period = static_cast<Nanos>(1e9 / o.max_rate_hz);

  // Where the robot stands now.
  robot::RobotState& state = report.last_state;
  const Nanos give_up = clock.now() + o.first_state_timeout;
  while (state.sequence == 0) {
    if (const robot::RobotError e = robot.poll(state); e != robot::RobotError::None)
      return robot_failed(robot, e, "the first state read");
    if (clock.now() > give_up) {
      (void)robot.safe_stop();
      return Status::error("the robot reported no state within the timeout");
    }
    clock.sleep_until(clock.now() + kNanosPerMilli);
  }
  if (state.arm_count < o.arm_joints)
    return Status::error("the robot reports " + std::to_string(state.arm_count) +
                         " arm joints, fewer than the " + std::to_string(o.arm_joints) +
                         " to replay");

  robot::RobotCommand cmd;
  const double* first = track.row(0);
  const std::array<double, robot::kMaxArmJoints> from = state.arm;
  const auto steps = static_cast<std::uint64_t>(std::ceil(o.approach_s * o.max_rate_hz));
  Nanos next = clock.now();
  for (std::uint64_t k = 1; k <= steps; ++k) {
    if (stopping(stop)) break;
    const double a = static_cast<double>(k) / static_cast<double>(steps);
    fill(cmd, first, o);
    for (std::size_t j = 0; j < o.arm_joints; ++j) cmd.arm[j] = from[j] + a * (first[j] - from[j]);
    next += period;
    clock.sleep_until(next);
    cmd.stamp = clock.now();
    if (const robot::RobotError e = robot.send(cmd); e != robot::RobotError::None)
      return robot_failed(robot, e, "the approach");
    if (const robot::RobotError e = robot.poll(state); e != robot::RobotError::None)
      return robot_failed(robot, e, "the approach");
    ++report.approach_commands;
  }

  const Nanos t0 = track.stamps.front();
  auto due = [&](std::size_t i, Nanos start) {
    return start + static_cast<Nanos>(static_cast<double>(track.stamps[i] - t0) / o.speed);
  };
  const Nanos start = clock.now();
  Nanos last_sent = start - period;
  Nanos first_sent = 0;
  for (std::size_t i = 0; i < track.rows() && !stopping(stop);) {
    clock.sleep_until(std::max(due(i, start), last_sent + period));
    const Nanos now = clock.now();
    while (i + 1 < track.rows() && due(i + 1, start) <= now) ++i;  // newest due row
    fill(cmd, track.row(i), o);
    cmd.stamp = now;
    if (const robot::RobotError e = robot.send(cmd); e != robot::RobotError::None)
      return robot_failed(robot, e, "the replay");
    if (const robot::RobotError e = robot.poll(state); e != robot::RobotError::None)
      return robot_failed(robot, e, "the replay");
    if (report.commands == 0) first_sent = now;
    report.max_lateness_ms =
        std::max(report.max_lateness_ms, static_cast<double>(now - due(i, start)) * 1e-6);
    report.replayed_s = static_cast<double>(now - first_sent) * 1e-9;
    ++report.commands;
    last_sent = now;
    ++i;
  }
  if (stopping(stop)) {
    (void)robot.safe_stop();
    return Status::error("replay stopped before the end");
  }
  return Status::ok();
}

}  // namespace ace::recorder
