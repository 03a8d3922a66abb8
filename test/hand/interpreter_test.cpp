// XNNPACK inference on the tiny model, checked against a hand calculation, and the
// allocation-free invoke().

#include <cmath>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/interpreter.hpp"
#include "test/hand/op_zoo_model.hpp"
#include "test/hand/reference_interpreter.hpp"
#include "test/hand/test_data.hpp"
#include "test/hand/tiny_model.hpp"

#include <CppUTest/TestHarness.h>

using ace::Status;
using ace::hand::Interpreter;
using ace::hand::InvokeStatus;
using ace::hand::test::build_tiny_model;
using ace::hand::test::ReferenceInterpreter;
using ace::hand::test::TinyModel;
using ace::hand::tflite::Model;

namespace {

// Input pixels (c0, c1), row-major over the 2x2 image.
const std::vector<float> kInput = {1.0f, 2.0f, -1.0f, 0.5f, 3.0f, -3.0f, 0.25f, 4.0f};

// By hand: conv[c] = clamp(w[c].x + b[c], 0, 6) with w = (1,-2), (0.5,0.25), (-1,3) and
// b = 0.5, -1, 2. Pixel (1,2): -2.5 -> 0, 0 -> 0, 7 -> 6; (-1,0.5): -1.5, -1.375, 4.5;
// (3,-3): 9.5 -> 6, -0.25 -> 0, -10 -> 0; (0.25,4): -7.25 -> 0, 0.125, 13.75 -> 6.
const std::vector<float> kConv = {0, 0, 6, 0, 0, 4.5f, 6, 0, 0, 0, 0.125f, 6};

Model tiny() {
  Model m;
  const Status s = m.parse(build_tiny_model(TinyModel{}));
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  return m;
}

}  // namespace

TEST_GROUP(Interpreter){};

TEST(Interpreter, TinyModelMatchesTheHandCalculation) {
  if (!ace::hand::test::inference_available("TinyModelMatchesTheHandCalculation")) return;
  Interpreter it;
  const Status s = it.load(tiny());
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  CHECK_EQUAL(1u, it.input_count());
  CHECK_EQUAL(2u, it.output_count());
  CHECK_EQUAL(8u, it.input().size());
  std::copy(kInput.begin(), kInput.end(), it.input().begin());
  CHECK(it.invoke() == InvokeStatus::kOk);
  const auto conv = it.output(0);
  const auto prob = it.output(1);
  CHECK_EQUAL(12u, conv.size());
  for (std::size_t i = 0; i < kConv.size(); ++i) {
    DOUBLES_EQUAL(kConv[i], conv[i], 1e-6);
    DOUBLES_EQUAL(1.0 / (1.0 + std::exp(-kConv[i])), prob[i], 1e-5);
  }
  CHECK_EQUAL(1, it.find_output("prob"));
  CHECK_EQUAL(-1, it.find_output("nothing"));
}

TEST(Interpreter, ReferenceInterpreterMatchesTheHandCalculation) {
  const Model m = tiny();
  ReferenceInterpreter ref(m);
  ref.input(0) = kInput;
  std::string error;
  CHECK_TEXT(ref.run(error), error.c_str());
  for (std::size_t i = 0; i < kConv.size(); ++i) {
    DOUBLES_EQUAL(kConv[i], ref.output(0)[i], 1e-6);
    DOUBLES_EQUAL(1.0 / (1.0 + std::exp(-kConv[i])), ref.output(1)[i], 1e-6);
  }
}

TEST(Interpreter, InvokeAllocatesNothing) {
  if (!ace::hand::test::inference_available("InvokeAllocatesNothing")) return;
  Interpreter it;
  CHECK(it.load(tiny()).is_ok());
  std::copy(kInput.begin(), kInput.end(), it.input().begin());
  CHECK(it.invoke() == InvokeStatus::kOk);  // first run outside the scope: nothing lazy left
  int failures = 0;
  ace::alloc::Scope scope;
  for (int i = 0; i < 10; ++i) failures += it.invoke() == InvokeStatus::kOk ? 0 : 1;
  const std::uint64_t allocations = scope.allocations();
  CHECK_EQUAL(0, failures);
  CHECK_EQUAL(0u, allocations);
}

TEST(Interpreter, UnloadedInterpreterRefusesToRun) {
  Interpreter it;
  CHECK(it.invoke() == InvokeStatus::kNotLoaded);
  CHECK(it.input().empty());
  CHECK_EQUAL(0u, it.output_count());
}

TEST(Interpreter, RejectsAModelItCannotRun) {
  TinyModel stride2;
  stride2.conv_stride = 2;
  Model m;
  CHECK(m.parse(build_tiny_model(stride2)).is_ok());
  Interpreter it;
  const Status s = it.load(std::move(m));
  CHECK(!s);
  STRCMP_CONTAINS("operator 0 (CONV_2D)", s.message().c_str());
  CHECK(!it.loaded());
}

TEST(Interpreter, OpZooModelAgreesWithTheReferenceInterpreter) {
  if (!ace::hand::test::inference_available("OpZooModelAgreesWithTheReferenceInterpreter")) return;
  Model m;
  const Status parsed = m.parse(ace::hand::test::build_op_zoo_model());
  CHECK_TEXT(parsed.is_ok(), parsed.message().c_str());
  CHECK_EQUAL(14u, m.operators().size());  // one per operator in the diagram
  Interpreter it;
  const Status s = it.load(std::move(m));
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  const auto in = it.input();
  for (std::size_t i = 0; i < in.size(); ++i) {
    in[i] = static_cast<float>(static_cast<int>(i * 7 % 11) - 5) / 4.0f;  // negatives for PRELU
  }
  CHECK(it.invoke() == InvokeStatus::kOk);
  ReferenceInterpreter ref(it.model());
  ref.input(0).assign(in.begin(), in.end());
  std::string error;
  CHECK_TEXT(ref.run(error), error.c_str());
  CHECK_EQUAL(5u, it.output(0).size());
  CHECK_EQUAL(60u, it.output(1).size());
  for (std::size_t o = 0; o < 2; ++o) {
    for (std::size_t i = 0; i < it.output(o).size(); ++i) {
      DOUBLES_EQUAL(ref.output(o)[i], it.output(o)[i], 1e-5 * (1.0 + std::fabs(ref.output(o)[i])));
    }
  }
}
