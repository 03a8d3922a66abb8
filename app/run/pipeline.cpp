#include "app/run/pipeline.hpp"

#include "app/run/joint_names.hpp"

#include <unistd.h>

#include <cmath>
#include <cstring>

#include "app/run/backend_factory.hpp"
#include "app/run/chain_settings.hpp"
#include "app/run/wire_backends.hpp"
#include "firmware_like/interrupt_load.hpp"
#include "firmware_like/report.hpp"
#include "hal/dynamixel/emulator_motion.hpp"
#include "hal/h1_dds/h1_dds_arm.hpp"
#include "hal/xarm/xarm_backend.hpp"

namespace ace::app {

namespace {

const char* side_name(int s) {
  return s == 0 ? "left" : "right";
}

Nanos period_of(double hz) {
  return static_cast<Nanos>(std::llround(1e9 / hz));
}

}  // namespace

Pipeline::Pipeline() = default;

Pipeline::~Pipeline() {
  stop();
  // Backends before their mocks: a backend's finalize may still talk to the mock.
  for (auto& b : backends_) b.reset();
  for (auto& m : mocks_) {
    if (m) m->stop();
  }
  for (auto& e : emulators_) {
    if (e) e->stop();
  }
}

Status Pipeline::build_exo(int e) {
  const ExoArmSettings& a = config_.exo[e];
  if (!a.enabled) return Status::ok();
  std::string port = a.port;
  if (config_.exo_source == ExoSource::emulator) {
    dxl::EmulatorOptions o;
    if (!a.motion_csv.empty()) {
      if (Status s = dxl::load_angle_csv(a.motion_csv, o.motion); !s) {
        return std::move(s).context(std::string("exo.") + side_name(e) + ".motion_csv");
      }
    } else {
      o.motion = dxl::human_motion(static_cast<unsigned>(a.motion_seed));
    }
    emulators_[static_cast<std::size_t>(e)] = std::make_unique<dxl::Emulator>();
    if (Status s = emulators_[static_cast<std::size_t>(e)]->start(o); !s) {
      return std::move(s).context(std::string("exo.") + side_name(e) + " emulator");
    }
    port = emulators_[static_cast<std::size_t>(e)]->path();
  }
  ExoStageConfig c;
  c.name = e == 0 ? "exo_left" : "exo_right";
  c.port = port;
  c.model_file = a.model;
  c.calibration_file = a.calibration;
  c.stale_after = static_cast<Nanos>(config_.exo_stale_after_ms * 1e6);
  // The emulator answers at once over its pty: a lost reply must not cost the loop its period.
  if (config_.exo_source == ExoSource::emulator) {
    c.cycle_timeout = period_of(config_.rate_hz) * 3 / 10;
    c.simulated = true;
  }
  wrist_rings_[static_cast<std::size_t>(e)] = std::make_unique<WristRing>();
  exo_[static_cast<std::size_t>(e)] = std::make_unique<ExoStage>(
      c, *wrist_rings_[static_cast<std::size_t>(e)], faults_, *telemetry_);

  // One camera per exoskeleton arm, each with its own feeder: an arm without one (no video or
  // device for it) has no hand stage, so its hand holds.
  const bool tracked = tracks_frames(config_.hand_source);
  const HandInputSettings* input = tracked ? hand_input_of(config_, e) : nullptr;
  if (config_.hand_source != HandSource::none && (!tracked || input != nullptr)) {
    const int r =
        static_cast<int>(mapping::robot_side(config_.mapping.mode, static_cast<mapping::Side>(e)));
    const bool drives = (e == 0 ? config_.mapping.left.enabled : config_.mapping.right.enabled) &&
                        config_.arm[r].enabled;
    HandStageConfig h;
    h.name = e == 0 ? "hand_left" : "hand_right";
    h.source = config_.hand_source;
    h.effector = drives ? config_.arm[r].end_effector : EndEffector::none;
    h.robot_left = r == 0;
    h.phase_s = config_.script_phase_s;
    h.script_offset_s = e == 0 ? 0.0 : 0.37 * config_.script_phase_s;
    if (input != nullptr) h.input = *input;
    h.model_dir = config_.model_dir;
    h.model = config_.hand_model;
    h.detector = config_.hand_detector;
    h.split_detection = config_.hand_split_detection;
    h.threads = config_.hand_threads;
    h.precision = config_.hand_precision;
    h.custom_models = config_.hand_custom_models;
    h.faults = &faults_;
    h.tracked_side = e == 0 ? hand::HandSide::kLeft : hand::HandSide::kRight;
    h.latency = e == 0 ? Latency::hand_left : Latency::hand_right;
    h.camera_site = static_cast<unsigned>(e);
    h.lost_cameras = &lost_cameras_;
    hand_channels_[static_cast<std::size_t>(e)] = std::make_unique<HandChannel>();
    hands_[static_cast<std::size_t>(e)] =
        std::make_unique<HandStage>(h, *hand_channels_[static_cast<std::size_t>(e)], *telemetry_);
  }
  return Status::ok();
}

Status Pipeline::build_robot_arm(int r) {
  const RobotArmSettings& a = config_.arm[r];
  if (!a.enabled) return Status::ok();
  const std::string where = std::string("robot.") + side_name(r);
  const Nanos ik_budget = static_cast<Nanos>(0.25e9 / config_.rate_hz);
  auto& solver = solvers_[static_cast<std::size_t>(r)];
  if (Status s = make_arm_solver(a.model, a.tip, ik_budget, solver); !s) {
    return std::move(s).context(where + ".model");
  }
  const int send_every = command_send_every(config_);
  robot::ChainConfig chain;
  if (Status s = arm_chain_config(config_, r, *solver, chain); !s) return s;
  hand_joints_[static_cast<std::size_t>(r)] = chain.hand_count;

  RobotBackendParts parts;
  if (Status s = make_robot_backend(config_, r, chain, solver->dof(), parts); !s) return s;
  backends_[static_cast<std::size_t>(r)] = std::move(parts.backend);
  mocks_[static_cast<std::size_t>(r)] = std::move(parts.mock);
  sims_[static_cast<std::size_t>(r)] = parts.sim;
  RobotStageConfig rc;
  rc.name = r == 0 ? "robot_left" : "robot_right";
  rc.side = r;
  rc.chain = chain;
  rc.send_every = send_every;
  if (config_.backend == BackendKind::h1_can) {
    rc.backend_stale_after = static_cast<Nanos>(config_.arm[r].h1.stale_after_ms * 1e6);
  }
  command_rings_[static_cast<std::size_t>(r)] = std::make_unique<CommandRing>();
  robots_[static_cast<std::size_t>(r)] = std::make_unique<RobotStage>(
      rc, *backends_[static_cast<std::size_t>(r)], *command_rings_[static_cast<std::size_t>(r)],
      faults_, *telemetry_);
  robots_[static_cast<std::size_t>(r)]->set_base_drive(parts.base);
  return Status::ok();
}

// The priority plan for this run's threads, set before any of them starts (the record and render
// bridges start theirs after build()).
Status Pipeline::set_thread_plan() {
  const int cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  // Only asked for, below four cores, and where nothing else places the control loop.
  const bool look =
      config_.quiet_cpu && cpus < 4 && !config_.flat_thread_plan && config_.control_cpu < 0;
  const std::vector<rt::CpuInterrupts> interrupts =
      look ? rt::device_interrupts_per_cpu(rt::read_proc_interrupts())
           : std::vector<rt::CpuInterrupts>{};
  const int quiet_cpu = rt::quietest_cpu(interrupts);
  plan_note_.clear();
  if (quiet_cpu >= 0) {
    plan_note_ = "control loop on CPU " + std::to_string(quiet_cpu) +
                 ", the one the devices interrupt least (since boot:";
    for (const rt::CpuInterrupts& c : interrupts) {
      plan_note_ += " CPU " + std::to_string(c.cpu) + " " + std::to_string(c.count);
    }
    plan_note_ += ")";
  }
  rt::ThreadPlan plan =
      config_.flat_thread_plan
          ? rt::flat_thread_plan()
          : rt::default_thread_plan(cpus, config_.control_fifo_priority, quiet_cpu);
  std::uint64_t mask = 0;
  std::string why;
  if (!config_.vision_cpus.empty()) {
    if (!rt::parse_cpu_list(config_.vision_cpus, cpus, mask, why)) {
      return Status::error("loops.vision_cpus: " + why);
    }
    plan[rt::ThreadClass::kVision].cpu_mask = mask;
  }
  if (!config_.other_cpus.empty()) {
    if (!rt::parse_cpu_list(config_.other_cpus, cpus, mask, why)) {
      return Status::error("loops.other_cpus: " + why);
    }
    for (auto c :
         {rt::ThreadClass::kRecorder, rt::ThreadClass::kService, rt::ThreadClass::kRender}) {
      plan[c].cpu_mask = mask;
    }
  }
  if (config_.control_cpu >= 0 && config_.control_cpu < 64) {
    plan[rt::ThreadClass::kControl].cpu_mask = std::uint64_t{1} << config_.control_cpu;
  }
  rt::set_thread_plan(plan);
  return Status::ok();
}

Status Pipeline::build(const RunConfig& config) {
  if (built_) return Status::error("pipeline already built");
  if (Status s = validate(config); !s) return s;
  config_ = config;
  if (Status s = resolve_exo_calibrations(config_, calibration_notes_); !s) return s;
  if (Status s = set_thread_plan(); !s) return s;
  telemetry_ = std::make_unique<LatencyTelemetry>();
  for (int e = 0; e < 2; ++e) {
    if (Status s = build_exo(e); !s) return s;
  }
  for (int r = 0; r < 2; ++r) {
    if (Status s = build_robot_arm(r); !s) return s;
  }
  MotionInputs io;
  for (int s = 0; s < 2; ++s) {
    io.wrist[s] = wrist_rings_[static_cast<std::size_t>(s)].get();
    io.exo[s] = exo_[static_cast<std::size_t>(s)].get();
    io.hand[s] = hand_channels_[static_cast<std::size_t>(s)].get();
    io.command[s] = command_rings_[static_cast<std::size_t>(s)].get();
    io.solver[s] = solvers_[static_cast<std::size_t>(s)].get();
    io.robot[s] = robots_[static_cast<std::size_t>(s)].get();
    io.hand_joints[s] = hand_joints_[static_cast<std::size_t>(s)];
  }
  motion_ = std::make_unique<MotionStage>(config_, io, faults_, *telemetry_);

  LoopConfig cc;
  cc.name = "control";
  cc.period = period_of(config_.rate_hz);
  cc.fifo_priority = config_.control_fifo_priority;
  cc.cpu = config_.control_cpu;
  cc.spin = static_cast<Nanos>(config_.control_spin_us * 1000.0);
  control_ = std::make_unique<Loop>(cc, clock_, &loop_faults_);
  ExecutiveOptions exec_options;
  exec_options.lock_memory = config_.lock_memory;
  executive_ = std::make_unique<Executive>(exec_options);
  for (auto& x : exo_) {
    if (x) {
      if (Status s = control_->add(*x); !s) return s;
    }
  }
  if (Status s = control_->add(*motion_); !s) return s;
  for (auto& r : robots_) {
    if (r) {
      if (Status s = control_->add(*r); !s) return s;
    }
  }
  if (Status s = executive_->add(*control_); !s) return s;
  // A vision loop per camera, each on its own thread below the control loop: a slow tracker
  // drops its own camera's frames and never delays the other camera.
  for (int s = 0; s < 2; ++s) {
    auto& h = hands_[static_cast<std::size_t>(s)];
    if (!h) continue;
    auto& loop = vision_[static_cast<std::size_t>(s)];
    LoopConfig vc;
    vc.name = s == 0 ? "vision_left" : "vision_right";
    vc.period = period_of(config_.vision_rate_hz);
    vc.thread_class = rt::ThreadClass::kVision;
    // A scripted hand is computed on the loop's own clock, once a period.
    vc.polls = tracks_frames(h->settings().source) ? config_.vision_polls : 1;
    loop = std::make_unique<Loop>(vc, clock_, &loop_faults_);
    if (Status st = loop->add(*h); !st) return st;
    if (Status st = executive_->add(*loop); !st) return st;
  }
  built_ = true;
  return Status::ok();
}

SentCommandRing& Pipeline::enable_recording() {
  if (!record_ring_) record_ring_ = std::make_unique<SentCommandRing>();
  for (auto& r : robots_) {
    if (r) r->set_record_ring(record_ring_.get());
  }
  return *record_ring_;
}

RobotStateChannel* Pipeline::enable_state_channel(int robot_side) {
  const auto r = static_cast<std::size_t>(robot_side);
  if (!robots_[r]) return nullptr;
  if (!state_channels_[r]) state_channels_[r] = std::make_unique<RobotStateChannel>();
  robots_[r]->set_state_channel(state_channels_[r].get());
  return state_channels_[r].get();
}

RobotStateChannel* Pipeline::enable_console_state_channel(int robot_side) {
  const auto r = static_cast<std::size_t>(robot_side);
  if (!robots_[r]) return nullptr;
  if (!console_state_channels_[r])
    console_state_channels_[r] = std::make_unique<RobotStateChannel>();
  robots_[r]->set_console_state_channel(console_state_channels_[r].get());
  return console_state_channels_[r].get();
}

TargetChannel* Pipeline::enable_target_channel() {
  if (!motion_) return nullptr;
  if (!target_channel_) target_channel_ = std::make_unique<TargetChannel>();
  motion_->set_target_channel(target_channel_.get());
  return target_channel_.get();
}

PreviewChannel* Pipeline::enable_camera_preview(int exo_side, Nanos interval) {
  const auto e = static_cast<std::size_t>(exo_side);
  HandStage* stage = hands_[e].get();
  if (stage == nullptr || !tracks_frames(stage->settings().source)) {
    return nullptr;
  }
  if (!preview_channels_[e]) preview_channels_[e] = std::make_unique<PreviewChannel>();
  stage->set_preview_channel(preview_channels_[e].get(), interval);
  return preview_channels_[e].get();
}

Status Pipeline::enable_tap(const TapOutputs& outputs) {
  if (!built_ || started_) return Status::error("tap: after build(), before start()");
  if (tap_) return Status::error("tap: already enabled");
  tap_ = std::make_unique<TapStage>(*motion_, outputs);
  return control_->add(*tap_);
}

Status Pipeline::enable_ros_tap(ros2::RosFrameChannel& channel, std::uint64_t every) {
  if (!built_ || started_) return Status::error("ros2 tap: after build(), before start()");
  if (ros_tap_) return Status::error("ros2 tap: already enabled");
  RosTapInputs in;
  in.motion = motion_.get();
  for (int r = 0; r < 2; ++r) {
    in.robots[static_cast<std::size_t>(r)] = robots_[static_cast<std::size_t>(r)].get();
    in.hand_measured[static_cast<std::size_t>(r)] = hand_measured(config_, r);
  }
  for (int e = 0; e < 2; ++e) in.exo[static_cast<std::size_t>(e)] = config_.exo[e].enabled;
  ros_tap_ = std::make_unique<RosTapStage>(in, channel, every);
  return control_->add(*ros_tap_);
}

void Pipeline::set_record_status(const char* text) noexcept {
  std::snprintf(record_status_.data(), record_status_.size(), "%s", text);
}

Status Pipeline::start() {
  if (!built_) return Status::error("pipeline not built");
  if (Status s = executive_->start(); !s) return s;
  started_ = true;
  return Status::ok();
}

void Pipeline::stop() noexcept {
  if (executive_) executive_->stop();
}

void Pipeline::trigger_estop() noexcept {
  for (auto& r : robots_) {
    if (r) r->trigger_estop();
  }
}

void Pipeline::request_start() noexcept {
  if (motion_) motion_->request_start();
}

bool Pipeline::failed() const noexcept {
  for (const auto& r : robots_) {
    if (r && r->link_lost()) return true;
  }
  return false;
}

std::string Pipeline::failure() const {
  for (int s = 0; s < 2; ++s) {
    const auto& r = robots_[static_cast<std::size_t>(s)];
    if (r && r->link_lost()) {
      const robot::RobotBackend& b = *backends_[static_cast<std::size_t>(s)];
      const robot::RobotError e = r->link_error();
      if (e == robot::RobotError::StateNonFinite || e == robot::RobotError::StateOutOfRange ||
          e == robot::RobotError::TrackingError) {
        char detail[200];
        robot::format_state_fault(b.state_fault(), b.state_check(), detail, sizeof detail);
        return std::string("robot state fault on the ") + side_name(s) +
               " arm: " + robot::robot_error_name(e) + " (" + robot::robot_error_message(e) + "; " +
               detail + "); the robot was stopped";
      }
      std::string code;
      if (const auto* x = dynamic_cast<const xarm::XarmBackend*>(
              backends_[static_cast<std::size_t>(s)].get())) {
        if (x->controller_error() != 0)
          code = ", controller error code " + std::to_string(x->controller_error());
      } else if (const auto* h =
                     dynamic_cast<const H1Arm*>(backends_[static_cast<std::size_t>(s)].get())) {
        code = std::string(", ") + h1::h1_fault_name(h->fault());
      } else if (const auto* z =
                     dynamic_cast<const Z1OnB1*>(backends_[static_cast<std::size_t>(s)].get())) {
        code = std::string(", ") + unitree::b1z1_fault_name(z->fault());
      } else if (const auto* d = dynamic_cast<const h1dds::H1DdsArm*>(
                     backends_[static_cast<std::size_t>(s)].get())) {
        code = std::string(", ") + h1dds::h1_dds_fault_name(d->fault());
      }
      return std::string("robot link lost on the ") + side_name(s) +
             " arm: " + robot::robot_error_name(r->link_error()) + " (" +
             robot::robot_error_message(r->link_error()) + code + "); the robot was stopped";
    }
  }
  return {};
}

std::uint64_t Pipeline::allocations_after_start() const noexcept {
  std::uint64_t n = 0;
  if (control_) n += control_->counters().allocations;
  for (const auto& v : vision_) {
    if (v) n += v->counters().allocations;
  }
  return n;
}

std::uint64_t Pipeline::ring_drops() const noexcept {
  std::uint64_t n = 0;
  for (const auto& r : wrist_rings_) n += r ? r->dropped() : 0;
  for (const auto& r : command_rings_) n += r ? r->dropped() : 0;
  if (record_ring_) n += record_ring_->dropped();
  for (const auto& h : hands_) {
    if (h && h->feeder()) n += h->feeder()->counters().dropped;
  }
  return n;
}

void Pipeline::format_status(char* out, std::size_t size, double elapsed) noexcept {
  const std::uint64_t previous = control_snapshot_.cycles;
  const Nanos previous_stamp = control_snapshot_.stamp;
  control_->snapshots().read_new(control_snapshot_);
  double rate = 0.0;
  if (control_snapshot_.stamp > previous_stamp && previous_stamp != 0) {
    rate = static_cast<double>(control_snapshot_.cycles - previous) * 1e9 /
           static_cast<double>(control_snapshot_.stamp - previous_stamp);
  }
  if (rate > 0) control_rate_hz_ = rate;
  const double shown_rate = control_rate_hz_;
  Nanos e2e = 0, hand = 0;
  unsigned long long sent = 0;
  bool stopped = false;
  for (const auto& r : robots_) {
    if (!r) continue;
    e2e = std::max(e2e, r->last_encoder_to_command());
    hand = std::max(hand, r->last_camera_to_hand());
    sent += r->sent();
    stopped = stopped || r->stopped();
  }
  char faults[160];
  format_app_faults(faults_.active_bits(), faults, sizeof faults);
  // Which arm the exoskeleton faults come from, counted since the start.
  char detail[384] = "";
  std::size_t used = 0;
  for (int e = 0; e < 2; ++e) {
    const auto& x = exo_[static_cast<std::size_t>(e)];
    if (!x || used >= sizeof detail) continue;
    const ExoStage::Counts k = x->counts();
    if (k.crc_errors + k.timeouts + k.late_replies + k.missing_servo + k.other + k.stale_periods ==
        0)
      continue;
    const int n = std::snprintf(
        detail + used, sizeof detail - used,
        " | exo %s: %llu crc, %llu timeout, %llu late (emulator), %llu missing, %llu stale",
        side_name(e), static_cast<unsigned long long>(k.crc_errors),
        static_cast<unsigned long long>(k.timeouts),
        static_cast<unsigned long long>(k.late_replies),
        static_cast<unsigned long long>(k.missing_servo),
        static_cast<unsigned long long>(k.stale_periods));
    if (n > 0) used += static_cast<std::size_t>(n);
  }
  // Which arm the watchdog held, counted since the start, as the summary does.
  for (int r = 0; r < 2; ++r) {
    const auto& stage = robots_[static_cast<std::size_t>(r)];
    if (!stage || used >= sizeof detail) continue;
    const std::uint64_t holds = stage->holds();
    if (holds == 0) continue;
    const int n =
        std::snprintf(detail + used, sizeof detail - used, " | robot %s: %llu watchdog holds",
                      side_name(r), static_cast<unsigned long long>(holds));
    if (n > 0) used += static_cast<std::size_t>(n);
  }
  for (int r = 0; r < 2 && faults_.active(AppFault::EnableRefused); ++r) {
    const auto& stage = robots_[static_cast<std::size_t>(r)];
    if (!stage || used >= sizeof detail) continue;
    const RobotStage::EnableRefusal e = stage->enable_refusal();
    if (e.count == 0 || e.joint < 0 || stage->sent() > 0) continue;
    const int n = std::snprintf(detail + used, sizeof detail - used,
                                " | enable refused %s: joint %d is %.3f rad off (threshold %.3f)",
                                side_name(r), e.joint + 1, e.distance, stage->enable_threshold());
    if (n > 0) used += static_cast<std::size_t>(n);
  }
  const char* rec = record_status_[0] != '\0' ? record_status_.data() : "off";
  std::snprintf(
      out, size,
      "%6.1f s | control %6.1f Hz, period err p99 %5.1f us, overruns %llu | enc->cmd "
      "%6.1f us | cam->hand %5.1f ms | %s, %s [1/2/3] | cmds %llu%s | rec %s | faults: %s%s",
      elapsed, shown_rate, static_cast<double>(control_snapshot_.period_error_p99) * 1e-3,
      static_cast<unsigned long long>(control_snapshot_.overruns), static_cast<double>(e2e) * 1e-3,
      static_cast<double>(hand) * 1e-6,
      motion_->started() ? "tracking" : "waiting for start gesture",
      mapping::to_string(motion_->mode()), sent, stopped ? " (STOPPED)" : "", rec, faults, detail);
}

namespace {

LiveLoopFigures loop_figures(const LoopSnapshot& s, double rate_hz) {
  LiveLoopFigures f;
  f.present = true;
  f.rate_hz = rate_hz;
  f.period_error_p99 = s.period_error_p99;
  f.max_cycle = s.max_cycle;
  f.overruns = s.overruns;
  f.missed = s.missed;
  return f;
}

}  // namespace

LiveFigures Pipeline::sample_live_figures() noexcept {
  LiveFigures f;
  f.control = loop_figures(control_snapshot_, control_rate_hz_);
  for (std::size_t s = 0; s < vision_.size(); ++s) {
    if (!vision_[s]) continue;
    const LoopSnapshot previous = vision_snapshots_[s];
    if (vision_[s]->snapshots().read_new(vision_snapshots_[s]) && previous.stamp != 0 &&
        vision_snapshots_[s].stamp > previous.stamp) {
      // In periods, not wake-ups: the rate the loop keeps, whatever its polls.
      vision_rates_hz_[s] = static_cast<double>(vision_snapshots_[s].cycles - previous.cycles) /
                            vision_[s]->config().polls * 1e9 /
                            static_cast<double>(vision_snapshots_[s].stamp - previous.stamp);
    }
    f.vision[s] = loop_figures(vision_snapshots_[s], vision_rates_hz_[s]);
  }
  for (std::size_t i = 0; i < f.latency.size(); ++i) {
    LatencyChannel& c = (*telemetry_)[static_cast<Latency>(i)];
    LiveLatencyFigure& l = f.latency[i];
    l.newest = c.newest();
    l.peak = c.take_peak();
    // The channel's count belongs to its recording thread; the atomics are zero only before
    // the first sample.
    l.seen = l.newest > 0 || l.peak > 0;
  }
  return f;
}

void Pipeline::print_summary(std::FILE* out) {
  // The mode at the end: keys and gRPC may have switched it since the start.
  const mapping::Mode mode = motion_->mode();
  std::fprintf(out, "summary (%s, platform %s, mode %s%s%s)\n", config_.source.c_str(),
               config_.platform.c_str(), mapping::to_string(mode),
               mode != config_.mapping.mode ? ", started in " : "",
               mode != config_.mapping.mode ? mapping::to_string(config_.mapping.mode) : "");
  std::fprintf(out, "  thread plan: %s\n", rt::describe(rt::thread_plan()).c_str());
  if (!plan_note_.empty()) std::fprintf(out, "    %s\n", plan_note_.c_str());
  for (std::size_t i = 0; i < executive_->loop_count(); ++i) {
    print_loop_report(out, executive_->loop(i));
    const auto& rt = executive_->rt_report(i);
    std::fprintf(out, "    real-time: %s; %s; %s\n", rt.priority.message, rt.affinity.message,
                 rt.timer_slack.message);
  }
  std::fprintf(out, "  memory: %s\n", executive_->memory_lock().message);
  std::fprintf(out, "  latency:\n");
  for (int i = 0; i < static_cast<int>(Latency::Count); ++i) {
    const LatencyChannel& c = (*telemetry_)[static_cast<Latency>(i)];
    if (c.stats().count() == 0) continue;
    char label[64];
    std::snprintf(label, sizeof label, "  %s", latency_name(static_cast<Latency>(i)));
    print_timing(out, label, c.stats());
  }
  for (int s = 0; s < 2; ++s) {
    const auto& r = robots_[static_cast<std::size_t>(s)];
    if (!r) continue;
    char reasons[256];
    robot::format_chain_reasons(r->reasons_seen(), reasons, sizeof reasons);
    std::fprintf(out,
                 "  robot %s: %llu commands sent, %llu watchdog holds, chain reasons seen: %s\n",
                 side_name(s), static_cast<unsigned long long>(r->sent()),
                 static_cast<unsigned long long>(r->holds()), reasons);
    const RobotStage::EnableRefusal e = r->enable_refusal();
    if (e.count > 0 && e.joint >= 0) {
      std::fprintf(out,
                   "    safe enable refused %llu times%s: the first target of joint %d was %.3f "
                   "rad from the measured position, over robot.enable_threshold %.3f rad (bring "
                   "the exoskeleton to the robot's pose, or raise the threshold)\n",
                   static_cast<unsigned long long>(e.count),
                   r->sent() > 0 ? " before it enabled" : ", never enabled", e.joint + 1,
                   e.distance, r->enable_threshold());
    }
  }
  for (int e = 0; e < 2; ++e) {
    const auto& x = exo_[static_cast<std::size_t>(e)];
    if (!x) continue;
    const ExoStage::Counts k = x->counts();
    const dxl::ExoBusStats& b = x->bus().stats();
    std::fprintf(out,
                 "  exo %s (%s): %llu bus cycles, %llu good; %llu CRC errors, %llu timeouts, "
                 "%llu with a missing servo",
                 side_name(e), x->bus().port().requested_path().c_str(),
                 static_cast<unsigned long long>(b.cycles), static_cast<unsigned long long>(b.good),
                 static_cast<unsigned long long>(k.crc_errors),
                 static_cast<unsigned long long>(k.timeouts),
                 static_cast<unsigned long long>(k.missing_servo));
    if (k.missing_servo > 0) std::fprintf(out, " (last: servo %d)", int{k.last_missing_id});
    if (k.late_replies > 0) {
      std::fprintf(out, ", %llu late replies from the emulator (machine load, not a bus fault)",
                   static_cast<unsigned long long>(k.late_replies));
    }
    std::fprintf(out, ", %llu other; %llu stale periods (%llu cycles)\n",
                 static_cast<unsigned long long>(k.other),
                 static_cast<unsigned long long>(k.stale_periods),
                 static_cast<unsigned long long>(x->stale_cycles()));
  }
  for (const auto& h : hands_) {
    if (h && h->feeder()) print_camera_summary(out, *h);
  }
  std::fprintf(out, "  start: %s\n",
               !motion_->started()             ? "not started (no start gesture seen; s starts)"
               : motion_->started_on_request() ? "on request (s key, --no-gesture or gRPC)"
                                               : "start gesture seen, tracking");
  std::fprintf(out, "  ring drops: %llu\n", static_cast<unsigned long long>(ring_drops()));
  std::fprintf(out, "  heap allocations inside the loops after start: %llu\n",
               static_cast<unsigned long long>(allocations_after_start()));
  const std::uint32_t latched = faults_.latched_bits();
  if (latched == 0) {
    std::fprintf(out, "  faults seen: none\n");
  } else {
    std::fprintf(out, "  faults seen:\n");
    for (int i = 0; i < static_cast<int>(AppFault::Count); ++i) {
      if ((latched & (1u << i)) == 0) continue;
      std::fprintf(out, "    %s: %s\n", app_fault_name(static_cast<AppFault>(i)),
                   app_fault_message(static_cast<AppFault>(i)));
    }
  }
  char loop_names[256];
  format_fault_names(loop_faults_.latched_bits(), loop_names, sizeof loop_names);
  std::fprintf(out, "  loop faults seen: %s\n", loop_names);
  if (failed()) std::fprintf(out, "  %s\n", failure().c_str());
}

const Loop* Pipeline::first_vision_loop() const noexcept {
  if (vision_[1]) return vision_[1].get();
  return vision_[0].get();
}

Status Pipeline::write_telemetry(const std::string& path, double duration_s) const {
  char header[256];
  std::snprintf(header, sizeof header,
                "platform %s mode %s rate_hz %.1f vision_rate_hz %.1f duration_s %.2f",
                config_.platform.c_str(), mapping::to_string(config_.mapping.mode), config_.rate_hz,
                config_.vision_rate_hz, duration_s);
  // vision_period_error is the first camera's loop (right, else left); with two cameras each
  // loop is also written under its own name.
  static const TimingStats kNoVision;
  const Loop* first = first_vision_loop();
  LatencyTelemetry::Extra extra[5] = {
      {"control_period_error", &control_->period_error()},
      {"control_cycle", &control_->cycle_time()},
      {"vision_period_error", first != nullptr ? &first->period_error() : &kNoVision},
  };
  int count = 3;
  if (vision_[0] && vision_[1]) {
    extra[count++] = {"vision_right_period_error", &vision_[1]->period_error()};
    extra[count++] = {"vision_left_period_error", &vision_[0]->period_error()};
  }
  return telemetry_->write(path, header, extra, count);
}

}  // namespace ace::app
