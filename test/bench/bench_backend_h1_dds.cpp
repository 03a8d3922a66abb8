// Bench `backend_h1_dds`: the H1 DDS link's writer cycle (take rt/lowstate, checks, ramp, write
// rt/arm_sdk with the CRC) at 1 kHz against `ace emu h1` in another process on loopback: CPU
// per cycle (thread CPU time), achieved rate and period jitter. Then the lowstate-to-command
// latency through the transport: a robot side in another process (this binary, re-executed with
// --lowstate-player) writes rt/lowstate at 1 kHz and times until the rt/arm_sdk command answering
// that very state (its tick in sn[0], sealed with Unitree's CRC) comes back; both sides wait on
// the reader and answer at once. Its p50 and p99 against Cyclone's own `ddsperf` round trip in
// the same run (ping at 1 kHz, 812 bytes, waitset on both sides), as the ratio.

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "hal/dds/unitree_types.hpp"
#include "hal/h1_dds/h1_dds_link.hpp"
#include "hal/h1_dds/message_crc.hpp"
#include "test/bench/bench_json.hpp"
#include "test/dds_interop/peer_child.hpp"

namespace {
std::string ace_binary() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return {};
  std::string path(self, static_cast<std::size_t>(n));
  for (int up = 0; up < 2; ++up) path.resize(path.rfind('/'));
  return path + "/bin/ace";
}
constexpr int kRoundTrips = 5000;

ace::dds::ParticipantConfig loopback_on(int domain) {
  ace::dds::ParticipantConfig c;
  c.domain = domain;
  c.loopback_only = true;
  return c;
}

// The robot side of the round trip (a process of its own): prints "player: n N p50 X p99 Y".
int lowstate_player(int domain) {
  using namespace ace;
  dds::Participant p;
  dds::Writer states;
  dds::Reader commands;
  dds::go::LowState state{};
  if (!p.open(loopback_on(domain)) ||
      !states.open(p, "rt/lowstate", dds::TypeId::GoLowState, dds::kWriterDefaults, &state) ||
      !commands.open(p, "rt/arm_sdk", dds::TypeId::GoLowCmd, dds::kReaderDefaults)) {
    std::fprintf(stderr, "player: set-up failed\n");
    return 1;
  }
  if (!states.wait_matched(1, 10 * kNanosPerSecond) ||
      !commands.wait_matched(1, 10 * kNanosPerSecond)) {
    std::fprintf(stderr, "player: no ace side matched\n");
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::vector<double> rtt_us;
  MonotonicClock clock;
  Nanos slot = clock.now();
  dds::go::LowCmd cmd{};
  for (std::uint32_t k = 1; k <= kRoundTrips; ++k) {
    slot += kNanosPerMilli;
    clock.sleep_until(slot);
    state.tick = k;
    h1dds::seal(state);
    const Nanos sent = clock.now();
    (void)states.write(&state);
    const Nanos give_up = sent + 50 * kNanosPerMilli;
    while (clock.now() < give_up) {
      if (!commands.wait_for_data(give_up - clock.now())) break;
      if (commands.take(&cmd, clock.now()) > 0 && cmd.sn[0] == k && h1dds::crc_ok(cmd)) {
        rtt_us.push_back(static_cast<double>(clock.now() - sent) * 1e-3);
        break;
      }
    }
  }
  std::printf("player: n %zu p50 %.3f p99 %.3f\n", rtt_us.size(), bench::median(rtt_us),
              bench::percentile(rtt_us, 0.99));
  return 0;
}

// The ace side: answers every state with a command carrying its tick, until `until`.
void answer_states(int domain, ace::Nanos until) {
  using namespace ace;
  dds::Participant p;
  dds::Reader states;
  dds::Writer commands;
  dds::go::LowCmd cmd{};
  dds::go::LowState state{};
  if (!p.open(loopback_on(domain)) ||
      !states.open(p, "rt/lowstate", dds::TypeId::GoLowState, dds::kReaderDefaults) ||
      !commands.open(p, "rt/arm_sdk", dds::TypeId::GoLowCmd, dds::kWriterDefaults, &cmd)) {
    return;
  }
  while (monotonic_now() < until) {
    if (!states.wait_for_data(100 * kNanosPerMilli)) continue;
    if (states.take(&state, monotonic_now()) <= 0) continue;
    cmd.sn[0] = state.tick;
    h1dds::seal(cmd);
    (void)commands.write(&cmd);
  }
}

// "50%" and "99%" of ddsperf's per-second round-trip lines [us], medians over the seconds after
// the first.
bool ddsperf_round_trip(int domain, double& p50, double& p99) {
  const std::string xml = ace::dds::participant_xml(loopback_on(domain));
  setenv("CYCLONEDDS_URI", xml.c_str(), 1);
  const std::string d = std::to_string(domain);
  ace::interop_test::PeerChild pong, ping;
  const bool started =
      pong.start({"ddsperf", "-i", d, "-D", "8", "pong", "waitset"}) &&
      ping.start({"ddsperf", "-i", d, "-D", "7", "ping", "1kHz", "size", "812", "waitset"});
  const std::string out = started ? ping.wait_output() : "";
  (void)pong.wait_output();
  unsetenv("CYCLONEDDS_URI");
  std::vector<double> fifty, ninety_nine;
  std::size_t at = 0;
  for (std::size_t line = out.find(" size 812 mean"); line != std::string::npos;
       line = out.find(" size 812 mean", at)) {
    at = line + 1;
    const std::size_t a = out.find(" 50% ", line), b = out.find(" 99% ", line);
    if (a == std::string::npos || b == std::string::npos) break;
    fifty.push_back(std::atof(out.c_str() + a + 5));
    ninety_nine.push_back(std::atof(out.c_str() + b + 5));
  }
  if (fifty.size() < 2) {
    std::fprintf(stderr, "backend_h1_dds: ddsperf gave no round trips:\n%s\n", out.c_str());
    return false;
  }
  fifty.erase(fifty.begin());
  ninety_nine.erase(ninety_nine.begin());
  p50 = ace::bench::median(fifty);
  p99 = ace::bench::median(ninety_nine);
  return true;
}

int lowstate_to_command(const std::string& self) {
  using namespace ace;
  const int domain = 200 + static_cast<int>((::getpid() + 7) % 30);
  interop_test::PeerChild player;
  if (!player.start({self, "--lowstate-player", std::to_string(domain)})) return 1;
  answer_states(domain, monotonic_now() + 30 * kNanosPerSecond +
                            static_cast<Nanos>(kRoundTrips) * kNanosPerMilli);
  const std::string out = player.wait_output();
  std::size_t n = 0;
  double p50 = 0.0, p99 = 0.0;
  const std::size_t at = out.find("player: ");
  if (at == std::string::npos ||
      std::sscanf(out.c_str() + at, "player: n %zu p50 %lf p99 %lf", &n, &p50, &p99) != 3 ||
      n < kRoundTrips / 2) {
    std::fprintf(stderr, "backend_h1_dds: the round trip failed: %s\n", out.c_str());
    return 1;
  }
  double base50 = 0.0, base99 = 0.0;
  if (!ddsperf_round_trip(domain + 1, base50, base99)) {
    bench::emit("backend_h1_dds", "lowstate_to_command_p50", p50, "us");
    bench::emit("backend_h1_dds", "lowstate_to_command_p99", p99, "us");
    return 0;
  }
  bench::emit("backend_h1_dds", "lowstate_to_command_p50", p50, "us", base50, p50 / base50);
  bench::emit("backend_h1_dds", "lowstate_to_command_p99", p99, "us", base99, p99 / base99);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--lowstate-player") == 0) {
    return lowstate_player(std::atoi(argv[2]));
  }
  using namespace ace;
  constexpr const char* kBench = "backend_h1_dds";
  if (!dds::available()) {
    std::printf("%s: skipped (no Cyclone DDS in this build)\n", kBench);
    return 0;
  }
  const int domain = 200 + static_cast<int>(::getpid() % 30);
  const std::string ace = ace_binary();
  const pid_t emu = fork();
  if (emu == 0) {
    (void)!freopen("/dev/null", "w", stderr);
    execl(ace.c_str(), "ace", "emu", "h1", "--domain", std::to_string(domain).c_str(), "--no-hands",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  h1dds::H1DdsConfig c = h1dds::default_h1_dds_config(h1dds::Family::Go);
  c.participant.domain = domain;
  c.participant.loopback_only = true;
  h1dds::H1DdsLink link(c);
  if (Status s = link.open(); !s) {
    std::fprintf(stderr, "%s: %s\n", kBench, s.message().c_str());
    return 1;
  }
  MonotonicClock clock;
  Nanos deadline = clock.now();
  const Nanos period = kNanosPerMilli;
  for (int k = 0; k < 3000 && link.counters().states == 0; ++k) {
    link.cycle(clock.now());
    deadline += period;
    clock.sleep_until(deadline);
  }
  link.set_active(1, true);
  h1dds::ArmTargets t;
  t.arm_count = 4;
  constexpr int kCycles = 5000;
  std::vector<double> cpu_us, error_us;
  cpu_us.reserve(kCycles);
  error_us.reserve(kCycles);
  deadline = clock.now();
  const Nanos start = deadline;
  const std::uint64_t commands_before = link.counters().commands;
  for (int k = 0; k < kCycles; ++k) {
    deadline += period;
    clock.sleep_until(deadline);
    const Nanos woke = clock.now();
    error_us.push_back(static_cast<double>(woke - deadline) * 1e-3);
    t.arm[0] = 0.0005 * (k % 200);
    link.set_targets(1, t);
    const Nanos before = bench::thread_cpu_ns();
    link.cycle(woke);
    cpu_us.push_back(static_cast<double>(bench::thread_cpu_ns() - before) * 1e-3);
  }
  const double elapsed = static_cast<double>(clock.now() - start) * 1e-9;
  const double rate = static_cast<double>(link.counters().commands - commands_before) / elapsed;
  bench::emit(kBench, "cycle_cpu_p50", bench::median(cpu_us), "us");
  bench::emit(kBench, "cycle_cpu_p99", bench::percentile(cpu_us, 0.99), "us");
  bench::emit(kBench, "achieved_rate", rate, "Hz");
  bench::emit(kBench, "period_error_p99", bench::percentile(error_us, 0.99), "us");
  link.stop();
  kill(emu, SIGINT);
  waitpid(emu, nullptr, 0);
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return 1;
  return lowstate_to_command(std::string(self, static_cast<std::size_t>(n)));
}
