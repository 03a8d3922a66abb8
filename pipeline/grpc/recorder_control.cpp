#include "pipeline/grpc/recorder_control.hpp"

#include "firmware_like/clock.hpp"
#include "pipeline/recorder/metadata_text.hpp"

#include <utility>

namespace ace::grpc_stream {

namespace {

void add_counts(const recorder::StreamCounts& c, ControlStatus& s) {
  s.frames_written += c.written;
  s.frames_dropped += c.dropped;
}

}  // namespace

RecorderControl::RecorderControl(recorder::EpisodeControl& episodes, ModeHooks hooks)
    : episodes_(episodes), hooks_(std::move(hooks)) {}

ControlStatus RecorderControl::status() {
  const recorder::EpisodeStatus e = episodes_.status();
  ControlStatus s;
  s.state = e.state;
  s.episode_path = e.path;
  s.outcome = e.outcome;
  s.episodes_recorded = e.recorded;
  s.requests_pending = e.pending;
  s.message = e.message;
  if (e.state == recorder::EpisodeState::Recording && e.started > 0) {
    s.episode_seconds = static_cast<double>(monotonic_now() - e.started) * 1e-9;
  }
  add_counts(e.control, s);
  add_counts(e.exo, s);
  add_counts(e.hand, s);
  for (const auto& c : e.cameras) add_counts(c, s);
  s.mode = hooks_.mode ? hooks_.mode() : mapping::Mode::normal;
  s.started = hooks_.started ? hooks_.started() : false;
  s.estopped = hooks_.estopped ? hooks_.estopped() : false;
  {
    std::lock_guard lock(task_mutex_);
    s.task = task_;
  }
  return s;
}

Status RecorderControl::start_episode(const std::string& task, const std::string& operator_name) {
  // Refused whole, before anything is queued: an episode never starts under a name other than
  // the one asked for.
  if (Status s = recorder::check_metadata_text(task, "start episode: the task name"); !s) return s;
  if (Status s = recorder::check_metadata_text(operator_name, "start episode: the operator name");
      !s)
    return s;
  if (!task.empty()) (void)set_task(task);
  if (!operator_name.empty()) episodes_.set_operator(operator_name);
  episodes_.start();
  return Status::ok();
}

Status RecorderControl::stop_episode() {
  episodes_.stop();
  return Status::ok();
}

Status RecorderControl::discard_episode() {
  episodes_.discard();
  return Status::ok();
}

Status RecorderControl::mark_outcome(recorder::Outcome outcome) {
  if (outcome == recorder::Outcome::Unknown) {
    return Status::error("mark: the outcome must be success or failure");
  }
  episodes_.mark(outcome);
  return Status::ok();
}

Status RecorderControl::set_mode(mapping::Mode mode) {
  if (!hooks_.set_mode) return Status::error("mode switch: this run cannot change modes");
  return hooks_.set_mode(mode);
}

Status RecorderControl::estop() {
  if (!hooks_.estop) return Status::error("e-stop: this server drives no robot");
  hooks_.estop();
  return Status::ok();
}

Status RecorderControl::start_tracking() {
  if (!hooks_.start_tracking) return Status::error("start tracking: this server drives no robot");
  hooks_.start_tracking();
  return Status::ok();
}

Status RecorderControl::set_task(const std::string& task) {
  if (task.empty()) return Status::error("set task: the task name is empty");
  if (Status s = recorder::check_metadata_text(task, "set task: the task name"); !s) return s;
  episodes_.set_task(task);
  std::lock_guard lock(task_mutex_);
  task_ = task;
  return Status::ok();
}

}  // namespace ace::grpc_stream
