#include "pipeline/recorder/episode_control.hpp"

#include "firmware_like/thread_plan.hpp"

#include <cctype>
#include <filesystem>
#include <utility>

namespace ace::recorder {

const char* to_string(EpisodeState s) noexcept {
  switch (s) {
    case EpisodeState::Recording:
      return "recording";
    case EpisodeState::Failed:
      return "failed";
    case EpisodeState::Idle:
      break;
  }
  return "idle";
}

EpisodeControl::EpisodeControl(Recorder& recorder, SessionConfig config)
    : recorder_(recorder), config_(std::move(config)) {
  worker_ = std::thread([this] {
    (void)rt::apply_thread_class(rt::ThreadClass::kRecorder, "rec_control");
    worker_main();
  });
}

EpisodeControl::~EpisodeControl() {
  {
    std::scoped_lock lock(mutex_);
    quit_ = true;
  }
  wake_.notify_one();
  worker_.join();
  if (recorder_.active()) (void)recorder_.stop();
}

void EpisodeControl::start() {
  post({Verb::Start, Outcome::Unknown, {}});
}
void EpisodeControl::stop() {
  post({Verb::Stop, Outcome::Unknown, {}});
}
void EpisodeControl::discard() {
  post({Verb::Discard, Outcome::Unknown, {}});
}
void EpisodeControl::mark(Outcome outcome) {
  post({Verb::Mark, outcome, {}});
}
void EpisodeControl::set_task(std::string task) {
  post({Verb::Task, Outcome::Unknown, std::move(task)});
}
void EpisodeControl::set_operator(std::string operator_name) {
  post({Verb::Operator, Outcome::Unknown, std::move(operator_name)});
}

void EpisodeControl::post(Request r) {
  {
    std::scoped_lock lock(mutex_);
    queue_.push_back(std::move(r));
  }
  wake_.notify_one();
}

void EpisodeControl::worker_main() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || !queue_.empty(); });
    if (queue_.empty()) return;  // quit with nothing left to do
    Request r = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    carry_out(r);
    lock.lock();
    busy_ = false;
    if (queue_.empty()) idle_.notify_all();
  }
}

std::string EpisodeControl::next_path() const {
  namespace fs = std::filesystem;
  long next = 0;
  std::error_code ec;
  for (fs::directory_iterator it(config_.folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string& p = config_.prefix;
    if (name.size() <= p.size() + 5 || name.compare(0, p.size(), p) != 0 ||
        name.compare(name.size() - 5, 5, ".hdf5") != 0)
      continue;
    const std::string digits = name.substr(p.size(), name.size() - p.size() - 5);
    bool numeric = digits.size() <= 9;
    for (char c : digits) numeric = numeric && std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (numeric) next = std::max(next, std::stol(digits) + 1);
  }
  return (fs::path(config_.folder) / (config_.prefix + std::to_string(next) + ".hdf5")).string();
}

void EpisodeControl::finish_request(std::string message, bool stopped) {
  std::scoped_lock lock(mutex_);
  message_ = std::move(message);
  if (stopped) ++recorded_;
  recording_ = recorder_.active();
}

void EpisodeControl::carry_out(const Request& r) {
  switch (r.verb) {
    case Verb::Start: {
      EpisodeConfig episode = config_.episode;
      episode.path = next_path();
      episode.overwrite = false;
      const Status s = recorder_.start(episode);
      if (s) {
        std::scoped_lock lock(mutex_);
        path_ = episode.path;
        outcome_ = Outcome::Unknown;
        started_ = monotonic_now();
      }
      return finish_request(s ? "recording " + episode.path : s.message());
    }
    case Verb::Stop: {
      const Status s = recorder_.stop();
      return finish_request(s ? "saved " + recorder_.last_path() : s.message(), s.is_ok());
    }
    case Verb::Discard: {
      const std::string path = recorder_.active() ? path_ : recorder_.last_path();
      const Status s = recorder_.discard();
      return finish_request(s ? "discarded " + path : s.message());
    }
    case Verb::Mark: {
      const Status s = recorder_.mark(r.outcome);
      if (s) {
        std::scoped_lock lock(mutex_);
        outcome_ = r.outcome;
      }
      return finish_request(s ? std::string("marked ") + to_string(r.outcome) : s.message());
    }
    case Verb::Task:
      config_.episode.metadata.task = r.text;
      return finish_request("task: " + r.text);
    case Verb::Operator:
      config_.episode.metadata.operator_name = r.text;
      return finish_request("operator: " + r.text);
  }
}

EpisodeStatus EpisodeControl::status() const {
  EpisodeStatus s;
  {
    std::scoped_lock lock(mutex_);
    s.path = path_;
    s.outcome = outcome_;
    s.started = started_;
    s.recorded = recorded_;
    s.pending = queue_.size() + (busy_ ? 1 : 0);
    s.message = message_;
    if (recording_) s.state = EpisodeState::Recording;
  }
  if (recorder_.failed()) {
    s.state = EpisodeState::Failed;
    s.message = recorder_.failure();
  }
  s.control = recorder_.counts(stream_index(Stream::Control));
  s.exo = recorder_.counts(stream_index(Stream::Exo));
  s.hand = recorder_.counts(stream_index(Stream::Hand));
  for (std::size_t i = 0; i < kMaxCameras; ++i) s.cameras[i] = recorder_.counts(camera_stream(i));
  return s;
}

void EpisodeControl::wait_idle() const {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

}  // namespace ace::recorder
