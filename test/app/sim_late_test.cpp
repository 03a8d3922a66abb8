// A simulated device that answers late is not a hardware fault: on a loaded machine the
// in-process servo-bus emulator's thread may reply after the cycle's budget, and the simulated
// rig must then say sim_late (and count late replies), never exo_bus. The same late replies on
// a bus that is not simulated are a bus fault, as the strict timeouts of real hardware demand.

#include <memory>

#include "app/run/exo_stage.hpp"
#include "app/run/pipeline.hpp"
#include "firmware_like/data_path.hpp"
#include "hal/dynamixel/emulator.hpp"
#include "hal/dynamixel/emulator_motion.hpp"
#include "test/app/run_child.hpp"
#include "test/common/owned_pipeline.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

TEST_GROUP(SimLate) {
  test_support::OwnedPipeline pipeline;
  void setup() override {
    pipeline.begin();
  }
  void teardown() override {
    pipeline.end();
  }
};

TEST(SimLate, ALateEmulatorIsSimLateNotABusFault) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  CHECK_TRUE(pipeline->build(c).is_ok());
  CHECK_TRUE(pipeline->start().is_ok());
  // 2.5 ms added to every reply of the right arm's emulator, as a loaded machine makes it:
  // beyond the simulated bus's budget (30 % of the 1 ms period, which the port's poll rounds up
  // to 1 ms).
  pipeline->exo_emulator(1)->set_extra_delay_us(2500);
  for (int i = 0; i < 200 && pipeline->exo_stage(1)->counts().late_replies < 20; ++i) {
    app_test::sleep_ms(10);
  }
  pipeline->stop();
  const app::ExoStage::Counts right = pipeline->exo_stage(1)->counts();
  CHECK_TRUE(right.late_replies >= 20);
  LONGS_EQUAL(0, right.timeouts);
  CHECK_TRUE(pipeline->faults().latched(app::AppFault::SimLate));
  CHECK_FALSE(pipeline->faults().latched(app::AppFault::ExoBus));
  STRCMP_EQUAL("sim_late", app::app_fault_name(app::AppFault::SimLate));
}

TEST(SimLate, TheSameLateRepliesOnARealBusAreABusFault) {
  dxl::Emulator emulator;
  dxl::EmulatorOptions o;
  o.motion = dxl::human_motion(1);
  CHECK_TRUE(emulator.start(o).is_ok());
  app::WristRing ring;
  app::AppFaults faults;
  auto telemetry = std::make_unique<app::LatencyTelemetry>();
  app::ExoStageConfig ec;
  ec.port = emulator.path();
  ec.model_file = resolve_data_path("robots/exo/right_arm.yaml");
  ec.cycle_timeout = 300 * kNanosPerMicro;
  ec.simulated = false;  // what a real U2D2 bus gets
  app::ExoStage stage(ec, ring, faults, *telemetry);
  const Status s = stage.configure();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  emulator.set_extra_delay_us(2500);
  bool fault_seen = false;
  CycleInfo cycle;
  MonotonicClock clock;
  Nanos deadline = clock.now();
  for (int k = 0; k < 50; ++k) {
    deadline += kNanosPerMilli;  // paced as the 1 kHz loop paces it
    clock.sleep_until(deadline);
    cycle.start = monotonic_now();
    stage.step(cycle);
    fault_seen = fault_seen || stage.bus_fault();
    CHECK_FALSE(stage.sim_late());
    app::WristMsg m;
    while (ring.try_pop(m)) {
    }
    ++cycle.cycle;
  }
  emulator.stop();
  CHECK_TRUE(fault_seen);
  CHECK_TRUE(stage.counts().timeouts > 0);
  LONGS_EQUAL(0, stage.counts().late_replies);
}
