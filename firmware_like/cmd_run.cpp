// `ace run`: runs the executive with the demo rig (a 1 kHz control loop and a monitor loop
// exchanging stamped messages), shows a live status line and ends with timing statistics.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "firmware_like/alloc_guard.hpp"
#include "firmware_like/cli.hpp"
#include "firmware_like/commands.hpp"
#include "firmware_like/demo_rig.hpp"
#include "firmware_like/executive.hpp"
#include "firmware_like/report.hpp"
#include "firmware_like/stop_signal.hpp"

namespace ace::cmd {

namespace {

constexpr cli::Option kOptions[] = {
    {"duration", "SECONDS", "stop after this long (0: until Ctrl-C)", "10"},
    {"rate", "HZ", "control loop rate", "1000"},
    {"monitor-rate", "HZ", "monitor loop rate", "50"},
    {"fifo", "PRIORITY", "run the control loop SCHED_FIFO at this priority (1..99)", nullptr},
    {"cpu", "N", "pin the control loop to CPU N", nullptr},
    {"lock-memory", nullptr, "mlockall before the loops start", nullptr},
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

}  // namespace

int run(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kOptions); !s) {
    std::fprintf(stderr, "ace run: %s\n", s.message().c_str());
    return 2;
  }
  if (args.help_requested()) {
    cli::print_help("ace run [options]",
                    "Runs the pipeline executive: a fixed-rate control loop and a monitor loop "
                    "exchanging\ntimestamped messages through lock-free rings, then prints timing "
                    "statistics.",
                    kOptions);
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
  std::printf("  %s\n", exec.memory_lock().message);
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

}  // namespace ace::cmd
