// The four MediaPipe Hands models (fetched by scripts/fetch-models): contents as documented,
// XNNPACK against the reference interpreter, allocation-free invoke and a real hand crop.

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/interpreter.hpp"
#include "test/common/sanitizer.hpp"
#include "test/hand/reference_interpreter.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

// The reference interpreter is slow under sanitizers. There, one real model exercises the code
// paths; numerical agreement of every model is the release build's job (and the op-zoo test
// covers every operator type in all builds).
constexpr bool kSanitizerBuild = ace::test_support::sanitized_build();

using ace::Status;
using ace::hand::Interpreter;
using ace::hand::InvokeStatus;
using ace::hand::test::model_path;
using ace::hand::test::ReferenceInterpreter;
using ace::hand::test::skip_because;
using ace::hand::tflite::BuiltinOp;
using ace::hand::tflite::Model;

namespace {

struct Expected {
  const char* file;
  std::size_t dequantize;
  std::map<BuiltinOp, int> ops;
  int input_size;
  std::vector<std::vector<std::int32_t>> output_shapes;
};

// Operator counts from an independent dump of the flatbuffers, as listed in docs/hand-tracking.md.
// Built per call: a function-local static would count as a leak in the first test using it.
std::vector<Expected> expected_models() {
  using B = BuiltinOp;
  return {
      {"hand_landmark_lite.tflite",
       102,
       {{B::kConv2d, 31},
        {B::kDepthwiseConv2d, 16},
        {B::kAdd, 10},
        {B::kMaxPool2d, 1},
        {B::kMean, 1},
        {B::kFullyConnected, 4},
        {B::kLogistic, 2}},
       224,
       {{1, 63}, {1, 1}, {1, 1}, {1, 63}}},
      {"hand_landmark_full.tflite",
       102,
       {{B::kConv2d, 31},
        {B::kDepthwiseConv2d, 16},
        {B::kAdd, 9},
        {B::kMean, 1},
        {B::kFullyConnected, 4},
        {B::kLogistic, 2}},
       224,
       {{1, 63}, {1, 1}, {1, 1}, {1, 63}}},
      {"palm_detection_lite.tflite",
       113,
       {{B::kConv2d, 30},
        {B::kPrelu, 26},
        {B::kDepthwiseConv2d, 23},
        {B::kAdd, 25},
        {B::kMaxPool2d, 4},
        {B::kPad, 3},
        {B::kResizeBilinear, 2},
        {B::kReshape, 4},
        {B::kConcatenation, 2}},
       192,
       {{1, 2016, 18}, {1, 2016, 1}}},
      {"palm_detection_full.tflite",
       133,
       {{B::kConv2d, 35},
        {B::kPrelu, 31},
        {B::kDepthwiseConv2d, 28},
        {B::kAdd, 30},
        {B::kMaxPool2d, 4},
        {B::kPad, 3},
        {B::kResizeBilinear, 2},
        {B::kReshape, 4},
        {B::kConcatenation, 2}},
       192,
       {{1, 2016, 18}, {1, 2016, 1}}},
  };
}

// Deterministic input in [0, 1] with image-like smooth structure plus noise.
void fill_input(std::span<float> in, int size) {
  std::uint32_t state = 2463534242u;
  for (std::size_t i = 0; i < in.size(); ++i) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    const std::size_t pixel = i / 3;
    const double x = static_cast<double>(pixel % static_cast<std::size_t>(size)) / size;
    const double y = static_cast<double>(pixel / static_cast<std::size_t>(size)) / size;
    const double smooth =
        0.5 + 0.3 * std::sin(6.0 * x + 2.0 * static_cast<double>(i % 3)) * std::cos(4.0 * y);
    in[i] = static_cast<float>(smooth + 0.2 * ((state % 1000) / 1000.0 - 0.5));
  }
}

}  // namespace

TEST_GROUP(MediapipeModels){};

TEST(MediapipeModels, ContentsMatchTheDocumentedCounts) {
  for (const Expected& e : expected_models()) {
    const std::string path = model_path(e.file);
    if (path.empty()) {
      skip_because("ContentsMatchTheDocumentedCounts",
                   std::string(e.file) + " absent; run scripts/fetch-models");
      continue;
    }
    Model m;
    const Status s = m.load(path);
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    CHECK_EQUAL(e.dequantize, m.folded_dequantize_ops());
    std::map<BuiltinOp, int> counts;
    for (const auto& op : m.operators()) ++counts[op.code];
    CHECK_TEXT(counts == e.ops, e.file);
    const std::vector<std::int32_t> input = {1, e.input_size, e.input_size, 3};
    CHECK(m.tensor(m.inputs()[0]).shape == input);
    CHECK_EQUAL(e.output_shapes.size(), m.outputs().size());
    for (std::size_t i = 0; i < m.outputs().size(); ++i) {
      CHECK(m.tensor(m.outputs()[i]).shape == e.output_shapes[i]);
    }
    STRCMP_EQUAL("Identity", m.tensor(m.outputs()[0]).name.c_str());
  }
}

TEST(MediapipeModels, XnnpackAgreesWithTheReferenceInterpreter) {
  if (!ace::hand::test::inference_available("XnnpackAgreesWithTheReferenceInterpreter")) return;
  for (const Expected& e : expected_models()) {
    if (kSanitizerBuild && std::string(e.file) != "hand_landmark_lite.tflite") {
      skip_because("XnnpackAgreesWithTheReferenceInterpreter",
                   std::string(e.file) + " in a sanitizer build (landmark lite only)");
      continue;
    }
    const std::string path = model_path(e.file);
    if (path.empty()) {
      skip_because("XnnpackAgreesWithTheReferenceInterpreter",
                   std::string(e.file) + " absent; run scripts/fetch-models");
      continue;
    }
    Interpreter it;
    const Status s = it.load(path);
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    fill_input(it.input(), e.input_size);
    CHECK(it.invoke() == InvokeStatus::kOk);

    ReferenceInterpreter ref(it.model());
    ref.input(0).assign(it.input().begin(), it.input().end());
    std::string error;
    CHECK_TEXT(ref.run(error), error.c_str());
    for (std::size_t o = 0; o < it.output_count(); ++o) {
      const auto got = it.output(o);
      const std::vector<float>& want = ref.output(o);
      CHECK_EQUAL(want.size(), got.size());
      double worst = 0;
      for (std::size_t i = 0; i < want.size(); ++i) {
        CHECK(std::isfinite(got[i]));
        // fp32 kernels against double accumulation over ~60 layers.
        const double tolerance = 1e-4 * (1.0 + std::fabs(want[i]));
        worst = std::max(worst, std::fabs(got[i] - want[i]) / tolerance);
      }
      CHECK_TEXT(worst <= 1.0, (std::string(e.file) + " output " + std::to_string(o) +
                                " differs by " + std::to_string(worst) + " tolerances")
                                   .c_str());
    }
  }
}

TEST(MediapipeModels, InvokeAllocatesNothing) {
  if (!ace::hand::test::inference_available("InvokeAllocatesNothing")) return;
  for (const char* file : {"hand_landmark_full.tflite", "palm_detection_full.tflite"}) {
    const std::string path = model_path(file);
    if (path.empty()) {
      skip_because("InvokeAllocatesNothing", std::string(file) + " absent");
      continue;
    }
    Interpreter it;
    CHECK(it.load(path).is_ok());
    fill_input(it.input(), it.input_tensor().dim(1));
    CHECK(it.invoke() == InvokeStatus::kOk);
    int failures = 0;
    ace::alloc::Scope scope;
    for (int i = 0; i < 3; ++i) failures += it.invoke() == InvokeStatus::kOk ? 0 : 1;
    const std::uint64_t allocations = scope.allocations();
    CHECK_EQUAL(0, failures);
    CHECK_EQUAL(0u, allocations);
  }
}

TEST(MediapipeModels, TwoThreadsGiveTheSameOutputsWithoutAllocating) {
  if (!ace::hand::test::inference_available("TwoThreadsGiveTheSameOutputsWithoutAllocating"))
    return;
#ifdef ACE_TEST_UNDER_TSAN
  // pthreadpool's workers synchronise inside uninstrumented XNNPACK code, invisible to TSan.
  skip_because("TwoThreadsGiveTheSameOutputsWithoutAllocating", "not meaningful under TSan");
#else
  const std::string path = model_path("hand_landmark_lite.tflite");
  if (path.empty()) {
    skip_because("TwoThreadsGiveTheSameOutputsWithoutAllocating", "landmark lite absent");
    return;
  }
  Interpreter one, two;
  CHECK(one.load(path).is_ok());
  CHECK(two.load(path, {.threads = 2}).is_ok());
  fill_input(one.input(), 224);
  fill_input(two.input(), 224);
  CHECK(one.invoke() == InvokeStatus::kOk);
  CHECK(two.invoke() == InvokeStatus::kOk);
  int failures = 0;
  ace::alloc::ProcessScope scope;  // the pool's worker threads count too
  for (int i = 0; i < 3; ++i) failures += two.invoke() == InvokeStatus::kOk ? 0 : 1;
  const std::uint64_t allocations = scope.allocations();
  CHECK_EQUAL(0, failures);
  CHECK_EQUAL(0u, allocations);
  for (std::size_t o = 0; o < one.output_count(); ++o) {
    for (std::size_t i = 0; i < one.output(o).size(); ++i) {
      DOUBLES_EQUAL(one.output(o)[i], two.output(o)[i], 1e-5 * (1.0 + std::fabs(one.output(o)[i])));
    }
  }
#endif
}
