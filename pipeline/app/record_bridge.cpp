#include "pipeline/app/record_bridge.hpp"

#include <chrono>

namespace ace::app {

Status RecordBridge::start(Pipeline& pipeline, const std::string& path) {
  pipeline_ = &pipeline;
  recorder::EpisodeConfig e;
  e.path = path;
  std::size_t dim = 0;
  for (int r = 0; r < 2; ++r) {
    RobotStage* s = pipeline.robot_stage(r);
    if (s == nullptr) continue;
    const auto& c = s->chain_config();
    width_[static_cast<std::size_t>(r)] = static_cast<std::size_t>(c.arm_count + c.hand_count);
    dim += width_[static_cast<std::size_t>(r)];
    trigger_arm_ = r;
  }
  if (dim > recorder::kMaxJoints) return Status::error("record: too many joints to record");
  e.qpos_dim = dim;
  e.action_dim = dim;
  e.metadata.platform = pipeline.config().platform;
  e.metadata.software_version = "ace-rt";
  recorder_ = std::make_unique<recorder::Recorder>();
  record_ = std::make_unique<recorder::ControlRecord>();
  if (Status s = recorder_->start(e); !s) return std::move(s).context("record");
  ring_ = &pipeline.enable_recording();
  path_ = path;
  quit_.store(false);
  thread_ = std::thread([this] { run(); });
  return Status::ok();
}

void RecordBridge::take(const SentCommandMsg& m) {
  const int arm = m.payload.arm;
  last_[static_cast<std::size_t>(arm)] = m.payload;
  have_[static_cast<std::size_t>(arm)] = true;
  if (arm != trigger_arm_) return;
  recorder::ControlRecord& c = *record_;
  c = recorder::ControlRecord{};
  c.stamp_ns = m.payload.sent;
  std::size_t k = 0;
  for (int r = 0; r < 2; ++r) {
    const SentCommand& s = last_[static_cast<std::size_t>(r)];
    const std::size_t w = width_[static_cast<std::size_t>(r)];
    if (w == 0) continue;
    for (std::size_t j = 0; j < w && k + j < recorder::kMaxJoints; ++j) {
      const bool arm_joint = j < s.command.arm_count;
      const std::size_t h = j - s.command.arm_count;
      c.action[k + j] = arm_joint ? s.command.arm[j] : s.command.hand[h];
      // Hands the robot does not measure record their command.
      c.qpos[k + j] = arm_joint                   ? s.measured.arm[j]
                      : h < s.measured.hand_count ? s.measured.hand[h]
                                                  : s.command.hand[h];
    }
    k += w;
  }
  c.faults = pipeline_->faults().active_bits();
  c.mode = static_cast<std::uint8_t>(pipeline_->config().mapping.mode);
  if (recorder_->sink().offer(c)) records_.fetch_add(1, std::memory_order_relaxed);
}

void RecordBridge::run() {
  SentCommandMsg m;
  while (!quit_.load(std::memory_order_relaxed)) {
    bool any = false;
    while (ring_->try_pop(m)) {
      take(m);
      any = true;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  while (ring_->try_pop(m)) take(m);
}

Status RecordBridge::stop() {
  if (!thread_.joinable()) return Status::ok();
  quit_.store(true);
  thread_.join();
  return recorder_->stop();
}

}  // namespace ace::app
