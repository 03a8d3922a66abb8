// ros2_topics: what ace-rt's ROS 2 topics cost. (1) The publishing cycle on its own thread with
// every topic on (two robot arms, two exoskeleton arms, /tf, /diagnostics at every cycle),
// thread CPU time per cycle, 100 Hz for 20 s (ACE_BENCH_QUICK=1: 5 s), with the Fast DDS ROS 2
// peer subscribed to every topic when it is built (build/peers/fastdds_ros_peer). (2) The
// simulated rig's control loop with the topics off and on in alternating runs of the same
// length (off, on, on, off, off, on; quick: off, on), its period error p99 in each; the ratio
// of the medians on over off is period_error_ratio (goal <= 1.1). Loopback only, on a domain of
// the bench's own.

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "app/run/pipeline.hpp"
#include "app/run/ros_bridge.hpp"
#include "app/run/run_config.hpp"
#include "pipeline/ros2/ros_topics.hpp"
#include "test/bench/bench_json.hpp"
#include "test/dds_interop/peer_child.hpp"

namespace {

using namespace ace;
constexpr const char* kBench = "ros2_topics";

class QuietRun final : public ros2::RosRunSource {
 public:
  void describe(ros2::DiagnosticsMessage& out) noexcept override {
    out.status(dds::ros::kOk, "ace: run", "tracking the operator", "bench");
    out.value("state", "tracking");
    out.value("active_faults", "none");
    for (const char* arm : {"ace: robot left arm", "ace: robot right arm"}) {
      out.status(dds::ros::kOk, arm, "link up", "xarm_mock");
      out.value("commands_sent", "123456");
    }
  }
  void external_estop() noexcept override {}
};

ros2::RosFrame busy_frame(Nanos now, int k) {
  ros2::RosFrame f;
  f.stamp = now;
  for (auto& a : f.arm) {
    a.enabled = true;
    a.arm_count = 7;
    a.hand_count = 10;
    a.measured_stamp = a.commanded_stamp = now;
    for (std::size_t j = 0; j < 17; ++j) a.measured[j] = a.commanded[j] = 0.001 * (k + j);
    a.target = {true, now, {0.3, 0.0, 0.2}, {0.0, 0.0, 0.0, 1.0}};
  }
  for (auto& x : f.exo) {
    x.wrist = {true, now, {0.1, 0.2, 0.3}, {0.0, 0.0, 0.0, 1.0}};
    x.hand_present = true;
    x.hand_stamp = now;  // a new camera frame every cycle: the worst case
  }
  return f;
}

// (1) The publishing cycle alone.
int publish_cost(int domain, double seconds) {
  ros2::RosTopicsConfig c;
  c.participant.domain = domain;
  c.participant.loopback_only = true;
  c.robot_arm = {true, true};
  c.exo_arm = {true, true};
  c.diagnostics_hz = 100.0;
  for (std::size_t r = 0; r < 2; ++r) {
    for (int j = 0; j < 17; ++j) c.measured_names[r].push_back("joint_" + std::to_string(j + 1));
    c.commanded_names[r] = c.measured_names[r];
  }
  ros2::RosFrameChannel frames;
  QuietRun run;
  ros2::RosTopics topics;
  if (Status s = topics.open(c, frames, run); !s) {
    std::fprintf(stderr, "%s: %s\n", kBench, s.message().c_str());
    return 1;
  }
  // Give a subscribing peer time to match every writer.
  const Nanos settle = monotonic_now() + 3 * kNanosPerSecond;
  while (topics.matched_readers() < 11 && monotonic_now() < settle) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::uint32_t matched = topics.matched_readers();
  const int cycles = static_cast<int>(seconds * 100.0);
  std::vector<double> cpu_us;
  cpu_us.reserve(static_cast<std::size_t>(cycles));
  MonotonicClock clock;
  Nanos deadline = clock.now();
  const std::uint64_t writes_before = topics.writes();
  for (int k = 0; k < cycles; ++k) {
    deadline += 10 * kNanosPerMilli;
    clock.sleep_until(deadline);
    frames.write(busy_frame(clock.now(), k));
    const Nanos before = bench::thread_cpu_ns();
    topics.publish_cycle(clock.now());
    cpu_us.push_back(static_cast<double>(bench::thread_cpu_ns() - before) * 1e-3);
  }
  std::printf("%s: %u readers matched, %llu refused, %llu pool misses\n", kBench, matched,
              static_cast<unsigned long long>(topics.refused()),
              static_cast<unsigned long long>(topics.pool_misses()));
  bench::emit(kBench, "publish_cpu_p50_us", bench::median(cpu_us), "us");
  bench::emit(kBench, "publish_cpu_p99_us", bench::percentile(cpu_us, 0.99), "us");
  bench::emit(kBench, "samples_per_cycle",
              static_cast<double>(topics.writes() - writes_before) / cycles, "count");
  bench::emit(kBench, "allocations_after_warmup", static_cast<double>(topics.allocations()),
              "count");
  bench::emit(kBench, "readers_matched", static_cast<double>(matched), "count");
  return 0;
}

// (2) One run of the simulated rig; its control loop's period error p99 [us], < 0 on failure.
double rig_period_error_p99(bool ros, int domain, double seconds) {
  app::RunConfig config = app::default_run_config();
  config.telemetry_file.clear();
  config.ros2.enabled = ros;
  config.ros2.domain = domain;
  config.ros2.loopback = true;
  app::Pipeline pipeline;
  app::RosBridge bridge(pipeline);
  Status s = pipeline.build(config);
  if (s && ros) s = bridge.open();
  if (s) s = pipeline.start();
  if (s && ros) s = bridge.start();
  if (!s) {
    std::fprintf(stderr, "%s: %s\n", kBench, s.message().c_str());
    return -1.0;
  }
  pipeline.request_start();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  bridge.stop();
  pipeline.stop();
  return static_cast<double>(pipeline.control_loop().period_error().percentile(0.99)) * 1e-3;
}

}  // namespace

int main() {
  if (!dds::available()) {
    std::printf("%s: skipped (no Cyclone DDS in this build)\n", kBench);
    return 0;
  }
  const char* quick = std::getenv("ACE_BENCH_QUICK");
  const bool fast = quick != nullptr && *quick == '1';
  const int domain = 230 - static_cast<int>(::getpid() % 20);
  const double publish_s = fast ? 5.0 : 20.0;
  const double run_s = fast ? 4.0 : 8.0;
  const std::vector<bool> order = fast ? std::vector<bool>{false, true}
                                       : std::vector<bool>{false, true, true, false, false, true};

  const std::string peer = interop_test::beside_suite("peers/fastdds_ros_peer");
  interop_test::PeerChild listener;
  const double listen_s = publish_s + run_s * static_cast<double>(order.size()) + 20.0;
  if (!peer.empty()) {
    (void)listener.start({peer, "listen", "--domain", std::to_string(domain), "--namespace", "/ace",
                          "--seconds", std::to_string(static_cast<int>(listen_s))});
  } else {
    std::printf("%s: no Fast DDS ROS 2 peer built: publishing with no subscriber\n", kBench);
  }
  if (publish_cost(domain, publish_s) != 0) return 1;
  std::vector<double> off, on;
  for (bool ros : order) {
    const double p99 = rig_period_error_p99(ros, domain, run_s);
    if (p99 < 0.0) return 1;
    std::printf("%s: control loop period error p99 %.1f us with the topics %s\n", kBench, p99,
                ros ? "on" : "off");
    (ros ? on : off).push_back(p99);
  }
  const double off_p99 = bench::median(off), on_p99 = bench::median(on);
  bench::emit(kBench, "period_error_p99_us", on_p99, "us", off_p99, on_p99 / off_p99);
  bench::emit(kBench, "period_error_ratio", on_p99 / off_p99, "ratio");
  return 0;
}
