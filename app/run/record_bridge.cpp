#include "app/run/record_bridge.hpp"

#include "firmware_like/thread_plan.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/run/chain_settings.hpp"
#include "app/run/joint_names.hpp"
#include "pipeline/recorder/jpeg_codec.hpp"

namespace ace::app {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

}  // namespace

bool simulated_robot(const RunConfig& config) {
  return config.backend == BackendKind::sim || config.backend == BackendKind::xarm_mock;
}

ControlNames control_names(const RunConfig& config, const std::array<SideJoints, 2>& joints) {
  ControlNames out;
  for (int r = 0; r < 2; ++r) {
    const RobotArmSettings& a = config.arm[r];
    const SideJoints& j = joints[static_cast<std::size_t>(r)];
    if (j.arm + j.hand == 0) continue;
    const std::string side = r == 0 ? "left_" : "right_";
    for (const auto& n : arm_joint_names(a, j.arm)) {
      out.qpos.push_back(side + n + ".pos");
      out.action.push_back(side + n + ".pos");
    }
    if (j.hand == 0) continue;
    const bool measured = hand_measured(config, r);
    for (const auto& n : hand_joint_names(a, r, j.hand)) {
      out.qpos.push_back(side + n + (measured ? ".pos" : ".cmd"));
      out.action.push_back(side + n + ".pos");
    }
    out.hands += std::string(out.hands.empty() ? "" : "; ") + (r == 0 ? "left: " : "right: ") +
                 (measured ? "measured" : "commanded (the robot reports no hand joints)");
  }
  if (out.hands.empty()) out.hands = "none";
  return out;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t h = 0xcbf29ce484222325ull;
  char buffer[4096];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 0x100000001b3ull;
    }
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string config_hash(const RunConfig& config, const std::string& config_file) {
  if (!config_file.empty()) {
    const std::string h = file_hash(config_file);
    return h.empty() ? "unreadable " + config_file : "fnv1a64:" + h + " (" + config_file + ")";
  }
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : config.source + "/" + config.platform) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  char out[64];
  std::snprintf(out, sizeof out, "fnv1a64:%016llx (built-in)", static_cast<unsigned long long>(h));
  return out;
}

std::string calibration_summary(const RunConfig& config) {
  std::string out;
  for (int e = 0; e < 2; ++e) {
    const ExoArmSettings& a = config.exo[e];
    if (!a.enabled) continue;
    if (!out.empty()) out += "; ";
    out += e == 0 ? "left: " : "right: ";
    if (a.calibration.empty()) {
      // Without a file the angles are the servos' own; only the emulated arm is meant so.
      out += a.uncalibrated ? "UNCALIBRATED (raw servo angles)"
                            : "none (emulated exoskeleton, sign +1, offset 0)";
    } else {
      const std::string h = file_hash(a.calibration);
      out += a.calibration + (h.empty() ? " (unreadable)" : " fnv1a64:" + h);
    }
  }
  return out.empty() ? "none (no exoskeleton arm)" : out;
}

Status RecordBridge::start(Pipeline& pipeline, const RecordOptions& options, TapOutputs& tap) {
  if (episodes_) return Status::error("record: already started");
  pipeline_ = &pipeline;
  std::error_code ec;
  std::filesystem::create_directories(options.folder, ec);
  if (ec || !std::filesystem::is_directory(options.folder)) {
    return Status::error("record: cannot create the folder '" + options.folder + "'" +
                         (ec ? " (" + ec.message() + ")" : ""));
  }
  const RunConfig& config = pipeline.config();
  recorder::SessionConfig session;
  session.folder = options.folder;
  recorder::EpisodeConfig& e = session.episode;
  std::size_t dim = 0;
  std::string robot_sides;
  std::array<SideJoints, 2> joints{};
  for (int r = 0; r < 2; ++r) {
    RobotStage* s = pipeline.robot_stage(r);
    if (s == nullptr) continue;
    const auto& c = s->chain_config();
    width_[static_cast<std::size_t>(r)] = static_cast<std::size_t>(c.arm_count + c.hand_count);
    joints[static_cast<std::size_t>(r)] = {c.arm_count, c.hand_count};
    dim += width_[static_cast<std::size_t>(r)];
    trigger_arm_ = r;
    robot_sides += std::string(robot_sides.empty() ? "" : ",") + (r == 0 ? "left" : "right");
  }
  if (dim == 0) return Status::error("record: no robot arm to record");
  const std::string layout =
      robot_layout(pipeline.robot_stage(0) ? &pipeline.robot_stage(0)->chain_config() : nullptr,
                   pipeline.robot_stage(1) ? &pipeline.robot_stage(1)->chain_config() : nullptr);
  if (dim > recorder::kMaxJoints) return Status::error("record: too many joints to record");
  e.qpos_dim = dim;
  e.action_dim = dim;
  std::string exo_sides, hand_sides;
  for (int s = 0; s < 2; ++s) {
    const char* name = s == 0 ? "left" : "right";
    if (pipeline.exo_stage(s) != nullptr) {
      tap.exo[static_cast<std::size_t>(s)] = true;
      exo_sides += std::string(exo_sides.empty() ? "" : ",") + name;
    }
    if (pipeline.hand_stage(s) != nullptr) {
      tap.hand[static_cast<std::size_t>(s)] = true;
      hand_sides += std::string(hand_sides.empty() ? "" : ",") + name;
    }
  }
  const std::size_t wrists = (tap.exo[0] ? 1u : 0u) + (tap.exo[1] ? 1u : 0u);
  const std::size_t hands = (tap.hand[0] ? 1u : 0u) + (tap.hand[1] ? 1u : 0u);
  e.exo_dim = 6 * wrists;
  e.wrist_count = std::max<std::size_t>(wrists, 1);
  e.record_hand = hands > 0;
  e.hand_count = std::max<std::size_t>(hands, 1);
  // Each fed hand stage is one camera, on the wrist of the exoskeleton arm whose hand it shows.
  HandStage* camera_stages[2] = {nullptr, nullptr};
  std::string camera_sources[2];
  cameras_.clear();
  const bool tracked = tracks_frames(config.hand_source);
  for (int s = 0; s < 2 && tracked; ++s) {
    // Before the stages configure: the feeders do not exist yet, their settings do.
    const HandStage* stage = pipeline.hand_stage(s);
    if (stage == nullptr) continue;
    camera_stages[cameras_.size()] = pipeline.hand_stage(s);
    camera_sources[cameras_.size()] = describe_hand_input(config, stage->settings().input);
    cameras_.push_back(std::string(s == 0 ? "left" : "right") + "_wrist");
  }
  if (options.no_images) cameras_.clear();
  const RecordSettings& rs = config.record;
  std::string cameras_note = config.hand_source == HandSource::scripted
                                 ? "none: the hands are scripted, no camera delivers frames"
                                 : "none: this run's hand source delivers no camera frames";
  warning_.clear();
  if (options.no_images) {
    cameras_note = "none: recorded with --no-images";
  } else if (cameras_.empty()) {
    warning_ = "record: the episodes will carry no camera frames (" + cameras_note.substr(6) +
               "); ACT and LeRobot policies need /observations/images: record with --video or "
               "a camera, or say --no-images";
  }
  if (!cameras_.empty()) {
    if (rs.jpeg_quality > 0 && !recorder::jpeg_available()) {
      return Status::error(
          "record: JPEG frames need OpenCV's image codecs, which this build lacks; record raw "
          "frames with record.jpeg_quality: 0 (or --record-jpeg 0)");
    }
    e.cameras.clear();
    cameras_note.clear();
    for (std::size_t i = 0; i < cameras_.size(); ++i) {
      e.cameras.push_back({cameras_[i], static_cast<std::size_t>(rs.image_width),
                           static_cast<std::size_t>(rs.image_height)});
      cameras_note += (i > 0 ? "; " : "") + cameras_[i] + ": the frames of " + camera_sources[i] +
                      " the hand tracker took, scaled to " + std::to_string(rs.image_width) + "x" +
                      std::to_string(rs.image_height) + ", " +
                      (rs.jpeg_quality > 0 ? "JPEG quality " + std::to_string(rs.jpeg_quality)
                                           : std::string("raw RGB"));
    }
    e.jpeg_quality = rs.jpeg_quality;
  }
  recorder::EpisodeMetadata& md = e.metadata;
  md.platform = config.platform;
  md.config_hash = options.config_hash;
  md.calibration = calibration_summary(config);
  md.operator_name = options.operator_name;
  md.task = options.task;
  md.software_version = kSoftwareVersion;
  e.sim = simulated_robot(config);
  ControlNames names = control_names(config, joints);
  if (names.qpos.size() != dim) {  // a model that differs from the running chain: plain numbers
    names.qpos.clear();
    for (std::size_t i = 0; i < dim; ++i) names.qpos.push_back("joint_" + std::to_string(i + 1));
    names.action = names.qpos;
  }
  e.extra_attributes = {
      {"robot_sides", robot_sides},
      {"robot_layout", layout},
      {"exo_sides", exo_sides.empty() ? "none" : exo_sides},
      {"hand_sides", hand_sides.empty() ? "none" : hand_sides},
      {"hand_source", to_string(config.hand_source)},
      {"cameras", cameras_note},
      {"qpos_names", joined(names.qpos)},
      {"action_names", joined(names.action)},
      {"qpos_hands", names.hands},
      {"qvel",
       "filtered differentiation of the qpos columns: backward difference of consecutive "
       "robot states, first-order low-pass at 10 Hz (rad/s)"},
  };

  recorder_ = std::make_unique<recorder::Recorder>();
  record_ = std::make_unique<recorder::ControlRecord>();
  episodes_ = std::make_unique<recorder::EpisodeControl>(*recorder_, session);
  tap.sink = &recorder_->sink();
  for (std::size_t i = 0; i < cameras_.size(); ++i)
    camera_stages[i]->record_frames(recorder_->sink(), i, rs.image_width, rs.image_height);
  ring_ = &pipeline.enable_recording();
  quit_.store(false);
  thread_ = std::thread([this] {
    (void)rt::apply_thread_class(rt::ThreadClass::kRecorder, "record");
    run();
  });
  return Status::ok();
}

void RecordBridge::take(const SentCommandMsg& m) {
  const int arm = m.payload.arm;
  last_[static_cast<std::size_t>(arm)] = m.payload;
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
    velocity_[static_cast<std::size_t>(r)].update(s.measured.stamp != 0 ? s.measured.stamp : s.sent,
                                                  c.qpos + k, std::min(w, recorder::kMaxJoints - k),
                                                  c.qvel + k);
    k += w;
  }
  c.faults = pipeline_->faults().active_bits();
  c.mode = static_cast<std::uint8_t>(pipeline_->motion().mode());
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
  // Carries out what is queued and ends a running episode cleanly.
  episodes_->wait_idle();
  const bool recording = episodes_->status().state == recorder::EpisodeState::Recording;
  if (recording) {
    episodes_->stop();
    episodes_->wait_idle();
  }
  const recorder::EpisodeStatus s = episodes_->status();
  if (s.state == recorder::EpisodeState::Failed) return Status::error(s.message);
  return Status::ok();
}

}  // namespace ace::app
