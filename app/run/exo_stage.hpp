#pragma once
// Control loop, first: one exoskeleton arm. Each cycle reads the six encoders over the servo
// bus (the real driver, on a U2D2 or the emulator's pty), runs the arm's FK and pushes the
// wrist pose, stamped with the encoder reply time. A failed read keeps the last good sample;
// once it is older than the stale limit the message says so and the arm holds.

#include <atomic>
#include <cstdint>
#include <string>

#include "app/run/app_faults.hpp"
#include "app/run/latency.hpp"
#include "app/run/messages.hpp"
#include "firmware_like/stage.hpp"
#include "hal/dynamixel/exo_bus.hpp"
#include "robots/kinematics/forward_kinematics.hpp"
#include "robots/kinematics/model.hpp"

namespace ace::app {

struct ExoStageConfig {
  const char* name = "exo";
  std::string port;
  std::string model_file;
  std::string calibration_file;  // empty: sign +1, offset 0 (the emulator's convention)
  Nanos stale_after = 20 * kNanosPerMilli;
  Nanos cycle_timeout = 0;  // 0: the driver's bound (wire time + latency timers + 2 ms)
  // The bus is the in-process emulator: a reply that misses the cycle's budget means this
  // machine ran the emulator's thread late, not that a bus failed. It is counted as a late
  // reply and raises sim_late, never exo_bus (the data still goes stale and the arm holds).
  bool simulated = false;
};

class ExoStage final : public Stage {
 public:
  ExoStage(ExoStageConfig config, WristRing& out, AppFaults& faults, LatencyTelemetry& telemetry)
      : config_(std::move(config)), out_(out), faults_(faults), telemetry_(telemetry) {}
  const char* name() const noexcept override { return config_.name; }
  Status configure() override;
  void step(const CycleInfo& cycle) noexcept override;
  void shutdown() noexcept override {}

  const dxl::ExoBus& bus() const noexcept { return bus_; }
  std::uint64_t stale_cycles() const noexcept { return stale_cycles_; }
  // The last cycle's read failed (same thread as step()).
  bool bus_fault() const noexcept { return bus_fault_; }
  // The last cycle's emulator reply came late (simulated buses only; same thread as step()).
  bool sim_late() const noexcept { return sim_late_; }

  // Event counts for the status line and the summary, readable from any thread: failed cycles
  // by reason, and stale periods (each time the data went stale, however long it stayed so).
  struct Counts {
    std::uint64_t crc_errors = 0;
    std::uint64_t timeouts = 0;
    std::uint64_t late_replies = 0;  // simulated bus: replies that missed the budget
    std::uint64_t missing_servo = 0;
    std::uint64_t other = 0;  // servo error, port lost
    std::uint64_t stale_periods = 0;
    std::uint8_t last_missing_id = 0;
  };
  Counts counts() const noexcept;

 private:
  ExoStageConfig config_;
  WristRing& out_;
  AppFaults& faults_;
  LatencyTelemetry& telemetry_;
  dxl::ExoBus bus_;
  kinematics::Model<8> model_;
  kinematics::Data<8> data_;
  kinematics::Model<8>::Config q_;
  WristSample wrist_{};
  std::uint64_t last_sequence_ = 0;
  std::uint64_t stale_cycles_ = 0;
  bool bus_fault_ = false;
  bool sim_late_ = false;
  bool was_stale_ = false;
  std::atomic<std::uint64_t> crc_errors_{0};
  std::atomic<std::uint64_t> late_replies_{0};
  std::atomic<std::uint64_t> timeouts_{0};
  std::atomic<std::uint64_t> missing_servo_{0};
  std::atomic<std::uint64_t> other_faults_{0};
  std::atomic<std::uint64_t> stale_periods_{0};
  std::atomic<std::uint8_t> last_missing_id_{0};
};

}  // namespace ace::app
