// gRPC keeps process-wide state (thread pools, caches) that outlives any one test and is
// allocated on its own threads, so CppUTest's per-test leak accounting cannot apply to it:
// this suite turns it off and relies on the ASan build's leak checking instead.

// The plugin header needs the harness first.
// clang-format off
#include <CppUTest/TestHarness.h>
#include <CppUTest/MemoryLeakWarningPlugin.h>
// clang-format on

namespace {
const bool kLeakCountingOff = [] {
  MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
  return true;
}();
}  // namespace
