// `ace rehearse configs/h1_inspire-dds-hw.yaml`: the H1 simulator of `ace emu h1` in process on
// a DDS domain of its own, loopback only, the arms placed at the mapping's first target; the
// config's real DDS backend commands both arms over rt/arm_sdk and the run ends cleanly.

#include <string>
#include <vector>

#include "hal/dds/dds.hpp"
#include "test/common/emulated.hpp"
#include "test/common/rehearse_run.hpp"
#include "test/common/skip.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

TEST_GROUP(RehearseDds){void setup()
                            override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(RehearseDds, TheH1DdsHardwareConfigurationCommandsBothArms) {
  if (!ace::dds::available()) {
    ace::test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  if (ace::test_support::under_emulator()) {
    // Measured: beside Cyclone's threads the 1 kHz loop ran 552 of its 2000 cycles, the left
    // arm's safe enable was refused (IK's partial first target) and the in-process simulator's
    // state reports missed the real backend's report timeout (robot_link_lost).
    ace::test_support::report_skip(
        "under qemu-user the rehearsal's 1 kHz loop gets about a quarter of its cycles beside "
        "Cyclone DDS; the x86-64 variants run this test (test/h1_dds's link tests run here)");
    return;
  }
  std::string out;
  const int rc =
      ace::test_support::rehearse({"configs/h1_inspire-dds-hw.yaml", "--duration", "2"}, out);
  CHECK_EQUAL_TEXT(0, rc, out.c_str());
  STRCMP_CONTAINS("robot.h1_dds: H1 simulator (ace emu h1) in process on DDS domain", out.c_str());
  STRCMP_CONTAINS("loopback only, instead of domain 0", out.c_str());
  for (const char* arm : {"robot left: ", "robot right: "}) {
    const std::size_t at = out.find(arm);
    CHECK_TEXT(at != std::string::npos, out.c_str());
    CHECK_TEXT(std::stol(out.substr(at + std::string(arm).size())) > 100, out.c_str());
  }
  const std::string device = "robot.h1_dds: H1 (rt/arm_sdk) emulator: ";
  const std::size_t at = out.find(device);
  CHECK_TEXT(at != std::string::npos, out.c_str());
  CHECK_TEXT(std::stol(out.substr(at + device.size())) > 100, out.c_str());
}
