// The console's wrist-camera view on the running pipeline: with a video, the state carries the
// newest tracked frame as a JPEG that decodes to its stated size, at most five new frames a
// second however often the state is asked for, with the tracker's 21 landmarks inside the
// image, and the vision loop still allocates nothing; a scripted hand is named as such.

#include <cmath>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/run/pipeline.hpp"
#include "app/run/run_control.hpp"
#include "app/run/web_bridge.hpp"
#include "pipeline/recorder/jpeg_codec.hpp"
#include "test/app/reference_video.hpp"
#include "test/app/run_child.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

#ifdef ACE_HAVE_WEB

using namespace ace;
using ace::app_test::sleep_ms;

namespace {

std::vector<std::uint8_t> from_base64(const std::string& text) {
  std::vector<std::uint8_t> out;
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) break;  // '=' or the closing quote
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<std::uint8_t>((bits >> count) & 0xff));
    }
  }
  return out;
}

double number_of(const std::string& json, const std::string& name, std::size_t from) {
  const std::size_t at = json.find("\"" + name + "\":", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + name.size() + 3, nullptr);
}

std::vector<double> landmarks_of(const std::string& json, std::size_t from) {
  std::vector<double> out;
  std::size_t at = json.find("\"landmarks\":[", from);
  if (at == std::string::npos) return out;
  at += 13;
  while (json[at] != ']') {
    char* end = nullptr;
    out.push_back(std::strtod(json.c_str() + at, &end));
    at = static_cast<std::size_t>(end - json.c_str());
    if (json[at] == ',') ++at;
  }
  return out;
}

}  // namespace

TEST_GROUP(WebCamera){// Whole-pipeline test: plain new/delete (see safety_e2e_test.cpp).
                      void setup()
                          override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(WebCamera, AVideoRunShowsTheTrackedFrameWithItsLandmarksAtMostFiveTimesASecond) {
  if (!app_test::video_run_possible("WebCamera.AVideoRunShowsTheTrackedFrame")) return;
  if (!recorder::jpeg_available()) {
    ace::test_support::report_skip("this build has no JPEG encoder (OpenCV imgcodecs)");
    return;
  }
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  c.hand_source = app::HandSource::video;
  c.hand_input[1].video = app_test::reference_video();
  c.model_dir = app_test::model_dir();
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  CHECK_TRUE(bridge.enable_scene().is_ok());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  // Asked for every 50 ms (twice the console's push rate), as over 2.5 s.
  std::set<double> frames;
  std::string state;
  for (int t = 0; t < 2500; t += 50) {
    state = bridge.state_json();
    const std::size_t at = state.find("{\"arm\":\"right\",\"source\":\"video\"");
    CHECK_TRUE(at != std::string::npos);
    const double frame = number_of(state, "frame", at);
    if (std::isfinite(frame)) frames.insert(frame);
    sleep_ms(50);
  }
  p->stop();
  std::printf("\n  %zu distinct camera frames in the state over 2.5 s\n", frames.size());
  CHECK_TRUE(frames.size() >= 3);
  CHECK_TRUE(frames.size() <= 2500 / 200 + 1);
  // Only the right arm has a video: the left has no hand stage, hence no camera.
  CHECK_TRUE(state.find("{\"arm\":\"left\",\"source\"") == std::string::npos);
  const std::size_t at = state.find("{\"arm\":\"right\",\"source\":\"video\"");
  const int width = static_cast<int>(number_of(state, "width", at));
  const int height = static_cast<int>(number_of(state, "height", at));
  // The 1280 x 720 video, every 7th pixel: 182 x 102 (at most 192 x 144).
  LONGS_EQUAL(1280 / 7, width);
  LONGS_EQUAL(720 / 7, height);
  const std::size_t jpeg_at = state.find("\"jpeg\":\"", at);
  CHECK_TRUE(jpeg_at != std::string::npos);
  const std::vector<std::uint8_t> jpeg = from_base64(state.substr(jpeg_at + 8));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(3 * width * height));
  const Status d = recorder::decode_jpeg(jpeg.data(), jpeg.size(), static_cast<std::size_t>(width),
                                         static_cast<std::size_t>(height), rgb.data());
  CHECK_TEXT(d.is_ok(), d.message().c_str());
  // The hand is in (nearly) every frame of the reference video: 21 landmarks in the image.
  CHECK_TRUE(state.find("\"present\":true", at) != std::string::npos);
  const std::vector<double> l = landmarks_of(state, at);
  LONGS_EQUAL(42, l.size());
  double lo_x = 1, hi_x = 0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    CHECK_TRUE(l[i] > -0.05 && l[i] < 1.05);
    if (i % 2 == 0) lo_x = std::min(lo_x, l[i]), hi_x = std::max(hi_x, l[i]);
  }
  CHECK_TRUE(hi_x - lo_x > 0.02);  // a hand, not one point
  LONGS_EQUAL(0, p->allocations_after_start());
}

TEST(WebCamera, AScriptedHandIsNamedAsSuch) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  auto p = std::make_unique<app::Pipeline>();
  CHECK_TRUE(p->build(c).is_ok());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  CHECK_TRUE(bridge.enable_scene().is_ok());
  const std::string state = bridge.state_json();
  CHECK_TRUE(state.find("\"cameras\":[{\"arm\":\"left\",\"source\":\"scripted\"},{\"arm\":"
                        "\"right\",\"source\":\"scripted\"}]") != std::string::npos);
}

#endif  // ACE_HAVE_WEB
