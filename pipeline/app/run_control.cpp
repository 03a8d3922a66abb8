#include "pipeline/app/run_control.hpp"

#include <cstdio>
#include <filesystem>

namespace ace::app {

namespace {

const Status kNotRecording =
    Status::error("recording is off: start ace run with --record DIR to record episodes");

void add_counts(const recorder::StreamCounts& c, grpc_stream::ControlStatus& s) {
  s.frames_written += c.written;
  s.frames_dropped += c.dropped;
}

}  // namespace

recorder::EpisodeControl* RunControl::episodes() noexcept {
  return recording_ != nullptr && recording_->active() ? &recording_->episodes() : nullptr;
}

grpc_stream::ControlStatus RunControl::status() {
  grpc_stream::ControlStatus s;
  if (recorder::EpisodeControl* e = episodes()) {
    const recorder::EpisodeStatus es = e->status();
    s.state = es.state;
    s.episode_path = es.path;
    s.outcome = es.outcome;
    s.episodes_recorded = es.recorded;
    s.requests_pending = es.pending;
    s.message = es.message;
    add_counts(es.control, s);
    add_counts(es.exo, s);
    add_counts(es.hand, s);
    for (const auto& c : es.cameras) add_counts(c, s);
  } else {
    s.message = "recording is off";
  }
  s.mode = motion_.mode();
  s.started = motion_.started();
  return s;
}

Status RunControl::start_episode(const std::string& task, const std::string& operator_name) {
  recorder::EpisodeControl* e = episodes();
  if (e == nullptr) return kNotRecording;
  if (!task.empty()) e->set_task(task);
  if (!operator_name.empty()) e->set_operator(operator_name);
  e->start();
  return Status::ok();
}

Status RunControl::stop_episode() {
  recorder::EpisodeControl* e = episodes();
  if (e == nullptr) return kNotRecording;
  e->stop();
  return Status::ok();
}

Status RunControl::discard_episode() {
  recorder::EpisodeControl* e = episodes();
  if (e == nullptr) return kNotRecording;
  e->discard();
  return Status::ok();
}

Status RunControl::mark_outcome(recorder::Outcome outcome) {
  recorder::EpisodeControl* e = episodes();
  if (e == nullptr) return kNotRecording;
  if (outcome == recorder::Outcome::Unknown)
    return Status::error("mark: the outcome must be success or failure");
  e->mark(outcome);
  return Status::ok();
}

Status RunControl::set_mode(mapping::Mode mode) {
  return motion_.request_mode(mode);
}

std::string RunControl::record_status() {
  recorder::EpisodeControl* e = episodes();
  if (e == nullptr) return {};
  const recorder::EpisodeStatus s = e->status();
  const std::string file = std::filesystem::path(s.path).filename().string();
  char out[200];
  switch (s.state) {
    case recorder::EpisodeState::Recording: {
      const double t = static_cast<double>(monotonic_now() - s.started) * 1e-9;
      const std::uint64_t dropped = s.control.dropped + s.exo.dropped + s.hand.dropped;
      std::snprintf(out, sizeof out,
                    "REC %s %.1f s, %s, %llu dropped [x stop, d discard, y/n mark]", file.c_str(),
                    t, recorder::to_string(s.outcome), static_cast<unsigned long long>(dropped));
      break;
    }
    case recorder::EpisodeState::Failed:
      std::snprintf(out, sizeof out, "FAILED (%s) [r new episode]", s.message.c_str());
      break;
    case recorder::EpisodeState::Idle: {
      const std::string last =
          file.empty() ? "" : ", last " + file + " " + recorder::to_string(s.outcome);
      std::snprintf(out, sizeof out, "idle, %llu saved%s [r record, d discard, y/n mark]",
                    static_cast<unsigned long long>(s.recorded), last.c_str());
      break;
    }
  }
  return out;
}

}  // namespace ace::app
