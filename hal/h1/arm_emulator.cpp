#include "hal/h1/arm_emulator.hpp"

#include <unistd.h>

#include "firmware_like/clock.hpp"
#include "firmware_like/thread_plan.hpp"

namespace ace::h1 {

namespace {
constexpr double kServeHz = 1000.0;  // as `ace emu can-arm` and `ace emu inspire` serve
}

Status ArmEmulator::start(const ArmEmulatorOptions& o) {
  if (running_.load()) return Status::error("arm emulator: already running");
  if (!o.initial_positions.empty() && o.initial_positions.size() != o.motor_ids.size()) {
    return Status::error("arm emulator: one initial position per motor id");
  }
  motors_ = {};
  for (std::size_t i = 0; i < o.motor_ids.size(); ++i) {
    mit::SimMotorConfig m;
    m.id = static_cast<std::uint8_t>(o.motor_ids[i]);
    m.initial_position = o.initial_positions.empty() ? 0.0 : o.initial_positions[i];
    // Never leave motor mode by itself: a rehearsal on a loaded machine may pause longer than
    // the firmware's timeout, which is the backend's staleness check's to catch, not this.
    m.timeout_s = 0;
    if (!motors_.add_motor(m)) {
      return Status::error("arm emulator: duplicate motor id or more than " +
                           std::to_string(mit::MitMotorBusSim::kMaxMotors) + " motors");
    }
  }
  in_process_ = o.interface.empty();
  if (in_process_) {
    loopback_ = std::make_unique<can::LoopbackBus>();
  } else if (Status s = socketcan_.open({o.interface, false}); !s) {
    return s;
  }
  if (o.hand) {
    if (Status s = pty_.open(); !s) return std::move(s).context("Inspire hand emulator");
    hand_ = std::make_unique<inspire::HandSim>(o.hand_config);
  }
  motor_commands_.store(0);
  hand_bytes_.store(0);
  running_.store(true);
  thread_ = std::thread([this] {
    // On the control loop's path in the rehearsal: a late emulator must not look like a
    // failing arm.
    (void)rt::apply_thread_class(rt::ThreadClass::kDevice, "h1_emulator");
    run();
  });
  return Status::ok();
}

void ArmEmulator::serve_hand() noexcept {
  std::uint8_t buf[512];
  for (;;) {
    const ssize_t n = ::read(pty_.fd(), buf, sizeof buf);
    if (n <= 0) break;
    hand_bytes_.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
    hand_->receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
  }
  hand_->step(1.0 / kServeHz);
  const std::size_t out = hand_->take_output(buf);
  if (out > 0) (void)!::write(pty_.fd(), buf, out);
}

void ArmEmulator::run() {
  can::Transport& bus = in_process_ ? static_cast<can::Transport&>(loopback_->b())
                                    : static_cast<can::Transport&>(socketcan_);
  MonotonicClock clock;
  const auto period = static_cast<Nanos>(1e9 / kServeHz);
  Nanos deadline = clock.now();
  while (running_.load(std::memory_order_relaxed)) {
    motors_.step(bus, 1.0 / kServeHz);
    std::uint64_t commands = 0;
    for (std::size_t i = 0; i < motors_.motor_count(); ++i) commands += motors_.motor(i).commands;
    motor_commands_.store(commands, std::memory_order_relaxed);
    if (hand_) serve_hand();
    deadline += period;
    const Nanos now = clock.now();
    if (deadline < now) deadline = now;  // behind: never burst
    clock.sleep_until(deadline);
  }
}

void ArmEmulator::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
}

}  // namespace ace::h1
