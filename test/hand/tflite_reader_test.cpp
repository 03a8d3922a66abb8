// The TFLite reader on the hand-written tiny model and on one defect at a time.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/hand/op_check.hpp"
#include "pipeline/hand/tflite_model.hpp"
#include "test/hand/tiny_model.hpp"

#include <CppUTest/TestHarness.h>

using ace::Status;
using ace::hand::test::build_tiny_model;
using ace::hand::test::TinyModel;
using ace::hand::tflite::Activation;
using ace::hand::tflite::BuiltinOp;
using ace::hand::tflite::Model;
using ace::hand::tflite::Padding;

namespace {

std::string parse_error(const std::vector<std::uint8_t>& bytes) {
  Model m;
  const Status s = m.parse(bytes);
  return s ? std::string() : s.message();
}

void check_rejected(const TinyModel& spec, const char* expected) {
  const std::string message = parse_error(build_tiny_model(spec));
  if (message.find(expected) == std::string::npos) {
    FAIL(("expected an error containing \"" + std::string(expected) + "\", got \"" + message + "\"")
             .c_str());
  }
}

}  // namespace

TEST_GROUP(TfliteReader){};

TEST(TfliteReader, ReadsTheTinyModel) {
  Model m;
  const Status s = m.parse(build_tiny_model(TinyModel{}));
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  STRCMP_EQUAL("tiny test model", m.description().c_str());
  CHECK_EQUAL(6u, m.tensors().size());
  CHECK_EQUAL(1u, m.inputs().size());
  CHECK_EQUAL(0, m.inputs()[0]);
  CHECK_EQUAL(2u, m.outputs().size());
  STRCMP_EQUAL("prob", m.tensor(m.outputs()[1]).name.c_str());
  // DEQUANTIZE folded: CONV_2D and LOGISTIC remain.
  CHECK_EQUAL(1u, m.folded_dequantize_ops());
  CHECK_EQUAL(2u, m.operators().size());
  CHECK(m.operators()[0].code == BuiltinOp::kConv2d);
  CHECK(m.operators()[1].code == BuiltinOp::kLogistic);
  const auto& conv = m.operators()[0];
  CHECK(conv.options.padding == Padding::kValid);
  CHECK(conv.options.activation == Activation::kRelu6);
  CHECK_EQUAL(1, conv.options.stride_w);
  CHECK_EQUAL(1, conv.options.dilation_h);
  // fp16 patterns 3C00 C000 3800 3400 BC00 4200 are 1, -2, 0.5, 0.25, -1, 3.
  const std::vector<float> filter = {1.0f, -2.0f, 0.5f, 0.25f, -1.0f, 3.0f};
  CHECK(m.tensor(2).constant);
  CHECK(filter == m.tensor(2).f32);
  const std::vector<float> bias = {0.5f, -1.0f, 2.0f};
  CHECK(bias == m.tensor(3).f32);
  CHECK_TEXT(ace::hand::check_model(m).is_ok(), ace::hand::check_model(m).message().c_str());
}

TEST(TfliteReader, RejectsEmptyAndForeignFiles) {
  STRCMP_CONTAINS("too short", parse_error({}).c_str());
  std::vector<std::uint8_t> bytes = build_tiny_model(TinyModel{});
  bytes[4] = 'X';
  STRCMP_CONTAINS("file identifier", parse_error(bytes).c_str());
}

TEST(TfliteReader, RejectsARootOffsetOutsideTheFile) {
  std::vector<std::uint8_t> bytes = build_tiny_model(TinyModel{});
  bytes[0] = 0xF0, bytes[1] = 0xFF, bytes[2] = 0xFF, bytes[3] = 0x7F;
  STRCMP_CONTAINS("outside", parse_error(bytes).c_str());
}

TEST(TfliteReader, RejectsAVtableOutsideTheFile) {
  std::vector<std::uint8_t> bytes = build_tiny_model(TinyModel{});
  std::uint32_t root = 0;
  for (int i = 3; i >= 0; --i) root = (root << 8) | bytes[static_cast<std::size_t>(i)];
  // The root table's soffset to its vtable: point it far before the file start.
  bytes[root] = 0x00, bytes[root + 1] = 0x00, bytes[root + 2] = 0x00, bytes[root + 3] = 0x70;
  STRCMP_CONTAINS("vtable", parse_error(bytes).c_str());
}

TEST(TfliteReader, RejectsEveryTruncation) {
  const std::vector<std::uint8_t> bytes = build_tiny_model(TinyModel{});
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + static_cast<long>(n));
    CHECK_TEXT(!parse_error(prefix).empty(), ("prefix of " + std::to_string(n)).c_str());
  }
}

TEST(TfliteReader, SurvivesRandomCorruption) {
  const std::vector<std::uint8_t> good = build_tiny_model(TinyModel{});
  std::uint32_t state = 12345;
  const auto next = [&state] {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return state;
  };
  for (int round = 0; round < 3000; ++round) {
    std::vector<std::uint8_t> bytes = good;
    const int flips = 1 + static_cast<int>(next() % 4);
    for (int f = 0; f < flips; ++f) {
      bytes[next() % bytes.size()] = static_cast<std::uint8_t>(next());
    }
    Model m;
    const Status s = m.parse(bytes);
    if (s) {
      (void)ace::hand::check_model(m);  // must not crash either
    } else {
      CHECK(!s.message().empty());
    }
  }
}

TEST(TfliteReader, RejectsBadSchemaVersionAndSubgraphCount) {
  TinyModel v2;
  v2.version = 2;
  check_rejected(v2, "schema version 2");
  TinyModel two;
  two.two_subgraphs = true;
  check_rejected(two, "2 subgraphs");
}

TEST(TfliteReader, RejectsOutOfRangeIndices) {
  TinyModel tensor;
  tensor.conv_inputs = {0, 9, 3};
  check_rejected(tensor, "tensor index 9 is out of range");
  TinyModel opcode;
  opcode.conv_opcode_index = 7;
  check_rejected(opcode, "opcode index 7 is out of range");
  TinyModel buffer;
  buffer.filter_buffer = 5;
  check_rejected(buffer, "buffer index 5 is out of range");
  TinyModel output;
  output.model_outputs = {4, -1};
  check_rejected(output, "tensor index -1 is out of range");
}

TEST(TfliteReader, RejectsBadShapesAndSizes) {
  TinyModel dynamic;
  dynamic.filter_shape = {3, 1, 1, -1};
  check_rejected(dynamic, "dimension 3 is -1");
  TinyModel huge;
  huge.input_shape = {1, 65536, 65536, 2};
  check_rejected(huge, "too large");
  TinyModel short_data;
  short_data.filter_fp16.pop_back();
  check_rejected(short_data, "buffer holds 10 bytes, shape needs 12");
}

TEST(TfliteReader, RejectsBadOperatorOptions) {
  TinyModel stride;
  stride.conv_stride = 0;
  check_rejected(stride, "stride_w is 0");
  TinyModel activation;
  activation.conv_activation = 9;
  check_rejected(activation, "unknown fused activation 9");
}

TEST(TfliteReader, RejectsReadingATensorBeforeItIsWritten) {
  TinyModel order;
  order.logistic_before_conv = true;
  check_rejected(order, "before anything writes it");
}

TEST(TfliteReader, ShapeCheckRejectsAnInconsistentOutput) {
  // Stride 2 on a 2x2 input gives a 1x1 output, but the model declares 2x2.
  TinyModel stride2;
  stride2.conv_stride = 2;
  Model m;
  CHECK(m.parse(build_tiny_model(stride2)).is_ok());
  const Status s = ace::hand::check_model(m);
  CHECK(!s);
  STRCMP_CONTAINS("expected [1,1,1,3]", s.message().c_str());
}

TEST(TfliteReader, LoadNamesAMissingFile) {
  Model m;
  const Status s = m.load("build/no-such-model.tflite");
  CHECK(!s);
  STRCMP_CONTAINS("cannot open model file 'build/no-such-model.tflite'", s.message().c_str());
}
