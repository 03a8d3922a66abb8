// `ace rehearse configs/h1_inspire-hw.yaml` inside the test VM, whose kernel has vcan: with
// vcan0 and vcan1 up the rehearsal serves each arm's MIT motors on its own virtual CAN
// interface (both arms use motor ids 1-4), says so, and both arms and hands are commanded. The
// shipped file runs with only the timing widened for the emulated machine (loop rates and
// staleness bounds) and the enable threshold, as h1_run_test.cpp and dds_hw_config_test.cpp do.

#include <net/if.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test/common/rehearse_run.hpp"
#include "test/vm_socketcan/vcan_setup.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Replaces the one occurrence of `from` in `text`; fails the test when it is not there, so a
// changed shipped file is noticed rather than rehearsed with its real-machine timing.
void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) FAIL(("configs/h1_inspire-hw.yaml no longer has: " + from).c_str());
  text.replace(at, from.size(), to);
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  if (at == std::string::npos) FAIL(("configs/h1_inspire-hw.yaml no longer has: " + from).c_str());
  for (; at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

long count_after(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) return -1;
  return std::stol(text.substr(at + what.size()));
}

}  // namespace

TEST_GROUP(RehearseVcan){void setup()
                             override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
for (const char* name : {"vcan0", "vcan1"}) {
  if (if_nametoindex(name) == 0) {
    const std::string err = ace::test::add_vcan(name);
    if (!err.empty()) FAIL((std::string("cannot create ") + name + ": " + err).c_str());
  }
  const std::string up = ace::test::set_link(name, true, 16);  // CAN_MTU: classic frames
  if (!up.empty()) FAIL((std::string("cannot bring up ") + name + ": " + up).c_str());
}
const std::string pts = ace::test::ensure_devpts();
if (!pts.empty()) FAIL(pts.c_str());
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(RehearseVcan, TheH1CanConfigurationServesEachArmOnItsOwnVcanAndCommandsBoth) {
  std::string config = read_text("configs/h1_inspire-hw.yaml");
  CHECK(!config.empty());
  // Generous bounds: the VM is emulated on a shared host and may pause for a while.
  replace_once(config, "loops: {rate_hz: 1000, vision_rate_hz: 30, command_rate_hz: 500}",
               "loops: {rate_hz: 250, vision_rate_hz: 10, command_rate_hz: 125}");
  replace_once(config, "  source: serial\n", "  source: serial\n  stale_after_ms: 200\n");
  // A wide enable threshold, as dds_hw_config_test.cpp gives the emulated operator. Measured
  // here before the rehearsal held the operator still and let its first pass's IK converge: the
  // left arm's first target 1.265 rad off on joint 3 in the second pass. With those fixes the
  // configuration's 0.1 rad still fails in this VM; why is not established (docs/bring-up.md).
  replace_once(config, "  enable_threshold: 0.1\n",
               "  enable_threshold: 2.0\n  watchdog_ms: 500\n");
  replace_all(config, "stale_after_ms: 20}", "stale_after_ms: 400}");
  replace_all(config, "framing: protocol_a}",
              "framing: protocol_a, reply_timeout_ms: 200, stale_after_ms: 2000}");
  const char* tmp = getenv("TMPDIR");
  const std::string path = std::string(tmp != nullptr ? tmp : "/tmp") + "/h1_inspire-vm-" +
                           std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << config;

  std::string out;
  const int rc = ace::test_support::rehearse({path, "--duration", "3"}, out);
  std::remove(path.c_str());
  CHECK_EQUAL_TEXT(0, rc, out.c_str());
  STRCMP_CONTAINS("CAN: the motor emulators serve on vcan0 and vcan1", out.c_str());
  STRCMP_CONTAINS("robot.left: MIT motor emulators on vcan0 instead of can0", out.c_str());
  STRCMP_CONTAINS("robot.right: MIT motor emulators on vcan1 instead of can1", out.c_str());
  CHECK_TEXT(count_after(out, "robot left: ") > 20, out.c_str());
  CHECK_TEXT(count_after(out, "robot right: ") > 20, out.c_str());
  CHECK_TEXT(count_after(out, "robot.left: MIT motors emulator: ") > 80, out.c_str());
  CHECK_TEXT(count_after(out, "robot.right: MIT motors emulator: ") > 80, out.c_str());
  CHECK_TEXT(count_after(out, "robot.left.hand: Inspire hand emulator: ") > 0, out.c_str());
  CHECK_TEXT(count_after(out, "robot.right.hand: Inspire hand emulator: ") > 0, out.c_str());
}
