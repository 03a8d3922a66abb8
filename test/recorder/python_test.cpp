// An episode read by h5py as ACT's loader reads it (test/recorder/load_episode.py), when the
// machine has Debian's python3-h5py; otherwise the test has nothing to check and passes.

#if __has_include(<hdf5.h>)
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

namespace {

// Debian's interpreter: python3-h5py lives in its dist-packages, not in other installs'.
constexpr const char* kPython = "/usr/bin/python3";
constexpr const char* kScript = "test/recorder/load_episode.py";

// Both files in one interpreter run: starting Python with numpy is the slow part.
std::string run_loader(const std::string& a, const std::string& b) {
  const std::string cmd = std::string(kPython) + " " + kScript + " '" + a + "' '" + b + "' 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    pclose(p);
  }
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

void record(const std::string& path, int jpeg_quality) {
  auto config = ace::recorder::test::small_config(path);
  config.cameras = {{"wrist", 16, 8}, {"top", 16, 8}};
  config.jpeg_quality = jpeg_quality;
  Recorder rec({false});
  CHECK_TRUE(rec.start(config).is_ok());
  auto img = std::make_unique<ImageRecord>();
  for (int i = 0; i < 100; ++i) {
    ControlRecord c;
    c.stamp_ns = 7'000'000'000 + static_cast<ace::Nanos>(i) * 1'000'000;
    c.qpos[0] = 0.5 * i;
    c.qvel[1] = -0.25 * i;
    CHECK_TRUE(rec.sink().offer(c));
    if (i % 20 == 0) {
      img->stamp_ns = c.stamp_ns;
      CHECK_TRUE(rec.sink().offer_image(0, *img));
      CHECK_TRUE(rec.sink().offer_image(1, *img));
    }
  }
  CHECK_TRUE(rec.mark(Outcome::Success).is_ok());
  CHECK_TRUE(rec.stop().is_ok());
}

}  // namespace

TEST_GROUP(H5pyLoader){};

TEST(H5pyLoader, RawAndJpegEpisodesLoadAsActReadsThem) {
  if (!std::filesystem::exists(kPython) || !std::filesystem::exists(kScript)) return;
  ace::recorder::test::TempDir dir;
  const std::string raw = dir.file("episode_0.hdf5");
  const std::string jpeg = dir.file("episode_1.hdf5");
  record(raw, 0);
  record(jpeg, 90);
  const std::string out = run_loader(raw, jpeg);
  if (out.find("No module named 'h5py'") != std::string::npos) return;  // no python3-h5py
  const std::string r = out.substr(0, out.find('\n'));
  const std::string j = out.substr(r.size() + (r.size() < out.size() ? 1 : 0));
  // Row 50 of 100: qpos 25, qvel -12.5; /action[50:] has 50 rows of 2 columns.
  STRCMP_EQUAL(
      "sim=0 compress=0 len=100 qpos=25.000 qvel=-12.500 action=50x2 cams=top,wrist "
      "image=8x16x3:uint8 jpeg=0 task=stack cups outcome=success complete=1 dt_ns=1000000",
      r.c_str());
  STRCMP_CONTAINS("sim=0 compress=1 len=100 qpos=25.000 qvel=-12.500 action=50x2", j.c_str());
  STRCMP_CONTAINS(":uint8 jpeg=1 task=stack cups outcome=success complete=1", j.c_str());
}
#endif
