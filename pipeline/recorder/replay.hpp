#pragma once
// Streams an episode's recorded actions to a robot backend at the recorded timing.
//
// Before the first recorded action the robot is brought there from where it stands in a
// straight joint-space line over `approach_s` (a recording rarely starts where the robot is,
// and a controller refuses or, worse, executes a jump). Then row i is sent at
// start + (t_i - t_0) / speed, at most `max_rate_hz` commands per second: when several rows are
// due, only the newest is sent, as a live control loop would. Any robot error ends the replay
// with a safe stop.

#include <cstddef>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/robot/robot_backend.hpp"
#include "pipeline/recorder/action_track.hpp"

namespace ace::recorder {

struct ReplayOptions {
  double speed = 1.0;          // 2: twice as fast as recorded
  double max_rate_hz = 250.0;  // the xArm accepts servo_j at up to 250 Hz
  double approach_s = 2.0;
  std::size_t arm_joints = 7;   // the first action columns, as arm targets
  std::size_t hand_joints = 0;  // the columns after them, as hand targets
  Nanos first_state_timeout = kNanosPerSecond;
};

struct ReplayReport {
  std::uint64_t rows = 0;      // rows in the episode
  std::uint64_t commands = 0;  // commands sent for recorded rows (approach not included)
  std::uint64_t approach_commands = 0;
  double recorded_s = 0;           // duration of the recording
  double replayed_s = 0;           // first recorded command to last
  double max_lateness_ms = 0;      // latest a row was sent after its due time
  robot::RobotState last_state{};  // the robot's last reported state
};

// Asked between commands; true ends the replay early with a safe stop.
using StopQuery = bool (*)() noexcept;

// The backend must be Active.
Status replay_actions(const ActionTrack& track, robot::RobotBackend& robot, Clock& clock,
                      const ReplayOptions& options, ReplayReport& report, StopQuery stop = nullptr);

}  // namespace ace::recorder
