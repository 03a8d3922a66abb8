#pragma once
// Episode control for user interfaces (keyboard in `ace run`, the gRPC control service): every
// request returns at once and is carried out in order on this object's own thread, so that a
// caller never waits for file creation, the last flush or a deletion. The result of each
// request, and the state of the recorder, are read back with status().
//
// Episodes are numbered files <folder>/<prefix><n>.hdf5 (ALOHA's episode_<n>.hdf5); start()
// takes the lowest n above every existing one, so nothing is ever overwritten.
//
//   EpisodeControl control(recorder, {"/data/cups", "episode_", config});
//   control.start();                    // episode_0.hdf5
//   ...                                 // the control loop offers records to recorder.sink()
//   control.mark(Outcome::Success);
//   control.stop();                     // or control.discard()
//   EpisodeStatus s = control.status(); // state, file, counters, last message

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "pipeline/recorder/episode_config.hpp"
#include "pipeline/recorder/recorder.hpp"

namespace ace::recorder {

struct SessionConfig {
  std::string folder = ".";
  std::string prefix = "episode_";
  EpisodeConfig episode;  // streams, metadata, flush interval; its path is chosen per episode
};

enum class EpisodeState : std::uint8_t { Idle, Recording, Failed };
const char* to_string(EpisodeState s) noexcept;

struct EpisodeStatus {
  EpisodeState state = EpisodeState::Idle;
  std::string path;  // the current episode, else the last one
  Outcome outcome = Outcome::Unknown;
  Nanos started = 0;           // CLOCK_MONOTONIC start of the current or last episode
  std::uint64_t recorded = 0;  // episodes stopped cleanly by this object
  std::uint64_t pending = 0;   // requests not yet carried out
  std::string message;         // result of the last request, or why recording stopped
  StreamCounts control, exo, hand;
  StreamCounts cameras[kMaxCameras];
};

class EpisodeControl {
 public:
  EpisodeControl(Recorder& recorder, SessionConfig config);
  // Carries out the requests still queued, then stops a running episode cleanly.
  ~EpisodeControl();
  EpisodeControl(const EpisodeControl&) = delete;
  EpisodeControl& operator=(const EpisodeControl&) = delete;

  void start();
  void stop();
  void discard();  // the current episode, else the last one stopped
  void mark(Outcome outcome);
  // Used by the next start(): the task and operator may change between episodes.
  void set_task(std::string task);
  void set_operator(std::string operator_name);

  EpisodeStatus status() const;
  // Blocks until every request made so far is carried out (tests, orderly shutdown).
  void wait_idle() const;

 private:
  enum class Verb : std::uint8_t { Start, Stop, Discard, Mark, Task, Operator };
  struct Request {
    Verb verb;
    Outcome outcome = Outcome::Unknown;
    std::string text;
  };
  void post(Request r);
  void worker_main();
  void carry_out(const Request& r);
  std::string next_path() const;
  void finish_request(std::string message, bool stopped = false);

  Recorder& recorder_;
  SessionConfig config_;  // the worker's own copy
  mutable std::mutex mutex_;
  mutable std::condition_variable wake_, idle_;
  std::deque<Request> queue_;
  bool busy_ = false;
  bool quit_ = false;
  // Guarded by mutex_, published for status().
  std::string path_;
  Outcome outcome_ = Outcome::Unknown;
  Nanos started_ = 0;
  std::uint64_t recorded_ = 0;
  // Whether an episode is open, published together with recorded_: a status read between the
  // recorder closing a file and the count moving on would otherwise show Idle with the stopped
  // episode not yet counted.
  bool recording_ = false;
  std::string message_;
  std::thread worker_;
};

}  // namespace ace::recorder
