// `ace run --lock-memory` (loops.lock_memory) locks the pipeline's memory once its stages are
// configured, and the summary says so, or which limit kept it from doing so. The deployed
// service passes --lock-memory (scripts/package/run-service).

#include <cstring>
#include <string>

#include "test/app/run_child.hpp"

#include <CppUTest/TestHarness.h>

TEST_GROUP(MemoryLockRun){void setup()
                              override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(MemoryLockRun, TheSummarySaysWhetherMemoryIsLockedAndWhy) {
  for (const bool lock : {false, true}) {
    ace::app_test::RunChild child;
    std::vector<std::string> words{"--duration", "0.5", "--quiet", "--no-keys", "--telemetry", ""};
    if (lock) words.push_back("--lock-memory");
    CHECK_TRUE(child.start(words, false));
    CHECK_EQUAL_TEXT(0, child.wait_exit(60), child.output().c_str());
    const std::string& out = child.output();
    if (!lock) {
      STRCMP_CONTAINS("  memory: not locked (not requested)\n", out.c_str());
      continue;
    }
    // Locked where the limit is unlimited or the process holds CAP_IPC_LOCK (root in CI),
    // otherwise the limit is named; either way the run completed.
    const bool locked = out.find("  memory: locked (mlockall, on fault)\n") != std::string::npos;
    const bool explained =
        out.find("  memory: not locked: the memlock limit is ") != std::string::npos;
    CHECK_TEXT(locked || explained, out.c_str());
  }
}
