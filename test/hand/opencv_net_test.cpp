// The OpenCV dnn backend against the reference interpreter (op-zoo model: every operator type)
// and against the XNNPACK backend on the four MediaPipe models: two independent builds of the
// same graphs agreeing is what makes either trustworthy.

#include <cmath>
#include <string>
#include <vector>

#include "pipeline/hand/interpreter.hpp"
#include "pipeline/hand/opencv_net.hpp"
#include "test/hand/op_zoo_model.hpp"
#include "test/hand/reference_interpreter.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;
using ace::Status;
using ace::hand::test::skip_because;

namespace {

void fill(std::span<float> in) {
  std::uint32_t state = 88172645u;
  for (std::size_t i = 0; i < in.size(); ++i) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    in[i] = 0.5f + 0.4f * std::sin(static_cast<float>(i % 977) * 0.013f) +
            0.1f * static_cast<float>(state % 1000) / 1000.0f - 0.05f;
  }
}

double worst_ratio(std::span<const float> got, std::span<const float> want, double rel) {
  double worst = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (!std::isfinite(got[i])) return 1e30;
    worst = std::max(worst, std::fabs(got[i] - want[i]) / (rel * (1.0 + std::fabs(want[i]))));
  }
  return worst;
}

// OpenCV creates lasting per-process state (its thread pool, per-layer-type caches) the first
// time a network of that kind runs; doing it before the tests keeps CppUTest's leak check
// about this code.
const bool kWarmedUp = [] {
  for (const char* file : {"hand_landmark_lite.tflite", "palm_detection_lite.tflite"}) {
    const std::string path = ace::hand::test::model_path(file);
    tflite::Model m;
    if (path.empty() || !m.load(path)) continue;
    OpencvNet net;
    if (!net.build(m)) continue;
    fill(net.input());
    (void)net.run();
  }
  return true;
}();

bool available(const char* test) {
  (void)kWarmedUp;
  if (OpencvNet::available()) return true;
  skip_because(test, "this build has no OpenCV dnn");
  return false;
}

}  // namespace

TEST_GROUP(OpencvNet){};

TEST(OpencvNet, OpZooModelAgreesWithTheReferenceInterpreter) {
  if (!available("OpZooModelAgreesWithTheReferenceInterpreter")) return;
  tflite::Model m;
  CHECK(m.parse(ace::hand::test::build_op_zoo_model()).is_ok());
  OpencvNet net;
  Status s = net.build(m);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  const auto in = net.input();
  for (std::size_t i = 0; i < in.size(); ++i) {
    in[i] = static_cast<float>(static_cast<int>(i * 7 % 11) - 5) / 4.0f;
  }
  s = net.run();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  ace::hand::test::ReferenceInterpreter ref(m);
  ref.input(0).assign(in.begin(), in.end());
  std::string error;
  CHECK_TEXT(ref.run(error), error.c_str());
  for (std::size_t o = 0; o < 2; ++o) {
    CHECK_EQUAL(ref.output(o).size(), net.output(o).size());
    const double w = worst_ratio(net.output(o), ref.output(o), 1e-5);
    CHECK_TEXT(w <= 1.0, ("output " + std::to_string(o) + ": " + std::to_string(w)).c_str());
  }
}

TEST(OpencvNet, AgreesWithXnnpackOnTheMediapipeModels) {
  if (!available("AgreesWithXnnpackOnTheMediapipeModels")) return;
  if (!ace::hand::test::inference_available("AgreesWithXnnpackOnTheMediapipeModels")) return;
  std::vector<std::uint8_t> crop;
  std::string why;
  const bool have_crop = ace::hand::test::hand_crop_224(crop, why);
  for (const char* file : {"hand_landmark_full.tflite", "hand_landmark_lite.tflite",
                           "palm_detection_full.tflite", "palm_detection_lite.tflite"}) {
    const std::string path = ace::hand::test::model_path(file);
    if (path.empty()) {
      skip_because("AgreesWithXnnpackOnTheMediapipeModels",
                   std::string(file) + " absent; run scripts/fetch-models");
      continue;
    }
    Interpreter xnn;
    CHECK(xnn.load(path).is_ok());
    OpencvNet net;
    const Status s = net.build(xnn.model());
    CHECK_TEXT(s.is_ok(), (std::string(file) + ": " + s.message()).c_str());
    // The real hand crop for the landmark models (when the video is there), else a pattern.
    if (have_crop && xnn.input().size() == crop.size()) {
      for (std::size_t i = 0; i < crop.size(); ++i) xnn.input()[i] = crop[i] / 255.0f;
    } else {
      fill(xnn.input());
    }
    std::copy(xnn.input().begin(), xnn.input().end(), net.input().begin());
    CHECK(xnn.invoke() == InvokeStatus::kOk);
    const Status r = net.run();
    CHECK_TEXT(r.is_ok(), r.message().c_str());
    for (std::size_t o = 0; o < xnn.output_count(); ++o) {
      CHECK_EQUAL(xnn.output(o).size(), net.output(o).size());
      const double w = worst_ratio(net.output(o), xnn.output(o), 2e-4);
      double largest = 0;
      for (std::size_t i = 0; i < xnn.output(o).size(); ++i) {
        largest =
            std::max(largest, static_cast<double>(std::fabs(net.output(o)[i] - xnn.output(o)[i])));
      }
      UT_PRINT((std::string(file) + " output " + std::to_string(o) + " largest difference " +
                std::to_string(largest))
                   .c_str());
      CHECK_TEXT(w <= 1.0, (std::string(file) + " output " + std::to_string(o) + ": " +
                            std::to_string(w) + " tolerances")
                               .c_str());
    }
  }
}

TEST(OpencvNet, UnbuiltNetRefusesToRun) {
  OpencvNet net;
  CHECK_FALSE(net.run().is_ok());
  CHECK(net.input().empty());
  CHECK(net.output(0).empty());
}
