// The operator console in Debian's chromium (headless, puppeteer-core): test/browser/
// console_browser.mjs runs this variant's `ace run --web --record` on the simulated rig, checks
// the page against the run's state, records an episode from the page's buttons, clicks the
// e-stop and sees the robot stop, and saves screenshots to build/. The page's JavaScript is
// unit-tested with node's own runner and linted with ESLint. scripts/setup installs chromium
// and the npm packages (test/browser/package-lock.json); without them these tests are skipped.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "test/app/run_child.hpp"
#include "test/common/skip.hpp"
#include "test/grpc/python_client.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using ace::grpc_test::run_command;

bool have(const char* path) {
  return access(path, X_OK) == 0 || access(path, R_OK) == 0;
}

const char* missing_tool() {
  if (!have("/usr/bin/node")) return "no /usr/bin/node (scripts/setup)";
  if (!have("test/browser/node_modules")) return "no test/browser/node_modules (scripts/setup)";
  return nullptr;
}

int exit_status(int rc) {
  return rc >= 0 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST_GROUP(ConsolePage){};

TEST(ConsolePage, ThePagesModelPassesNodesTestRunner) {
  if (!have("/usr/bin/node")) {
    ace::test_support::report_skip("no /usr/bin/node (scripts/setup)");
    return;
  }
  std::string out;
  const int rc = run_command("/usr/bin/node --test app/web/test/", out);
  if (exit_status(rc) != 0) FAIL(out.c_str());
}

TEST(ConsolePage, ThePagesJavaScriptIsLintClean) {
  if (const char* why = missing_tool()) {
    ace::test_support::report_skip(why);
    return;
  }
  std::string out;
  const int rc = run_command(
      "test/browser/node_modules/.bin/eslint -c test/browser/eslint.config.mjs app/web "
      "test/browser",
      out);
  if (exit_status(rc) != 0) FAIL(out.c_str());
}

TEST(ConsolePage, InHeadlessChromiumAgainstTheSimulatedRig) {
  if (const char* why = missing_tool()) {
    ace::test_support::report_skip(why);
    return;
  }
  const std::string ace_binary = ace::app_test::RunChild::own_ace_binary();
  if (ace_binary.empty()) {
    ace::test_support::report_skip("this variant has no ace binary to run (cross build)");
    return;
  }
  // The page under test is the same in every variant, and the release variant runs it: a
  // sanitized `ace` beside Chromium drawing WebGL on the CPU (SwiftShader) and CI compiling the
  // next variant missed the page's deadlines (state updates, the watchdog).
  if (const char* san = std::getenv("ACE_SANITIZER"); san != nullptr && *san != '\0') {
    ace::test_support::report_skip(std::string("the browser test runs in the release variant (") +
                                   san + " build: too slow beside Chromium's CPU WebGL)");
    return;
  }
  std::string out;
  const int rc =
      run_command("/usr/bin/node test/browser/console_browser.mjs " + ace_binary + " build", out);
  const int status = exit_status(rc);
  if (status == 77) {
    ace::test_support::report_skip(out);
    return;
  }
  if (status != 0) FAIL(out.c_str());
  std::printf("\n  %s", out.c_str());
}
