#pragma once
// `ace run --record`: carries the commands the robot stages sent (their recording ring) into
// the episode recorder (pipeline/recorder) on a thread of its own, one ControlRecord per
// command of the last enabled arm: qpos = measured joints, action = the command after the
// safety chain, both arms side by side (left first: arm joints, then hand joints). Never
// touches the control loop: a slow disk fills the recorder's rings, not the pipeline's.

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "firmware_like/status.hpp"
#include "pipeline/app/pipeline.hpp"
#include "pipeline/recorder/recorder.hpp"

namespace ace::app {

class RecordBridge {
 public:
  ~RecordBridge() { (void)stop(); }
  // After pipeline.build(), before pipeline.start().
  Status start(Pipeline& pipeline, const std::string& path);
  // After pipeline.stop(): drains what is left and closes the episode.
  Status stop();
  std::uint64_t records() const noexcept { return records_.load(std::memory_order_relaxed); }
  std::string path() const { return path_; }

 private:
  void run();
  void take(const SentCommandMsg& m);

  Pipeline* pipeline_ = nullptr;
  SentCommandRing* ring_ = nullptr;
  std::unique_ptr<recorder::Recorder> recorder_;
  std::unique_ptr<recorder::ControlRecord> record_;
  std::array<SentCommand, 2> last_{};
  std::array<bool, 2> have_{};
  std::array<std::size_t, 2> width_{};
  int trigger_arm_ = 1;
  std::atomic<bool> quit_{false};
  std::atomic<std::uint64_t> records_{0};
  std::thread thread_;
  std::string path_;
};

}  // namespace ace::app
