// `ace rehearse CONFIG`: runs a hardware configuration against emulators of its devices with the
// real wire backends (app/run/rehearsal.hpp), then tears them down. Two passes: the first finds
// the mapping's first target for each robot arm (the safe enable refuses it against an emulator
// at zero), the second starts the robot emulators there, as an operator matches the exoskeleton
// to the robot, and runs for --duration. Exit 0 when every robot arm was sent commands and every
// robot emulator received them.

#include <stdlib.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/web_console.hpp"
#include "app/run/pipeline.hpp"
#include "app/run/rehearsal.hpp"
#include "app/run/run_config.hpp"
#include "app/run/run_control.hpp"
#include "app/run/web_bridge.hpp"
#include "firmware_like/stop_signal.hpp"
#include "pipeline/web/web_server.hpp"

namespace ace::cmd {

namespace {

constexpr cli::Option kOptions[] = {
    {"duration", "SECONDS", "how long the rehearsal runs", "5"},
    {"web", "[HOST:]PORT",
     "serve the operator console during the rehearsal proper, as `ace run --web` does (this "
     "machine only)",
     nullptr},
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "ace rehearse: %s\n", message.c_str());
  return code;
}

// The pipeline against the emulators until `seconds` pass, a stop is requested, or (with
// `until_refused`) every robot arm has been sent commands or refused its enable. With `web`, the
// operator console serves it meanwhile (the same page and controls as `ace run --web`).
// Pass 1 takes each arm's target after this many refused cycles, not the first: with the
// exoskeleton held still, IK (warm-started from its last solution, within a quarter of a period)
// has converged by then. The first target alone is a partial solution where the IK budget is
// short (a slow board, qemu), and the second pass, seeded from it, lands elsewhere.
constexpr std::uint64_t kSettledRefusals = 100;

// `enabled`: told once when every robot arm has been sent a command (the safe enable passed).
Status run_pass(const app::RunConfig& config, double seconds, bool until_refused, app::Pipeline& p,
                const std::string* web = nullptr, app::Rehearsal* enabled = nullptr) {
  if (Status s = p.build(config); !s) return s;
  app::RunControl control(p, nullptr);
  app::WebBridge bridge(p, control);
  web::WebServer server;
  if (web != nullptr) {
    if (Status s = bridge.enable_scene(); !s) return s;
    if (Status s = start_console(*web, false, "", bridge, server); !s) return s;
  }
  if (Status s = p.start(); !s) return s;
  if (server.running()) {
    std::printf("ace rehearse: console on %s\n", server.url().c_str());
    std::fflush(stdout);
  }
  p.request_start();
  const auto t0 = std::chrono::steady_clock::now();
  const auto end = t0 + std::chrono::duration<double>(seconds);
  auto next_line = t0;
  char line[1024];
  while (std::chrono::steady_clock::now() < end && !stop_requested() && !p.failed()) {
    bool all = true, all_sent = true;
    for (int r = 0; r < 2; ++r) {
      app::RobotStage* s = p.robot_stage(r);
      if (s != nullptr && s->sent() == 0 && s->enable_refusal().count < kSettledRefusals)
        all = false;
      if (s != nullptr && s->sent() == 0) all_sent = false;
    }
    if (until_refused && all) break;
    if (enabled != nullptr && all_sent) {
      enabled->release_exo();
      enabled = nullptr;
    }
    const auto now = std::chrono::steady_clock::now();
    if (server.running() && now >= next_line) {
      p.format_status(line, sizeof line, std::chrono::duration<double>(now - t0).count());
      bridge.publish_status_line(line);
      bridge.publish_figures(p.sample_live_figures());
      next_line = now + std::chrono::milliseconds(100);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  server.stop();
  p.stop();
  return Status::ok();
}

}  // namespace

int rehearse(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kOptions); !s) return fail(s.message(), 2);
  if (args.help_requested()) {
    cli::print_help(
        "ace rehearse CONFIG [options]",
        "Runs a hardware configuration (configs/*-hw.yaml) against emulators of its devices\n"
        "with the real wire backends, then tears them down: servo buses on ptys, xArm\n"
        "controllers on loopback TCP, the B1 and Z1 on loopback UDP, H1 arm motors on vcan0 /\n"
        "vcan1 when this kernel has them up (else an in-process CAN bus, saying so), Inspire\n"
        "hands on ptys, and an H1 over DDS simulated in process (loopback only, a domain of its\n"
        "own). The robot emulators start at the mapping's first target, found in a\n"
        "short first pass. Exit 0 when every robot arm was sent commands and every robot\n"
        "emulator received them.",
        kOptions);
    return 0;
  }
  if (args.positional().size() != 1) return fail("needs one configuration file (see --help)", 2);
  double duration = 0;
  if (Status s = args.get_double("duration", duration, 0.5, 3600.0); !s) {
    return fail(s.message(), 2);
  }
  app::RunConfig config = app::default_run_config();
  if (Status s = app::load_run_config(args.positional()[0], config); !s)
    return fail(s.message(), 2);
  config.telemetry_file.clear();

  // $TMPDIR when set (a read-only /tmp, as in the test VM), else /tmp.
  const char* tmp = getenv("TMPDIR");
  const std::string scratch_root = tmp != nullptr && tmp[0] != '\0' ? tmp : "/tmp";
  std::string dir_template = scratch_root + "/ace-rehearse-XXXXXX";
  const char* dir = mkdtemp(dir_template.data());
  if (dir == nullptr) return fail("cannot create a scratch folder in " + scratch_root, 1);
  const std::string calib_dir = dir;
  struct Cleanup {
    std::string path;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } cleanup{calib_dir};

  install_stop_signal_handlers();
  app::Rehearsal rig;
  if (Status s = rig.start_exo(config, calib_dir); !s) return fail(s.message(), 1);
  if (Status s = rig.start_robots(config, nullptr); !s) return fail(s.message(), 2);
  for (const std::string& n : rig.notes()) std::printf("ace rehearse: %s\n", n.c_str());

  // Pass 1: where does the mapping want each arm first?
  std::array<std::array<double, 7>, 2> start{};
  {
    // At 100 Hz IK has ten times the time per cycle (a quarter of the period) to converge from
    // the emulators' zero pose, also on a slow board or under emulation; the second pass, seeded
    // from the converged solution, then starts exactly there at any rate.
    app::RunConfig probe_config = config;
    probe_config.rate_hz = std::min(config.rate_hz, 100.0);
    probe_config.command_rate_hz = std::min(config.command_rate_hz, probe_config.rate_hz);
    app::Pipeline probe;
    if (Status s = run_pass(probe_config, 10.0, true, probe); !s) return fail(s.message(), 1);
    for (int r = 0; r < 2; ++r) {
      app::RobotStage* s = probe.robot_stage(r);
      if (s == nullptr) continue;
      const robot::RobotCommand& t = s->refused_target();
      for (std::size_t j = 0; j < 7 && j < t.arm_count; ++j) {
        start[static_cast<std::size_t>(r)][j] = t.arm[j];
      }
    }
  }
  if (Status s = rig.start_robots(config, &start); !s) return fail(s.message(), 1);
  std::printf(
      "ace rehearse: the robot emulators start at the mapping's first target; running %g s\n",
      duration);
  std::fflush(stdout);

  // Pass 2: the rehearsal proper.
  app::Pipeline p;
  const std::string web = args.get("web");
  if (Status s = run_pass(config, duration, false, p, args.has("web") ? &web : nullptr, &rig); !s)
    return fail(s.message(), 1);
  p.print_summary(stdout);
  const std::vector<app::Rehearsal::Received> received = rig.received();
  rig.stop();
  if (p.failed()) return fail(p.failure(), 3);
  for (const app::Rehearsal::Received& r : received) {
    std::printf("ace rehearse: %s emulator: %llu %s received\n", r.device.c_str(),
                static_cast<unsigned long long>(r.count), r.unit);
    if (r.count == 0) return fail(r.device + " emulator received nothing", 1);
  }
  for (int r = 0; r < 2; ++r) {
    app::RobotStage* s = p.robot_stage(r);
    if (s != nullptr && s->sent() == 0) {
      return fail(std::string("no command was sent to the ") + (r == 0 ? "left" : "right") +
                      " robot arm (see the summary above)",
                  1);
    }
  }
  std::printf("ace rehearse: %s: every robot arm was sent commands\n",
              args.positional()[0].c_str());
  return 0;
}

}  // namespace ace::cmd
