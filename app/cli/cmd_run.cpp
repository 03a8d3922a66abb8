// `ace run`: the teleoperation pipeline end to end (app/run/), from a platform config or
// the built-in simulated rig, with a one-line live status, a summary and latency telemetry at
// the end. `ace run --demo` runs the executive demo rig instead (app/cli/demo_rig.hpp).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/demo_rig.hpp"
#include "app/cli/web_console.hpp"
#include "app/run/pipeline.hpp"
#include "app/run/record_bridge.hpp"
#include "app/run/render_bridge.hpp"
#include "app/run/ros_bridge.hpp"
#include "app/run/run_config.hpp"
#include "app/run/run_control.hpp"
#include "app/run/terminal_keys.hpp"
#include "app/run/web_bridge.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "firmware_like/data_path.hpp"
#include "firmware_like/executive.hpp"
#include "firmware_like/report.hpp"
#include "firmware_like/stop_signal.hpp"
#include "pipeline/grpc/server.hpp"
#include "pipeline/recorder/metadata_text.hpp"
#include "pipeline/ros2/ros_names.hpp"
#include "pipeline/web/web_server.hpp"

namespace ace::cmd {

namespace {

constexpr cli::Option kDemoOptions[] = {
    {"duration", "SECONDS", "stop after this long (0: until Ctrl-C)", "10"},
    {"rate", "HZ", "control loop rate", "1000"},
    {"monitor-rate", "HZ", "monitor loop rate", "50"},
    {"fifo", "PRIORITY", "run the control loop SCHED_FIFO at this priority (1..99)", nullptr},
    {"cpu", "N", "pin the control loop to CPU N", nullptr},
    {"lock-memory", nullptr, "mlockall before the loops start", nullptr},
    {"demo", nullptr, "run the executive demo rig", nullptr},
};

Nanos period_from_hz(double hz) {
  return static_cast<Nanos>(1e9 / hz);
}

void print_status_line(Loop& control, Loop& monitor, const FaultWord& faults, double elapsed) {
  static LoopSnapshot c{}, m{};
  control.snapshots().read_new(c);
  monitor.snapshots().read_new(m);
  char names[128];
  format_fault_names(faults.active_bits(), names, sizeof names);
  std::printf(
      "\r  %6.1f s  control %llu cycles, p99 period error %6.1f us, overruns %llu  |  "
      "monitor %llu cycles  |  faults: %s   ",
      elapsed, static_cast<unsigned long long>(c.cycles),
      static_cast<double>(c.period_error_p99) / 1000.0, static_cast<unsigned long long>(c.overruns),
      static_cast<unsigned long long>(m.cycles), names);
  std::fflush(stdout);
}

int run_demo(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kDemoOptions); !s) {
    std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
    return 2;
  }
  if (args.help_requested()) {
    cli::print_help("ace run --demo [options]",
                    "Runs the pipeline executive: a fixed-rate control loop and a monitor loop "
                    "exchanging\ntimestamped messages through lock-free rings, then prints timing "
                    "statistics.",
                    kDemoOptions);
    return 0;
  }
  double duration = 0, rate = 0, monitor_rate = 0;
  long fifo = 0, cpu = -1;
  for (Status s : {args.get_double("duration", duration), args.get_double("rate", rate),
                   args.get_double("monitor-rate", monitor_rate)}) {
    if (!s) {
      std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
      return 2;
    }
  }
  if (args.has("fifo") && !args.get_int("fifo", fifo)) {
    std::fprintf(stderr, "ace run: --fifo needs a whole number\n");
    return 2;
  }
  if (args.has("cpu") && !args.get_int("cpu", cpu)) {
    std::fprintf(stderr, "ace run: --cpu needs a whole number\n");
    return 2;
  }
  if (rate <= 0 || rate > 20000 || monitor_rate <= 0 || monitor_rate > rate || duration < 0) {
    std::fprintf(stderr,
                 "ace run: --rate must be in (0, 20000] Hz, --monitor-rate in (0, rate], "
                 "--duration >= 0\n");
    return 2;
  }

  // Everything the loops touch is allocated here, before they start.
  static demo::JointRing encoder_to_smoother, smoother_to_monitor;
  static LatestValue<demo::JointMsg> latest;
  FaultWord faults;
  MonotonicClock clock;
  demo::EncoderSim encoder(encoder_to_smoother);
  demo::Smoother smoother(encoder_to_smoother, latest, smoother_to_monitor);
  demo::Monitor monitor(latest, smoother_to_monitor);
  LoopConfig control_cfg{"control", period_from_hz(rate), static_cast<int>(fifo),
                         static_cast<int>(cpu)};
  LoopConfig monitor_cfg{"monitor", period_from_hz(monitor_rate)};
  Loop control(control_cfg, clock, &faults);
  Loop monitor_loop(monitor_cfg, clock, &faults);
  ExecutiveOptions exec_options;
  exec_options.lock_memory = args.has("lock-memory");
  Executive exec(exec_options);
  for (Status s : {control.add(encoder), control.add(smoother), monitor_loop.add(monitor),
                   exec.add(control), exec.add(monitor_loop)}) {
    if (!s) {
      std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
      return 1;
    }
  }

  install_stop_signal_handlers();
  std::printf("ace run: control loop %.0f Hz, monitor loop %.0f Hz, %s\n", rate, monitor_rate,
              duration > 0 ? "running" : "running until Ctrl-C");
  if (Status s = exec.start(); !s) {
    std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
    return 1;
  }
  const bool tty = isatty(STDOUT_FILENO) != 0;
  const Nanos t0 = monotonic_now();
  while (!stop_requested()) {
    const double elapsed = static_cast<double>(monotonic_now() - t0) * 1e-9;
    if (duration > 0 && elapsed >= duration) break;
    if (tty) print_status_line(control, monitor_loop, faults, elapsed);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  exec.stop();
  if (tty) std::printf("\n");
  if (stop_requested()) std::printf("ace run: stopped by signal %d\n", stop_signal());

  std::printf("\nsummary\n");
  for (std::size_t i = 0; i < exec.loop_count(); ++i) {
    print_loop_report(stdout, exec.loop(i));
    const auto& rt = exec.rt_report(i);
    std::printf("    real-time: %s; %s; %s\n", rt.priority.message, rt.affinity.message,
                rt.timer_slack.message);
  }
  std::printf("  memory: %s\n", exec.memory_lock().message);
  print_timing(stdout, "capture->monitor age", monitor.latest_age());
  std::printf(
      "  rings: encoder->smoother %llu pushed, %llu dropped; smoother->monitor %llu "
      "pushed, %llu dropped\n",
      static_cast<unsigned long long>(encoder_to_smoother.pushed()),
      static_cast<unsigned long long>(encoder_to_smoother.dropped()),
      static_cast<unsigned long long>(smoother_to_monitor.pushed()),
      static_cast<unsigned long long>(smoother_to_monitor.dropped()));
  std::printf("  sequence gaps: smoother %llu, monitor %llu\n",
              static_cast<unsigned long long>(smoother.sequence_gaps()),
              static_cast<unsigned long long>(monitor.sequence_gaps()));
  const auto allocations = control.counters().allocations + monitor_loop.counters().allocations;
  std::printf("  heap allocations inside the loops after start: %llu\n",
              static_cast<unsigned long long>(allocations));
  char names[256];
  format_fault_names(faults.latched_bits(), names, sizeof names);
  std::printf("  faults seen: %s\n", names);
  return allocations == 0 ? 0 : 1;
}

constexpr cli::Option kOptions[] = {
    {"config", "FILE", "platform configuration (configs/*.yaml); default: the simulated rig",
     nullptr},
    {"duration", "SECONDS", "stop after this long (0: until Ctrl-C)", "10"},
    {"rate", "HZ", "control loop rate (overrides loops.rate_hz)", nullptr},
    {"vision-rate", "HZ",
     "vision loops' rate, one per camera: the cameras' or videos' frame rate (overrides "
     "loops.vision_rate_hz)",
     nullptr},
    {"video", "PATH",
     "the right wrist camera is this video (or image folder), tracked by the hand tracker "
     "(models: scripts/fetch-models); it loops at its end, so --duration sets the run's length",
     nullptr},
    {"video-left", "PATH",
     "the left wrist camera is this video (or image folder); with or without --video", nullptr},
    {"record", "DIR",
     "record episodes to DIR/episode_<n>.hdf5 (every stream; the first starts at once, keys "
     "and gRPC start more)",
     nullptr},
    {"record-jpeg", "QUALITY",
     "with --record and a camera or video: store the camera frames as JPEG of this quality "
     "(1..100), or raw "
     "(0) (overrides record.jpeg_quality, default 90)",
     nullptr},
    {"no-images", nullptr,
     "with --record: record no camera frames, and say so in the episodes (without it, a run "
     "that has no camera to record warns)",
     nullptr},
    {"record-wait", nullptr,
     "with --record: the first episode waits for the r key or gRPC StartEpisode", nullptr},
    {"task", "TEXT", "task name stored with the episodes", nullptr},
    {"operator", "NAME", "operator name stored with the episodes", nullptr},
    {"grpc", "HOST:PORT",
     "serve the HandTrackingService and AceControl (HOST:PORT optional: 127.0.0.1:12345)", nullptr},
    {"grpc-remote", nullptr,
     "allow --grpc on a non-loopback address (the services have no authentication)", nullptr},
    {"grpc-rate", "HZ", "with --grpc: at most HZ stream messages/s per client (0: no cap)", "30"},
    {"grpc-streams", "N", "with --grpc: hand-tracking streams open at once", "8"},
    {"web", "[HOST:]PORT",
     "serve the operator console (a live page with every key's control) on HOST:PORT "
     "(HOST: 127.0.0.1)",
     nullptr},
    {"web-remote", nullptr,
     "allow --web on a non-loopback address (needs --web-token; the page must present it)",
     nullptr},
    {"web-token", "TOKEN", "with --web: a token every console request must carry", nullptr},
    {"ros2", nullptr,
     "publish the run's state on ROS 2 topics and take an e-stop from <namespace>/estop "
     "(docs/ros2.md; overrides ros2.enabled)",
     nullptr},
    {"ros2-domain", "N", "with --ros2: the DDS domain (ROS_DOMAIN_ID; overrides ros2.domain)",
     nullptr},
    {"ros2-namespace", "NS", "with --ros2: the topics' namespace (overrides ros2.namespace)",
     nullptr},
    {"ros2-loopback", nullptr, "with --ros2: this machine only (overrides ros2.loopback)", nullptr},
    {"no-keys", nullptr, "do not read keys from the terminal", nullptr},
    {"render", "DIR",
     "write offscreen frames of the robot arms (the state each robot stage measures) to "
     "DIR/frame_000000.png ... and DIR/frames.ffconcat (ffmpeg: docs/run.md)",
     nullptr},
    {"render-fps", "N", "with --render: frames per second of run time", "10"},
    {"render-size", "WxH", "with --render: frame size in pixels (two arms side by side)",
     "640x480"},
    {"telemetry", "FILE", "latency telemetry file written at exit (overrides telemetry.file)",
     nullptr},
    {"hand-detector", "full|lite",
     "the palm detector's model (overrides hand.detector, default lite)", nullptr},
    {"hand-precision", "fp32|fp16|int8",
     "the hand landmark model's arithmetic (overrides hand.precision; docs/hand-tracking.md)",
     nullptr},
    {"no-gesture", nullptr, "start tracking at once instead of waiting for the flat-hand gesture",
     nullptr},
    {"fifo", "PRIORITY", "run the control loop SCHED_FIFO at this priority (1..99)", nullptr},
    {"cpu", "N", "pin the control loop to CPU N", nullptr},
    {"lock-memory", nullptr,
     "mlockall once the stages are configured (overrides loops.lock_memory; needs memlock "
     "unlimited or CAP_IPC_LOCK)",
     nullptr},
    {"quiet", nullptr, "no live status line", nullptr},
    {"demo", nullptr, "run the executive demo rig instead (ace run --demo --help)", nullptr},
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "ace run: %s\n", message.c_str());
  return code;
}

constexpr const char* kDefaultGrpc = "127.0.0.1:12345";

// "--grpc" without a value takes the default address.
std::vector<char*> with_grpc_default(int argc, char** argv) {
  static char fallback[] = "127.0.0.1:12345";
  std::vector<char*> out(argv, argv + argc);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::strcmp(out[i], "--grpc") != 0) continue;
    if (i + 1 == out.size() || std::strncmp(out[i + 1], "--", 2) == 0)
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(i) + 1, fallback);
  }
  return out;
}

bool loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

Status parse_grpc(const std::string& text, bool remote, grpc_stream::ServerOptions& o) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon + 1 == text.size())
    return Status::error("--grpc: expected HOST:PORT, e.g. " + std::string(kDefaultGrpc));
  std::string host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  char* end = nullptr;
  const long port = std::strtol(text.c_str() + colon + 1, &end, 10);
  if (*end != '\0' || port < 0 || port > 65535)
    return Status::error("--grpc: the port must be 0..65535");
  if (host.empty()) host = "127.0.0.1";
  if (!loopback(host) && !remote)
    return Status::error("--grpc " + text +
                         ": listening beyond this machine exposes the unauthenticated services; "
                         "add --grpc-remote to do it anyway");
  o.bind = host;
  o.port = static_cast<int>(port);
  return Status::ok();
}

Status parse_grpc_limits(const cli::Args& args, grpc_stream::ServerOptions& o) {
  long streams = 0;
  if (!args.get_double("grpc-rate", o.max_rate_hz) || o.max_rate_hz < 0 || o.max_rate_hz > 10000) {
    return Status::error("--grpc-rate must be in [0, 10000] Hz (0: no cap)");
  }
  if (!args.get_int("grpc-streams", streams) || streams < 1 || streams > 1000) {
    return Status::error("--grpc-streams must be in 1..1000");
  }
  o.max_streams = static_cast<int>(streams);
  return Status::ok();
}

// --ros2 and its companions override the configuration's ros2 section.
Status apply_ros2_options(const cli::Args& args, app::Ros2Settings& r) {
  const bool any =
      args.has("ros2-domain") || args.has("ros2-namespace") || args.has("ros2-loopback");
  if (args.has("ros2")) r.enabled = true;
  if (any && !r.enabled) {
    return Status::error(
        "--ros2-domain, --ros2-namespace and --ros2-loopback go with --ros2 (or "
        "ros2.enabled in the configuration)");
  }
  if (args.has("ros2-domain")) {
    long domain = 0;
    if (!args.get_int("ros2-domain", domain) || domain < 0 || domain > 232) {
      return Status::error("--ros2-domain must be a DDS domain 0..232");
    }
    r.domain = static_cast<int>(domain);
  }
  if (args.has("ros2-namespace")) {
    r.ros_namespace = args.get("ros2-namespace");
    if (Status s = ros2::check_namespace(r.ros_namespace); !s) {
      return Status::error("--ros2-namespace: " + s.message());
    }
  }
  if (args.has("ros2-loopback")) r.loopback = true;
  return Status::ok();
}

// The console server of --web: loopback unless --web-remote, a token where it is required.
Status start_web(const cli::Args& args, app::WebBridge& bridge, web::WebServer& server) {
  return start_console(args.get("web"), args.has("web-remote"),
                       args.has("web-token") ? args.get("web-token") : "", bridge, server);
}

// Acts on one operator key; returns false for a key that means nothing.
bool on_key(int k, app::Pipeline& pipeline, app::RunControl& control, bool& estopped) {
  namespace key = app::keys;
  Status s = Status::ok();
  const char* said = nullptr;
  if ((k == key::kEstop || k == ' ') && !estopped) {
    pipeline.trigger_estop();
    estopped = true;
    std::printf("\nace run: EMERGENCY STOP: the robot is stopped and commands are blocked\n");
    return true;
  }
  switch (k) {
    case key::kStartTracking:
      if (estopped) {
        std::printf(
            "\nace run: key s: the emergency stop holds until ace run is restarted; the robot "
            "stays stopped\n");
        std::fflush(stdout);
        return true;
      }
      pipeline.request_start();
      return true;
    case key::kRecord:
      s = control.start_episode("", "");
      said = "start episode";
      break;
    case key::kStopEpisode:
      s = control.stop_episode();
      said = "stop episode";
      break;
    case key::kDiscard:
      s = control.discard_episode();
      said = "discard episode";
      break;
    case key::kSuccess:
      s = control.mark_outcome(recorder::Outcome::Success);
      said = "mark success";
      break;
    case key::kFailure:
      s = control.mark_outcome(recorder::Outcome::Failure);
      said = "mark failure";
      break;
    case key::kNormal:
    case key::kMirror:
    case key::kBimanual: {
      const mapping::Mode m = k == key::kNormal   ? mapping::Mode::normal
                              : k == key::kMirror ? mapping::Mode::mirror
                                                  : mapping::Mode::bimanual;
      s = control.set_mode(m);
      said = mapping::to_string(m);
      break;
    }
    default:
      return false;
  }
  std::printf("\nace run: key %c: %s%s%s\n", k, said, s ? "" : ": ", s ? "" : s.message().c_str());
  std::fflush(stdout);
  return true;
}

}  // namespace

int run(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) {
    if (std::strcmp(argv[i], "--demo") == 0) return run_demo(argc, argv, first);
  }
  std::vector<char*> argv_grpc = with_grpc_default(argc, argv);
  argc = static_cast<int>(argv_grpc.size());
  argv = argv_grpc.data();
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kOptions); !s) return fail(s.message(), 2);
  if (args.help_requested()) {
    cli::print_help(
        "ace run [--config configs/<platform>.yaml] [options]",
        "Runs the teleoperation pipeline: exoskeleton encoders -> FK -> mode mapping -> IK ->\n"
        "safety chain -> robot, and camera hand keypoints -> retargeting or gripper -> robot "
        "hand,\n"
        "in a fixed-rate control loop and a camera-rate vision loop. Without --config it runs the\n"
        "simulated rig: xArm7 + Ability hands in normal mode, the servo-bus emulator playing an\n"
        "operator's motion, scripted hands (open, pinch, fist) and the xArm mock controllers.\n"
        "Keys: e or space = emergency stop, s = start without the gesture, r = record an "
        "episode,\nx = stop it, d = discard it (or the last one), y / n = mark success / "
        "failure,\n1 / 2 / 3 = switch to normal / mirror / bimanual mode. docs/run.md has more.",
        kOptions);
    return 0;
  }
  app::RunConfig config = app::default_run_config();
  if (args.has("config")) {
    if (Status s = app::load_run_config(args.get("config"), config); !s)
      return fail(s.message(), 2);
  }
  double duration = 0;
  // A year at most: a longer run is a typo, and "0" already means until Ctrl-C.
  if (Status s = args.get_double("duration", duration, 0.0, 3.2e7); !s) {
    return fail(s.message() + " [seconds; 0: until Ctrl-C]", 2);
  }
  if (args.has("rate")) {
    double rate = 0;
    if (Status s = args.get_double("rate", rate, 1.0, 20000.0); !s) {
      return fail(s.message() + " [Hz]", 2);
    }
    config.rate_hz = rate;
    if (config.command_rate_hz > rate) config.command_rate_hz = rate;
  }
  if (args.has("vision-rate")) {
    double rate = 0;
    if (Status s = args.get_double("vision-rate", rate, 1.0, 1000.0); !s) {
      return fail(s.message() + " [Hz]", 2);
    }
    config.vision_rate_hz = rate;
  }
  long fifo = 0, cpu = -1;
  if (args.has("fifo") && (!args.get_int("fifo", fifo) || fifo < 1 || fifo > 99)) {
    return fail("--fifo needs a priority 1..99", 2);
  }
  if (args.has("cpu") && !args.get_int("cpu", cpu)) return fail("--cpu needs a whole number", 2);
  if (args.has("fifo")) config.control_fifo_priority = static_cast<int>(fifo);
  if (args.has("lock-memory")) config.lock_memory = true;
  if (args.has("cpu")) config.control_cpu = static_cast<int>(cpu);
  if (args.has("telemetry")) config.telemetry_file = args.get("telemetry");
  if (args.has("hand-detector")) {
    const std::string d = args.get("hand-detector");
    if (d != "full" && d != "lite") return fail("--hand-detector: full or lite", 2);
    config.hand_detector = d == "lite" ? app::HandModel::lite : app::HandModel::full;
  }
  if (args.has("hand-precision")) {
    const auto precision = hand::parse_precision(args.get("hand-precision"));
    if (!precision) return fail("--hand-precision: fp32, fp16 or int8", 2);
    config.hand_precision = *precision;
  }
  if (args.has("video") || args.has("video-left")) {
    // Videos replace the configured hand source; a side given no video keeps the configured one.
    config.hand_source = app::HandSource::video;
    if (args.has("video-left")) config.hand_input[0].video = args.get("video-left");
    if (args.has("video")) config.hand_input[1].video = args.get("video");
  }
  if (args.has("record-jpeg")) {
    long quality = 0;
    if (!args.get_int("record-jpeg", quality) || quality < 0 || quality > 100)
      return fail("--record-jpeg needs a JPEG quality 1..100, or 0 for raw frames", 2);
    config.record.jpeg_quality = static_cast<int>(quality);
  }
  app::RenderSettings render_settings;
  if (args.has("render")) {
    render_settings.folder = args.get("render");
    if (Status s = args.get_double("render-fps", render_settings.fps);
        !s || !(render_settings.fps > 0.0 && render_settings.fps <= 1000.0)) {
      return fail("--render-fps must be in (0, 1000] frames per second", 2);
    }
    if (Status s = app::parse_render_size(args.get("render-size"), render_settings.width,
                                          render_settings.height);
        !s) {
      return fail(s.message(), 2);
    }
  } else if (args.has("render-fps") || args.has("render-size")) {
    return fail("--render-fps and --render-size go with --render DIR", 2);
  }
  grpc_stream::ServerOptions grpc_options;
  if (args.has("grpc")) {
    if (Status s = parse_grpc(args.get("grpc"), args.has("grpc-remote"), grpc_options); !s)
      return fail(s.message(), 2);
    if (Status s = parse_grpc_limits(args, grpc_options); !s) return fail(s.message(), 2);
  }
  if (Status s = apply_ros2_options(args, config.ros2); !s) return fail(s.message(), 2);
  app::Pipeline pipeline;
  if (Status s = pipeline.build(config); !s) return fail(s.message(), 1);
  app::RecordBridge recording;
  app::TapOutputs tap;
  if (args.has("record")) {
    app::RecordOptions ro;
    ro.folder = args.get("record");
    ro.task = args.get("task");
    ro.operator_name = args.get("operator");
    for (const auto& [text, what] :
         {std::pair{&ro.task, "--task"}, std::pair{&ro.operator_name, "--operator"}}) {
      if (Status s = recorder::check_metadata_text(*text, what); !s) return fail(s.message(), 2);
    }
    ro.config_hash = app::config_hash(config, args.has("config") ? args.get("config") : "");
    ro.no_images = args.has("no-images");
    if (Status s = recording.start(pipeline, ro, tap); !s) return fail(s.message(), 1);
    if (!recording.warning().empty())
      std::fprintf(stderr, "ace run: warning: %s\n", recording.warning().c_str());
  }
  // Before the loops start: a machine that cannot render says so now, not after the run.
  app::RenderBridge render;
  if (args.has("render")) {
    if (Status s = render.start(pipeline, render_settings); !s) return fail(s.message(), 1);
  }
  grpc_stream::HandStreamChannel stream_channel;
  if (args.has("grpc")) tap.stream = &stream_channel;
  if (tap.sink != nullptr || tap.stream != nullptr) {
    if (Status s = pipeline.enable_tap(tap); !s) return fail(s.message(), 1);
  }
  app::RosBridge ros(pipeline);
  if (config.ros2.enabled) {
    if (Status s = ros.open(); !s) return fail(s.message(), 1);
  }
  app::RunControl control(pipeline, &recording);
  grpc_stream::StreamServer server;
  if (args.has("grpc")) {
    if (Status s = server.start(grpc_options, stream_channel, &control); !s)
      return fail(s.message(), 1);
  }
  app::WebBridge web_bridge(pipeline, control);
  web::WebServer web_server;
  if (args.has("web")) {
    if (Status s = web_bridge.enable_scene(); !s) return fail(s.message(), 1);
    if (Status s = start_web(args, web_bridge, web_server); !s) return fail(s.message(), 2);
  }
  install_stop_signal_handlers();
  // "running" only once every stage has configured: a set-up error is the last word.
  if (Status s = pipeline.start(); !s) return fail(s.message(), 1);
  std::printf(
      "ace run: %s (%s), control %.0f Hz, vision %.0f Hz, commands %.0f Hz, backend %s, %s\n",
      config.platform.c_str(), config.source.c_str(), config.rate_hz, config.vision_rate_hz,
      config.command_rate_hz, app::to_string(config.backend),
      duration > 0 ? "running" : "running until Ctrl-C");
  for (const std::string& note : pipeline.calibration_notes()) {
    std::printf("ace run: %s\n", note.c_str());
  }
  if (args.has("grpc")) {
    std::printf("ace run: gRPC HandTrackingService and AceControl on %s\n",
                server.address().c_str());
  }
  if (web_server.running()) std::printf("ace run: console on %s\n", web_server.url().c_str());
  if (ros.active()) {
    if (Status s = ros.start(); !s) {
      pipeline.stop();
      return fail(s.message(), 1);
    }
    const std::string estop = ros2::ros_topic(config.ros2.ros_namespace, "estop");
    std::printf("ace run: ROS 2 topics under %s on DDS domain %d%s, e-stop %s\n",
                config.ros2.ros_namespace.c_str(), config.ros2.domain,
                config.ros2.loopback ? " (this machine only)" : "",
                config.ros2.estop ? estop.c_str() : "off");
  }
  if (args.has("no-gesture")) {
    pipeline.request_start();
  } else if (config.hand_source == app::HandSource::video ||
             config.hand_source == app::HandSource::camera) {
    std::printf(
        "ace run: waiting for the start gesture (a flat hand to each camera); press s or run "
        "with --no-gesture to start now%s\n",
        config.hand_source == app::HandSource::video ? " (a recorded video may never show it)"
                                                     : "");
  }
  if (recording.active() && !args.has("record-wait")) (void)control.start_episode("", "");

  const bool tty = isatty(STDOUT_FILENO) != 0 && !args.has("quiet");
  app::TerminalKeys keys;
  if (!args.has("no-keys")) {
    std::string notice;
    if (!keys.start(STDIN_FILENO, notice)) std::printf("ace run: %s\n", notice.c_str());
  }
  std::fflush(stdout);
  bool estopped = false;
  const Nanos t0 = monotonic_now();
  char line[1024];
  Nanos next_plain = t0 + kNanosPerSecond;
  while (!stop_requested() && !pipeline.failed()) {
    const Nanos now = monotonic_now();
    const double elapsed = static_cast<double>(now - t0) * 1e-9;
    if (duration > 0 && elapsed >= duration) break;
    for (int k = keys.next(); k >= 0; k = keys.next()) on_key(k, pipeline, control, estopped);
    if (recording.active()) pipeline.set_record_status(control.record_status().c_str());
    pipeline.format_status(line, sizeof line, elapsed);
    if (web_server.running()) {
      web_bridge.publish_status_line(line);
      web_bridge.publish_figures(pipeline.sample_live_figures());
    }
    if (tty) {
      // Erase to the end of the line: a shorter line must not keep the tail of the last.
      std::printf("\r%s\033[K", line);
      std::fflush(stdout);
    } else if (!args.has("quiet") && now >= next_plain) {
      std::printf("%s\n", line);
      // A pipe or the journal is block-buffered: without the flush the line would arrive
      // kilobytes later, not once a second.
      std::fflush(stdout);
      next_plain += kNanosPerSecond;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const double ran = static_cast<double>(monotonic_now() - t0) * 1e-9;
  keys.stop();
  web_server.stop();
  server.stop();
  ros.stop();
  pipeline.stop();
  (void)render.stop();  // a frame that could not be written is in its summary line
  bool recording_failed = false;
  if (recording.active()) {
    const Status r = recording.stop();
    const recorder::EpisodeStatus e = recording.episodes().status();
    recording_failed = e.state == recorder::EpisodeState::Failed;
    if (recording_failed) {
      // Never call a failed file "saved": it is truncated and has no "complete" mark.
      std::fprintf(stderr,
                   "%sace run: recording FAILED: %s; %s is truncated (not marked complete); "
                   "%llu episode(s) saved before it in %s\n",
                   tty ? "\n" : "", e.message.c_str(), e.path.empty() ? "the file" : e.path.c_str(),
                   static_cast<unsigned long long>(e.recorded), args.get("record").c_str());
    } else {
      std::printf("%sace run: %llu episode(s) saved in %s, last %s (%s)%s%s\n", tty ? "\n" : "",
                  static_cast<unsigned long long>(e.recorded), args.get("record").c_str(),
                  e.path.empty() ? "none" : e.path.c_str(), recorder::to_string(e.outcome),
                  r ? "" : "; ", r ? "" : r.message().c_str());
    }
    std::vector<std::pair<std::string, recorder::StreamCounts>> streams = {
        {"control", e.control}, {"exo", e.exo}, {"hand", e.hand}};
    for (std::size_t i = 0; i < recording.cameras().size() && i < recorder::kMaxCameras; ++i)
      streams.emplace_back(recording.cameras()[i], e.cameras[i]);
    for (const auto& [name, counts] : streams) {
      // After a failure, what was offered and neither written nor dropped was lost with it.
      const std::uint64_t accounted = counts.written + counts.dropped;
      const std::uint64_t lost = counts.offered > accounted ? counts.offered - accounted : 0;
      const std::string lost_text =
          recording_failed ? ", lost " + std::to_string(lost) + " (and the rows of the last chunk)"
                           : "";
      std::printf("  %-8s offered %llu, written %llu, dropped %llu%s\n", name.c_str(),
                  static_cast<unsigned long long>(counts.offered),
                  static_cast<unsigned long long>(counts.written),
                  static_cast<unsigned long long>(counts.dropped), lost_text.c_str());
    }
  }
  if (tty) std::printf("\n");
  if (stop_requested())
    std::printf("ace run: stopped by signal %d; the robot was stopped\n", stop_signal());
  const bool link_lost = pipeline.failed();
  if (link_lost) std::fprintf(stderr, "ace run: %s\n", pipeline.failure().c_str());
  std::printf("\n");
  pipeline.print_summary(stdout);
  if (render.active()) render.print_summary(stdout);
  if (ros.active()) ros.print_summary(stdout);
  bool telemetry_failed = false;
  if (!config.telemetry_file.empty()) {
    if (Status s = pipeline.write_telemetry(config.telemetry_file, ran); !s) {
      std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
      telemetry_failed = true;
    } else {
      std::printf("  latency telemetry: %s (scripts/latency-report %s)\n",
                  config.telemetry_file.c_str(), config.telemetry_file.c_str());
    }
  }
  if (pipeline.allocations_after_start() != 0) {
    std::fprintf(stderr, "ace run: FAIL: %llu heap allocations inside the loops after start\n",
                 static_cast<unsigned long long>(pipeline.allocations_after_start()));
    return 1;
  }
  if (link_lost) return 3;
  // A recording that failed (full disk, write error) lost data: the exit code says so; a
  // telemetry file that could not be written is an error too.
  if (recording_failed) return 4;
  return telemetry_failed ? 1 : 0;
}

}  // namespace ace::cmd
