// Bench `backend_sim`: the simulated Franka Panda + gripper (exact kinematics, 1 ms integration
// steps) at the Franka's 1 kHz: per-cycle cost of send + poll, achieved rate, period jitter.
// Also the cost of one offscreen 640x480 frame (MuJoCo + EGL), which is not a per-cycle cost.

#include <cmath>
#include <cstdio>
#include <vector>

#include "hal/sim/sim_backend.hpp"
#include "hal/sim/sim_presets.hpp"
#include "hal/sim/sim_renderer.hpp"
#include "test/bench/bench_backend_loop.hpp"

int main() {
  using namespace ace;
  constexpr const char* kBench = "backend_sim";
  sim::SimConfig config;
  if (Status s = sim::sim_preset_config("franka", config); !s) {
    std::fprintf(stderr, "bench_backend_sim: %s\n", s.message().c_str());
    return 1;
  }
  config.initial = {0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8};
  sim::SimBackend arm(config);
  if (Status s = arm.configure(); !s) {
    std::fprintf(stderr, "bench_backend_sim: %s\n", s.message().c_str());
    return 1;
  }
  if (Status s = arm.activate(); !s) {
    std::fprintf(stderr, "bench_backend_sim: %s\n", s.message().c_str());
    return 1;
  }
  robot::RobotState state;
  (void)arm.poll(state);
  robot::RobotCommand c;
  c.arm_count = state.arm_count;
  c.hand_count = state.hand_count;
  c.arm = state.arm;
  const double q0 = state.arm[0];
  const bool ok = bench::run_backend_loop(
      kBench, 1000.0,
      [&](int k) {
        c.stamp = monotonic_now();
        c.arm[0] = q0 + 0.3 * std::sin(0.002 * k);
        c.hand[0] = 0.5 + 0.5 * std::sin(0.001 * k);
        return arm.send(c) == robot::RobotError::None && arm.poll(state) == robot::RobotError::None;
      },
      [](double) {});
  if (!ok) {
    std::fprintf(stderr, "bench_backend_sim: a cycle failed: %s\n",
                 robot::robot_error_name(arm.last_error()));
    return 1;
  }
  (void)arm.safe_stop();

  sim::SimRenderer renderer;
  if (Status s = renderer.open(config.model_path, 1); !s) {
    std::fprintf(stderr, "bench_backend_sim: no render numbers: %s\n", s.message().c_str());
    return 0;
  }
  sim::RgbImage frame;
  std::vector<double> ms;
  const int frames = bench::quick() ? 5 : 30;
  for (int k = 0; k < frames; ++k) {
    state.arm[0] = q0 + 0.02 * k;
    const Nanos t0 = monotonic_now();
    if (!renderer.render(state, frame)) return 1;
    ms.push_back(static_cast<double>(monotonic_now() - t0) / 1e6);
  }
  bench::emit(kBench, "render_640x480_ms", bench::median(ms), "ms");
  return 0;
}
