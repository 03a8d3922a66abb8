#include "app/run/render_bridge.hpp"

#include "firmware_like/thread_plan.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "hal/sim/sim_presets.hpp"
#include "hal/sim/sim_renderer.hpp"

namespace ace::app {

namespace {

// The floor of the arm's platform (humanoid arms hang from a torso) when the model is one of the
// simulated presets; else the arm's base height.
double floor_of(const std::string& model) {
  for (const sim::SimPreset& p : sim::sim_presets()) {
    const std::string tail = p.model_path;
    if (model.size() >= tail.size() &&
        model.compare(model.size() - tail.size(), tail.size(), tail) == 0)
      return p.floor_z;
  }
  return 0.0;
}

// The renderer's messages start with "render: ", which the caller's context already says.
std::string without_prefix(const Status& s) {
  const std::string& m = s.message();
  return m.rfind("render: ", 0) == 0 ? m.substr(8) : m;
}

std::string frame_name(std::uint64_t n) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06llu.png", static_cast<unsigned long long>(n));
  return name;
}

// Copies `tile` into `frame` with its left edge at column x0.
void place(const sim::RgbImage& tile, int x0, sim::RgbImage& frame) {
  const std::size_t row = static_cast<std::size_t>(tile.width) * 3;
  for (int y = 0; y < tile.height; ++y) {
    std::memcpy(frame.rgb.data() + (static_cast<std::size_t>(y) * frame.width + x0) * 3,
                tile.rgb.data() + static_cast<std::size_t>(y) * row, row);
  }
}

}  // namespace

struct RenderBridge::ArmView {
  std::string model;
  std::string tip;
  int hand_joints = 0;
  RobotStateChannel* channel = nullptr;
  // Made and opened on the render thread: its GL context belongs to that thread.
  std::unique_ptr<sim::SimRenderer> renderer;
  sim::RgbImage tile;
  robot::RobotState state;
};

Status parse_render_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  char* end = nullptr;
  if (x != std::string::npos) {
    const long w = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() + x) {
      const long h = std::strtol(text.c_str() + x + 1, &end, 10);
      if (*end == '\0' && x + 1 < text.size() && w >= 16 && w <= 4096 && h >= 16 && h <= 4096) {
        width = static_cast<int>(w);
        height = static_cast<int>(h);
        return Status::ok();
      }
    }
  }
  return Status::error("--render-size '" + text +
                       "': expected WIDTHxHEIGHT, each 16..4096 pixels (e.g. 640x480)");
}

Status RenderBridge::start(Pipeline& pipeline, const RenderSettings& settings) {
  if (active()) return Status::error("render: already started");
  if (!(settings.fps > 0.0 && settings.fps <= 1000.0))
    return Status::error("--render-fps must be in (0, 1000] frames per second");
  settings_ = settings;
  std::error_code ec;
  std::filesystem::create_directories(settings.folder, ec);
  if (ec || !std::filesystem::is_directory(settings.folder)) {
    return Status::error("--render " + settings.folder + ": cannot create the folder" +
                         (ec ? ": " + ec.message() : std::string()));
  }
  if (access(settings.folder.c_str(), W_OK) != 0)
    return Status::error("--render " + settings.folder + ": " + std::strerror(errno));

  std::vector<ArmView> arms;
  for (int r = 0; r < 2; ++r) {
    const RobotArmSettings& a = pipeline.config().arm[r];
    RobotStage* stage = pipeline.robot_stage(r);
    if (!a.enabled || stage == nullptr) continue;
    ArmView& v = arms.emplace_back();
    v.model = a.model;
    v.tip = a.tip;
    v.hand_joints = stage->chain_config().hand_count;
    v.channel = pipeline.enable_state_channel(r);
  }
  if (arms.empty()) return Status::error("--render: the configuration has no robot arm to draw");
  const int tile_width = settings.width / static_cast<int>(arms.size());
  if (tile_width < 16)
    return Status::error("--render-size: too narrow for " + std::to_string(arms.size()) + " arms");
  settings_.width = tile_width * static_cast<int>(arms.size());

  std::promise<Status> opened;
  std::future<Status> result = opened.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = false;
  }
  thread_ = std::thread(&RenderBridge::run, this, std::move(arms), std::move(opened));
  Status s = result.get();
  if (!s) {
    thread_.join();
    // The stages keep their channels: writing one nobody reads costs a copy and nothing else.
    return s;
  }
  return Status::ok();
}

bool RenderBridge::sleep_until(Nanos when) {
  std::unique_lock<std::mutex> lock(mutex_);
  const Nanos now = monotonic_now();
  if (when > now) wake_.wait_for(lock, std::chrono::nanoseconds(when - now), [&] { return quit_; });
  return !quit_;
}

void RenderBridge::run(std::vector<ArmView> arms, std::promise<Status> opened) {
  // Rendering competes with the loops for the CPU (llvmpipe rasterises on every core): the render
  // thread, and the rasteriser threads the GL context starts from it (they inherit the policy),
  // run only when nothing else wants the CPU.
  (void)rt::apply_thread_class(rt::ThreadClass::kRender, "render");
  const int tile_width = settings_.width / static_cast<int>(arms.size());
  for (ArmView& v : arms) {
    sim::RenderOptions o;
    o.width = tile_width;
    o.height = settings_.height;
    o.tip = v.tip;
    o.floor_z = floor_of(v.model);
    v.renderer = std::make_unique<sim::SimRenderer>();
    if (Status s = v.renderer->open(v.model, v.hand_joints, o); !s) {
      opened.set_value(
          Status::error("--render: cannot draw " + v.model + ": " + without_prefix(s)));
      return;
    }
    // llvmpipe compiles its shaders on the first frame (a second or more on a loaded host):
    // that happens here, before the run, not in the first frame time.
    if (Status s = v.renderer->render(robot::RobotState{}, v.tile); !s) {
      opened.set_value(
          Status::error("--render: cannot draw " + v.model + ": " + without_prefix(s)));
      return;
    }
  }
  opened.set_value(Status::ok());

  // The first frame waits for every arm's first state (the loops start after start()).
  for (ArmView& v : arms) {
    while (!v.channel->read_new(v.state)) {
      if (!sleep_until(monotonic_now() + kNanosPerMilli)) return;
    }
  }
  sim::RgbImage frame;
  frame.width = tile_width * static_cast<int>(arms.size());
  frame.height = settings_.height;
  frame.rgb.assign(static_cast<std::size_t>(frame.width) * frame.height * 3, 0);
  const Nanos period = static_cast<Nanos>(std::llround(1e9 / settings_.fps));
  const Nanos t0 = monotonic_now();
  std::uint64_t tick = 0;
  while (sleep_until(t0 + static_cast<Nanos>(tick) * period)) {
    for (std::size_t i = 0; i < arms.size(); ++i) {
      ArmView& v = arms[i];
      (void)v.channel->read_new(v.state);  // no newer state: the last one still holds
      if (Status s = v.renderer->render(v.state, v.tile); !s) {
        error_ = s.message();
        return;
      }
      place(v.tile, static_cast<int>(i) * tile_width, frame);
    }
    const std::uint64_t n = written_.load(std::memory_order_relaxed);
    if (Status s = sim::write_png(settings_.folder + "/" + frame_name(n), frame); !s) {
      error_ = "--render: " + s.message();
      return;
    }
    frame_ticks_.push_back(tick);
    written_.store(n + 1, std::memory_order_relaxed);
    // The frame time that has come by now is drawn next; the ones passed meanwhile are skipped.
    const auto due = static_cast<std::uint64_t>((monotonic_now() - t0) / period);
    const std::uint64_t next = std::max(tick + 1, due);
    skipped_.fetch_add(next - tick - 1, std::memory_order_relaxed);
    tick = next;
  }
  // Frame times up to the stop that were not drawn count as skipped too.
  const auto due = static_cast<std::uint64_t>((monotonic_now() - t0) / period) + 1;
  if (due > tick + 1) skipped_.fetch_add(due - tick - 1, std::memory_order_relaxed);
}

Status RenderBridge::stop() {
  if (!thread_.joinable()) return Status::ok();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
  stopped_ = true;
  if (!frame_ticks_.empty()) {
    // ffmpeg's concat demuxer takes each file's duration from the line after it and ignores the
    // last one's unless the file is listed again.
    std::ofstream list(settings_.folder + "/frames.ffconcat");
    list << "ffconcat version 1.0\n";
    const double seconds_per_tick = 1.0 / settings_.fps;
    for (std::size_t i = 0; i < frame_ticks_.size(); ++i) {
      const std::uint64_t ticks =
          i + 1 < frame_ticks_.size() ? frame_ticks_[i + 1] - frame_ticks_[i] : 1;
      list << "file '" << frame_name(i) << "'\nduration "
           << static_cast<double>(ticks) * seconds_per_tick << "\n";
    }
    list << "file '" << frame_name(frame_ticks_.size() - 1) << "'\n";
    if (!list) error_ = "--render: cannot write " + settings_.folder + "/frames.ffconcat";
  }
  return error_.empty() ? Status::ok() : Status::error(error_);
}

void RenderBridge::print_summary(std::FILE* out) const {
  std::fprintf(out,
               "  render: %llu frames written to %s at %.4g fps (%dx%d), %llu skipped "
               "(rendering slower than the frame rate)%s%s\n",
               static_cast<unsigned long long>(written()), settings_.folder.c_str(), settings_.fps,
               settings_.width, settings_.height, static_cast<unsigned long long>(skipped()),
               error_.empty() ? "" : "; stopped: ", error_.c_str());
}

}  // namespace ace::app
