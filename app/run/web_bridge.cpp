#include "app/run/web_bridge.hpp"

#include <cstdio>

#include "app/run/app_faults.hpp"
#include "app/run/fault_sites.hpp"
#include "app/run/json_out.hpp"
#include "app/run/pipeline.hpp"
#include "pipeline/web/web_request.hpp"

namespace ace::app {

namespace {

using json_out::field;
using json_out::key;

const char* state_name(recorder::EpisodeState s) {
  switch (s) {
    case recorder::EpisodeState::Idle:
      return "idle";
    case recorder::EpisodeState::Recording:
      return "recording";
    case recorder::EpisodeState::Failed:
      return "failed";
  }
  return "unknown";
}

void loop_object(std::string& out, const char* name, const LiveLoopFigures& l) {
  if (!l.present) return;
  key(out, name);
  out += '{';
  field(out, "rate_hz", l.rate_hz);
  field(out, "period_error_p99_us", static_cast<double>(l.period_error_p99) * 1e-3);
  field(out, "max_cycle_us", static_cast<double>(l.max_cycle) * 1e-3);
  field(out, "overruns", l.overruns);
  field(out, "missed", l.missed);
  out += '}';
}

// Microseconds for every channel: the page scales each plot itself.
void figures_json(std::string& out, const LiveFigures& f) {
  key(out, "loops");
  out += '{';
  loop_object(out, "control", f.control);
  loop_object(out, "vision_left", f.vision[0]);
  loop_object(out, "vision_right", f.vision[1]);
  out += '}';
  key(out, "latency");
  out += '[';
  for (std::size_t i = 0; i < f.latency.size(); ++i) {
    const LiveLatencyFigure& l = f.latency[i];
    if (!l.seen) continue;
    if (out.back() != '[') out += ',';
    out += '{';
    field(out, "name", std::string(latency_name(static_cast<Latency>(i))));
    field(out, "newest_us", static_cast<double>(l.newest) * 1e-3);
    field(out, "peak_us", static_cast<double>(l.peak) * 1e-3);
    out += '}';
  }
  out += ']';
}

web::WebReply answer(const Status& s, const char* done) {
  return {s.is_ok(), s.is_ok() ? std::string(done) : s.message()};
}

}  // namespace

WebBridge::WebBridge(Pipeline& pipeline, RunControl& control)
    : pipeline_(pipeline), control_(control), started_(monotonic_now()) {}

void WebBridge::publish_status_line(const char* line) {
  std::lock_guard lock(line_mutex_);
  line_ = line;
}

void WebBridge::publish_figures(const LiveFigures& figures) {
  std::lock_guard lock(line_mutex_);
  figures_ = figures;
}

std::string WebBridge::state_json() {
  const grpc_stream::ControlStatus s = control_.status();
  std::string out = "{";
  field(out, "platform", pipeline_.config().platform);
  field(out, "uptime_s", static_cast<double>(monotonic_now() - started_) * 1e-9);
  {
    std::lock_guard lock(line_mutex_);
    field(out, "status_line", line_);
    figures_json(out, figures_);
  }
  field(out, "mode", std::string(mapping::to_string(s.mode)));
  field(out, "tracking", s.started);
  field(out, "estopped", s.estopped);
  key(out, "recording");
  out += '{';
  field(out, "state", std::string(state_name(s.state)));
  field(out, "episode", s.episode_path);
  field(out, "outcome", std::string(recorder::to_string(s.outcome)));
  field(out, "seconds", s.episode_seconds);
  field(out, "recorded", s.episodes_recorded);
  field(out, "pending", s.requests_pending);
  field(out, "frames_written", s.frames_written);
  field(out, "frames_dropped", s.frames_dropped);
  field(out, "task", s.task);
  field(out, "message", s.message);
  out += '}';
  key(out, "robots");
  out += '[';
  for (int r = 0; r < 2; ++r) {
    const RobotStage* stage = pipeline_.robot_stage(r);
    if (stage == nullptr) continue;
    if (out.back() != '[') out += ',';
    out += '{';
    field(out, "arm", std::string(r == 0 ? "left" : "right"));
    field(out, "commands_sent", stage->sent());
    field(out, "stopped", stage->stopped());
    field(out, "estop_latched", stage->chain().estop_latched());
    out += '}';
  }
  out += ']';
  scene_.append_json(out);
  cameras_.append_json(out);
  key(out, "faults");
  out += '[';
  const AppFaults& faults = pipeline_.faults();
  for (int f = 0; f < static_cast<int>(AppFault::Count); ++f) {
    const auto fault = static_cast<AppFault>(f);
    if (!faults.latched(fault)) continue;
    if (out.back() != '[') out += ',';
    out += '{';
    field(out, "name", std::string(app_fault_name(fault)));
    field(out, "active", faults.active(fault));
    field(out, "count", std::uint64_t{faults.count(fault)});
    field(out, "where", fault_sites(pipeline_, fault));
    field(out, "message", std::string(app_fault_message(fault)));
    out += '}';
  }
  out += "]}";
  return out;
}

web::WebReply WebBridge::control(const std::string& action, const std::string& argument) {
  if (action == "estop") return answer(control_.estop(), "emergency stop latched");
  if (action == "start_tracking") return answer(control_.start_tracking(), "start requested");
  if (action == "start_episode") return answer(control_.start_episode("", ""), "start queued");
  if (action == "stop_episode") return answer(control_.stop_episode(), "stop queued");
  if (action == "discard_episode") return answer(control_.discard_episode(), "discard queued");
  if (action == "mark_success") {
    return answer(control_.mark_outcome(recorder::Outcome::Success), "marked success");
  }
  if (action == "mark_failure") {
    return answer(control_.mark_outcome(recorder::Outcome::Failure), "marked failure");
  }
  if (action == "mode_normal") return answer(control_.set_mode(mapping::Mode::normal), "normal");
  if (action == "mode_mirror") return answer(control_.set_mode(mapping::Mode::mirror), "mirror");
  if (action == "mode_bimanual") {
    return answer(control_.set_mode(mapping::Mode::bimanual), "bimanual");
  }
  if (action == "set_task") {
    if (argument.empty()) return {false, "set task: the task name is empty"};
    return answer(control_.set_task(argument), "task set for the next episode");
  }
  return {false, "unknown control '" + action + "'"};
}

}  // namespace ace::app
