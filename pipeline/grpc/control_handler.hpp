#pragma once
// What the control service acts on. `ace run` implements it over its episode recorder and
// mode switch (app::RunControl, over RecorderControl); tests and `ace stream` use their own. Called
// from the gRPC server's threads: implementations must be thread-safe and must not wait for the
// control loop or the disk.

#include <cstdint>
#include <string>

#include "firmware_like/status.hpp"
#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/recorder/episode_config.hpp"
#include "pipeline/recorder/episode_control.hpp"

namespace ace::grpc_stream {

struct ControlStatus {
  recorder::EpisodeState state = recorder::EpisodeState::Idle;
  std::string episode_path;
  recorder::Outcome outcome = recorder::Outcome::Unknown;
  std::uint64_t episodes_recorded = 0;
  std::uint64_t requests_pending = 0;
  std::string message;
  mapping::Mode mode = mapping::Mode::normal;
  bool started = false;
  std::uint64_t frames_written = 0;  // every stream of the current or last episode
  std::uint64_t frames_dropped = 0;
  bool estopped = false;
  std::string task;
  double episode_seconds = 0.0;  // how long the current episode has recorded (0: none running)
};

class ControlHandler {
 public:
  virtual ~ControlHandler() = default;
  virtual ControlStatus status() = 0;
  // Empty task or operator: keep the previous ones. An error Status is a refusal; its
  // message goes back to the client.
  virtual Status start_episode(const std::string& task, const std::string& operator_name) = 0;
  virtual Status stop_episode() = 0;
  virtual Status discard_episode() = 0;
  virtual Status mark_outcome(recorder::Outcome outcome) = 0;
  virtual Status set_mode(mapping::Mode mode) = 0;
  // A handler without a robot (ace stream, tests) refuses these; `ace run` acts on them.
  virtual Status estop() { return Status::error("e-stop: this server drives no robot"); }
  virtual Status start_tracking() {
    return Status::error("start tracking: this server drives no robot");
  }
  virtual Status set_task(const std::string& task) {
    (void)task;
    return Status::error("set task: this server records no episodes");
  }
};

}  // namespace ace::grpc_stream
