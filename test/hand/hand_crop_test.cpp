// The landmark models on a real hand: a frame of the reference video, cropped by hand.
//
// Expected positions were read off the crop by eye (224x224 pixels): the wrist at about
// (140, 185) and the middle fingertip at about (100, 30). MediaPipe's screen landmarks are in
// pixels of the model input, in the order wrist=0, index MCP=5, middle MCP=9, middle tip=12.

#include <cmath>
#include <string>
#include <vector>

#include "pipeline/hand/interpreter.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using ace::Status;
using ace::hand::Interpreter;
using ace::hand::InvokeStatus;
using ace::hand::test::hand_crop_224;
using ace::hand::test::model_path;
using ace::hand::test::skip_because;

namespace {

double world_distance_mm(std::span<const float> world, int a, int b) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double d =
        world[static_cast<std::size_t>(3 * a + k)] - world[static_cast<std::size_t>(3 * b + k)];
    sum += d * d;
  }
  return 1000.0 * std::sqrt(sum);
}

}  // namespace

TEST_GROUP(HandCrop){};

TEST(HandCrop, LandmarksOnARealHandArePlausible) {
  if (!ace::hand::test::inference_available("LandmarksOnARealHandArePlausible")) return;
  std::vector<std::uint8_t> rgb;
  std::string why;
  if (!hand_crop_224(rgb, why)) {
    skip_because("LandmarksOnARealHandArePlausible", why);
    return;
  }
  for (const char* file : {"hand_landmark_full.tflite", "hand_landmark_lite.tflite"}) {
    const std::string path = model_path(file);
    if (path.empty()) {
      skip_because("LandmarksOnARealHandArePlausible", std::string(file) + " absent");
      continue;
    }
    Interpreter it;
    const Status s = it.load(path);
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    const auto in = it.input();
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = rgb[i] / 255.0f;
    CHECK(it.invoke() == InvokeStatus::kOk);
    const auto screen = it.output(0);
    const auto world = it.output(3);
    for (const float v : screen) CHECK(std::isfinite(v));
    for (const float v : world) CHECK(std::isfinite(v));
    CHECK_TEXT(it.output(1)[0] > 0.9f, file);  // hand presence, already a sigmoid
    DOUBLES_EQUAL(140.0, screen[0], 30.0);     // wrist x
    DOUBLES_EQUAL(185.0, screen[1], 30.0);     // wrist y
    DOUBLES_EQUAL(100.0, screen[36], 30.0);    // middle fingertip x
    DOUBLES_EQUAL(30.0, screen[37], 30.0);     // middle fingertip y
    // An adult hand: wrist to the index and middle knuckles is roughly 7-11 cm.
    DOUBLES_EQUAL(90.0, world_distance_mm(world, 0, 5), 25.0);
    DOUBLES_EQUAL(90.0, world_distance_mm(world, 0, 9), 25.0);

    // Uniform grey holds no hand.
    for (float& v : it.input()) v = 0.5f;
    CHECK(it.invoke() == InvokeStatus::kOk);
    CHECK_TEXT(it.output(1)[0] < 0.1f, file);
  }
}
