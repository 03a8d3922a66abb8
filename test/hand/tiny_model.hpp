#pragma once
// A tiny TFLite model written by hand, in the same shape as the MediaPipe models: an FLOAT16
// 1x1 filter behind a DEQUANTIZE, a CONV_2D with fused RELU6, and a LOGISTIC.
//
//   input [1,2,2,2] -> CONV_2D(filter [3,1,1,2], bias [3], RELU6) -> "conv" [1,2,2,3]
//                   -> LOGISTIC -> "prob" [1,2,2,3]            outputs: conv, prob
//
// Every field is a knob so tests can build one specific defect at a time.

#include <cstdint>
#include <vector>

namespace ace::hand::test {

struct TinyModel {
  std::uint32_t version = 3;
  std::vector<std::int32_t> input_shape = {1, 2, 2, 2};
  std::vector<std::int32_t> filter_shape = {3, 1, 1, 2};
  // fp16 bit patterns: 1, -2 | 0.5, 0.25 | -1, 3
  std::vector<std::uint16_t> filter_fp16 = {0x3C00, 0xC000, 0x3800, 0x3400, 0xBC00, 0x4200};
  std::vector<float> bias = {0.5f, -1.0f, 2.0f};
  std::vector<std::int32_t> conv_inputs = {0, 2, 3};
  std::uint32_t conv_opcode_index = 1;
  std::uint32_t filter_buffer = 1;
  std::int32_t conv_stride = 1;
  std::uint8_t conv_activation = 3;  // RELU6
  std::vector<std::int32_t> model_outputs = {4, 5};
  bool two_subgraphs = false;
  bool logistic_before_conv = false;  // reads "conv" before it is written
};

std::vector<std::uint8_t> build_tiny_model(const TinyModel& spec);

}  // namespace ace::hand::test
