// `ace` from any directory: the binary finds its robot files, configurations and hand models
// beside itself (a checkout's build/ or an installed prefix), never in the working directory.
// These tests install the variant's own binary with scripts/install into a temporary prefix and
// run it, and the checkout's binary, from a directory that holds nothing of the project.

#include <stdlib.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "test/app/run_child.hpp"
#include "test/common/skip.hpp"
#include "test/common/test_data.hpp"

#include <CppUTest/TestHarness.h>

namespace {

std::string make_scratch_dir(const char* tag) {
  std::string pattern = std::string("/tmp/ace-") + tag + "-XXXXXX";
  return mkdtemp(pattern.data()) != nullptr ? pattern : std::string();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `command` in `dir` with none of ace's path overrides set; returns the exit code and
// leaves stdout and stderr in `output`.
int run_in(const std::string& dir, const std::string& command, std::string& output) {
  const std::string log = dir + "/.log";
  const std::string line =
      "cd '" + dir + "' && env -u ACE_DATA_DIR -u ACE_MODEL_DIR ASAN_OPTIONS=detect_leaks=0 " +
      command + " >'" + log + "' 2>&1";
  const int status = std::system(line.c_str());
  output = read_all(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  return std::filesystem::absolute(path, ec).string();
}

}  // namespace

TEST_GROUP(Install) {
  std::string prefix;
  std::string elsewhere;
  std::string binary;

  void setup() override {
    binary = ace::app_test::RunChild::own_ace_binary();
    prefix = make_scratch_dir("prefix");
    elsewhere = make_scratch_dir("cwd");
  }
  void teardown() override {
    std::error_code ec;
    if (!prefix.empty()) std::filesystem::remove_all(prefix, ec);
    if (!elsewhere.empty()) std::filesystem::remove_all(elsewhere, ec);
  }
  bool ready() {
    if (binary.empty()) {
      ace::test_support::report_skip(
          "no executable ace binary of this variant beside its suites"
          " (under qemu-user the suites cannot exec one)");
      return false;
    }
    CHECK_FALSE(prefix.empty());
    CHECK_FALSE(elsewhere.empty());
    return true;
  }
};

TEST(Install, TheCheckoutsBinaryRunsFromAnotherDirectory) {
  if (!ready()) return;
  std::string out;
  const int rc = run_in(elsewhere, binary + " run --duration 0.5 --quiet --no-keys", out);
  if (rc != 0) FAIL(("exit " + std::to_string(rc) + ":\n" + out).c_str());
  // The default telemetry file goes under the working directory's build/, made on demand.
  CHECK_TRUE(std::filesystem::exists(elsewhere + "/build/ace-run-latency.txt"));
}

TEST(Install, TheInstalledAceFindsItsDataFromAnotherDirectory) {
  if (!ready()) return;
  std::string out;
  int rc =
      run_in(elsewhere,
             absolute("scripts/install") + " --prefix '" + prefix + "' --binary " + binary, out);
  if (rc != 0) FAIL(("install: exit " + std::to_string(rc) + ":\n" + out).c_str());
  for (const char* file :
       {"bin/ace", "share/ace-rt/robots/xarm7/xarm7.yaml", "share/ace-rt/robots/exo/right_arm.yaml",
        "share/ace-rt/configs/h1_inspire.yaml", "share/ace-rt/models/hand_landmark_full.tflite",
        "share/doc/ace-rt/README.md", "share/doc/ace-rt/docs/architecture.md"}) {
    if (!std::filesystem::exists(prefix + "/" + file))
      FAIL((std::string(file) + " missing").c_str());
  }
  CHECK_FALSE(std::filesystem::exists(prefix + "/share/ace-rt/robots/kinematics"));
  // The console's page, and the 3D view's library make copied next to it from npm.
  CHECK_TRUE(std::filesystem::exists(prefix + "/share/ace-rt/app/web/index.html"));
  if (std::filesystem::exists(absolute("app/web/vendor/three.module.js"))) {
    CHECK_TRUE(std::filesystem::exists(prefix + "/share/ace-rt/app/web/vendor/three.module.js"));
    CHECK_TRUE(std::filesystem::exists(prefix + "/share/ace-rt/app/web/vendor/three.core.js"));
  }

  const std::string ace = prefix + "/bin/ace";
  rc = run_in(elsewhere, ace + " run --duration 0.5 --quiet --no-keys", out);
  if (rc != 0) FAIL(("ace run: exit " + std::to_string(rc) + ":\n" + out).c_str());
  // A configuration named as in the docs is found among the installed ones.
  rc = run_in(elsewhere,
              ace +
                  " run --config configs/h1_inspire.yaml --duration 0.5 --quiet "
                  "--no-keys",
              out);
  if (rc != 0) FAIL(("ace run --config: exit " + std::to_string(rc) + ":\n" + out).c_str());
  // The hand models come from the install, the video is the user's (an absolute path).
  rc = run_in(elsewhere,
              ace + " hand --source '" + absolute(ace::test_support::reference_video_path()) +
                  "' --frames 3",
              out);
  if (rc != 0) FAIL(("ace hand: exit " + std::to_string(rc) + ":\n" + out).c_str());
  if (out.find("hand present           3 (100.0%)") == std::string::npos) {
    FAIL(("ace hand did not track the hand in 3 frames:\n" + out).c_str());
  }
}

TEST(Install, AMissingModelFolderIsNamed) {
  if (!ready()) return;
  std::string out;
  const int rc = run_in(elsewhere,
                        binary + " hand --models no-such-dir --source '" +
                            absolute(ace::test_support::reference_video_path()) + "' --frames 1",
                        out);
  CHECK_TRUE(rc != 0);
  if (out.find("ace hand: ") == std::string::npos || out.find("no-such-dir") == std::string::npos) {
    FAIL(("unexpected output:\n" + out).c_str());
  }
}
