// Each fault's occurrences and where it happened, as the operator console lists them: a fault
// raised every cycle while it lasts counts once per occurrence, and an e-stop names both arms.

#include "app/run/fault_sites.hpp"

#include <memory>

#include "app/run/pipeline.hpp"
#include "test/app/run_child.hpp"
#include "test/common/owned_pipeline.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

TEST_GROUP(FaultSites) {
  test_support::OwnedPipeline pipeline;
  void setup() override {
    pipeline.begin();
  }
  void teardown() override {
    pipeline.end();
  }
};

TEST(FaultSites, AFaultCountsOncePerOccurrenceNotPerCycle) {
  app::AppFaults f;
  for (int cycle = 0; cycle < 5; ++cycle) f.set(app::AppFault::HandLost, true);
  CHECK_EQUAL(1u, f.count(app::AppFault::HandLost));
  f.set(app::AppFault::HandLost, false);
  f.set(app::AppFault::HandLost, false);
  f.set(app::AppFault::HandLost, true);
  CHECK_EQUAL(2u, f.count(app::AppFault::HandLost));
  CHECK_EQUAL(0u, f.count(app::AppFault::ExoBus));
}

TEST(FaultSites, AnEStopNamesEveryArmItStopped) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  CHECK_TRUE(pipeline->build(c).is_ok());
  CHECK_TRUE(pipeline->start().is_ok());
  pipeline->request_start();
  for (int i = 0; i < 200 && pipeline->robot_stage(1)->sent() < 50; ++i) app_test::sleep_ms(10);
  pipeline->trigger_estop();
  for (int i = 0; i < 100 && !pipeline->faults().active(app::AppFault::EStop); ++i) {
    app_test::sleep_ms(10);
  }
  app_test::sleep_ms(50);
  CHECK_EQUAL(1u, pipeline->faults().count(app::AppFault::EStop));
  STRCMP_EQUAL("robot left: stopped; robot right: stopped",
               app::fault_sites(*pipeline, app::AppFault::EStop).c_str());
  // A fault of the pipeline as a whole names no site.
  STRCMP_EQUAL("", app::fault_sites(*pipeline, app::AppFault::HandLost).c_str());
}
