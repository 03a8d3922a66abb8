// The landmark model's precision option (HandTrackerOptions::precision, `ace hand --precision`):
// names parse and bad ones are refused with a clear message; int8 stays within the bound
// docs/hand-tracking.md claims against the real MediaPipe landmarks (not against its own
// output); a precision this machine cannot run fails configure with a message, never a crash.

#include <cmath>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/landmark_accuracy.hpp"
#include "pipeline/hand/precision.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/hand/run_hand.hpp"
#include "test/hand/test_data.hpp"
#include "test/hand/tiny_model.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;
using ace::hand::test::skip_because;

namespace {

// The reference frames compared: the first second of the video, detection and tracking both.
constexpr int kAccuracyFrames = 30;

std::string models() {
  const char* dir = std::getenv("ACE_MODEL_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "build/models";
}

bool models_and_backend(const char* test) {
  if (!ace::hand::test::inference_available(test)) return false;
  if (ace::hand::test::model_path("hand_landmark_full.tflite").empty()) {
    skip_because(test, "models absent: run scripts/fetch-models");
    return false;
  }
  return true;
}

}  // namespace

TEST_GROUP(HandPrecision){};

TEST(HandPrecision, NamesParseAndOthersAreRefused) {
  CHECK(parse_precision("fp32") == Precision::kFp32);
  CHECK(parse_precision("fp16") == Precision::kFp16);
  CHECK(parse_precision("int8") == Precision::kInt8);
  for (const char* bad : {"", "FP32", "int4", "fp32 ", "float"}) {
    CHECK_FALSE_TEXT(parse_precision(bad).has_value(), bad);
  }
  STRCMP_EQUAL("int8", precision_name(Precision::kInt8));
  CHECK(HandTrackerOptions{}.precision == Precision::kFp32);  // the default is unchanged
}

// The tiny model (test/hand/tiny_model.hpp: a 1x1 CONV_2D with RELU6, then LOGISTIC) in int8
// against the hand calculation of interpreter_test.cpp. With input range [-3, 4] (scale 7/255),
// output range [0, 6] (scale 6/255) and per-channel weight scales max|w|/127, one output may be
// off by at most sum|w| * s_in/2 + sum|x| * s_w/2 + s_out/2: 4 * 0.0137 + 7 * 0.0118 + 0.0118
// = 0.15 for the worst channel. The model's inputs and outputs stay fp32.
TEST(HandPrecision, Int8TinyModelWithinItsQuantizationBound) {
  if (!ace::hand::test::inference_available("Int8TinyModelWithinItsQuantizationBound")) return;
  const std::vector<float> input = {1.0f, 2.0f, -1.0f, 0.5f, 3.0f, -3.0f, 0.25f, 4.0f};
  const std::vector<float> by_hand = {0, 0, 6, 0, 0, 4.5f, 6, 0, 0, 0, 0.125f, 6};
  const TensorRange ranges[] = {{"input", -3.0f, 4.0f}, {"conv", 0.0f, 6.0f}};
  tflite::Model model;
  CHECK(model.parse(ace::hand::test::build_tiny_model({})).is_ok());
  InterpreterOptions options;
  options.precision = Precision::kInt8;
  options.int8_ranges = ranges;
  Interpreter it;
  const ace::Status s = it.load(std::move(model), options);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  std::copy(input.begin(), input.end(), it.input().begin());
  CHECK(it.invoke() == InvokeStatus::kOk);
  double largest = 0;
  for (std::size_t i = 0; i < by_hand.size(); ++i) {
    DOUBLES_EQUAL(by_hand[i], it.output(0)[i], 0.15);
    DOUBLES_EQUAL(1.0 / (1.0 + std::exp(-it.output(0)[i])), it.output(1)[i], 1e-5);
    largest = std::max(largest, std::fabs(static_cast<double>(it.output(0)[i]) - by_hand[i]));
  }
  // 4.5 and 0.125 are not multiples of 6/255: an exact answer would mean fp32 ran.
  CHECK(largest > 1e-4);
}

TEST(HandPrecision, AceHandRefusesABadPrecisionBeforeOpeningAnything) {
  const ace::hand::test::HandRun run =
      ace::hand::test::run_hand({"--source", "/dev/video63", "--precision", "fp8"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("ace hand: --precision: fp32, fp16 or int8"), run.output.c_str());
  CHECK_FALSE_TEXT(run.has("/dev/video63"), run.output.c_str());
  const ace::hand::test::HandRun help = ace::hand::test::run_hand({"--help"});
  CHECK_TRUE_TEXT(help.has("--precision <fp32|fp16|int8>"), help.output.c_str());
}

// fp16 with Debian's XNNPACK on x86 is refused by the runtime; where it runs (an ARM board
// with fp16 arithmetic) configure succeeds. Either way: a Status, a message naming fp16, and a
// tracker that then refuses frames instead of crashing.
TEST(HandPrecision, AnUnsupportedPrecisionFailsConfigureWithAMessage) {
  if (!models_and_backend("AnUnsupportedPrecisionFailsConfigureWithAMessage")) return;
  HandTrackerOptions options;
  options.precision = Precision::kFp16;
  HandTracker tracker;
  const ace::Status s = tracker.configure(models(), ModelVariant::kFull, HandSide::kRight, options);
  if (s.is_ok()) return;
  STRCMP_CONTAINS("hand tracker:", s.message().c_str());
  STRCMP_CONTAINS("fp16 inference is not supported", s.message().c_str());
  std::vector<std::uint8_t> pixels(64 * 48 * 3, 0);
  HandResult result;
  CHECK_FALSE(tracker.process(RgbImageView{pixels.data(), 64, 48, 64 * 3}, 0, result));
  CHECK_FALSE(result.hand_present);
}

TEST(HandPrecision, Int8RefusesCustomModels) {
  if (!models_and_backend("Int8RefusesCustomModels")) return;
  HandTrackerOptions options;
  options.precision = Precision::kInt8;
  options.verify_model_digests = false;
  HandTracker tracker;
  const ace::Status s = tracker.configure(models(), ModelVariant::kFull, HandSide::kRight, options);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("int8 runs only the verified stock models", s.message().c_str());
}

// The bound docs/hand-tracking.md gives for int8 (the accuracy goals: 2 px, 5 mm);
// measured on these frames 1.2 px and 3.7 mm, fp32 0.42 px and 0.49 mm. No allocation per frame.
TEST(HandPrecision, Int8StaysWithinItsBoundOnReferenceFrames) {
  const char* test = "Int8StaysWithinItsBoundOnReferenceFrames";
  if (!models_and_backend(test)) return;
  std::string why;
  const std::string video_path = ace::hand::test::reference_video(why);
  if (video_path.empty()) {
    skip_because(test, why);
    return;
  }
  std::vector<ReferenceFrame> reference;
  const ace::Status rs =
      load_reference_landmarks("test/fixtures/hand/human_hand_video_full.csv", reference);
  CHECK_TEXT(rs.is_ok(), rs.message().c_str());
  HandTrackerOptions options;
  options.precision = Precision::kInt8;
  HandTracker tracker;
  const ace::Status s = tracker.configure(models(), ModelVariant::kFull, HandSide::kRight, options);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  LandmarkAccuracy acc;
  HandResult result;
  for (int f = 0; f < kAccuracyFrames; ++f) {
    CHECK(video.next());
    const ace::alloc::Scope scope;  // the int8 graph allocates nothing per frame either
    CHECK(tracker.process(video.frame(), reference[static_cast<std::size_t>(f)].frame, result));
    LONGS_EQUAL(0, scope.allocations());
    acc.add(result, reference[static_cast<std::size_t>(f)], video.frame().width,
            video.frame().height);
  }
  const std::string summary = std::to_string(acc.mean_px()) + " px, " +
                              std::to_string(acc.mean_world_mm()) + " mm, presence " +
                              std::to_string(acc.presence_agreement());
  UT_PRINT(summary.c_str());
  LONGS_EQUAL(kAccuracyFrames, acc.compared);
  CHECK_TEXT(acc.mean_px() <= 2.0, summary.c_str());
  CHECK_TEXT(acc.mean_world_mm() <= 5.0, summary.c_str());
}
