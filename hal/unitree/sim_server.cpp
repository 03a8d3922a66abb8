#include "hal/unitree/sim_server.hpp"

#include "firmware_like/clock.hpp"
#include "firmware_like/thread_plan.hpp"

namespace ace::unitree {

namespace {
constexpr double kRateHz = 500.0;  // the SDK's loop rate, as `ace emu b1` / `ace emu z1` serve
}

Status SimServer::start(const std::array<float, z1::kJoints>& z1_start) {
  if (running_.load()) return Status::error("unitree sims: already running");
  net::Endpoint any;
  if (Status s = net::parse_endpoint("127.0.0.1", 0, any); !s) return s;
  if (Status s = b1_.open(any); !s) return std::move(s).context("B1 simulator");
  if (Status s = z1_.open(any); !s) return std::move(s).context("Z1 simulator");
  z1_.place(z1_start);
  b1_port_ = b1_.socket().local().port;
  z1_port_ = z1_.socket().local().port;
  b1_commands_.store(0);
  z1_commands_.store(0);
  running_.store(true);
  thread_ = std::thread([this] {
    // On the control loop's path in the rehearsal: a late simulator must not look like a
    // failing robot.
    (void)rt::apply_thread_class(rt::ThreadClass::kDevice, "unitree_sim");
    run();
  });
  return Status::ok();
}

void SimServer::run() {
  MonotonicClock clock;
  const auto period = static_cast<Nanos>(1e9 / kRateHz);
  Nanos deadline = clock.now();
  while (running_.load(std::memory_order_relaxed)) {
    b1_.step(1.0 / kRateHz);
    z1_.step(1.0 / kRateHz);
    b1_commands_.store(b1_.counters().commands, std::memory_order_relaxed);
    z1_commands_.store(z1_.counters().commands, std::memory_order_relaxed);
    deadline += period;
    const Nanos now = clock.now();
    if (deadline < now) deadline = now;  // behind: never burst
    clock.sleep_until(deadline);
  }
}

void SimServer::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

}  // namespace ace::unitree
