#include "test/hand/tiny_model.hpp"

#include <cstring>

#include "test/hand/fb_writer.hpp"

namespace ace::hand::test {
namespace {

FbTable tensor(std::vector<std::int32_t> shape, std::uint8_t type, std::uint32_t buffer,
               const char* name) {
  return {
      {0, fb_ints(std::move(shape))}, {1, fb_u8(type)}, {2, fb_u32(buffer)}, {3, fb_string(name)}};
}

FbTable opcode(std::uint8_t code) {
  return {{0, fb_u8(code)}, {2, fb_i32(1)}, {3, fb_i32(code)}};
}

std::vector<std::uint8_t> raw(const void* data, std::size_t bytes) {
  std::vector<std::uint8_t> out(bytes);
  std::memcpy(out.data(), data, bytes);
  return out;
}

}  // namespace

std::vector<std::uint8_t> build_tiny_model(const TinyModel& s) {
  constexpr std::uint8_t kF32 = 0, kF16 = 1;
  std::vector<FbTable> tensors = {
      tensor(s.input_shape, kF32, 0, "input"),
      tensor(s.filter_shape, kF16, s.filter_buffer, "filter_fp16"),
      tensor(s.filter_shape, kF32, 0, "filter"),
      tensor({3}, kF32, 2, "bias"),
      tensor({1, 2, 2, 3}, kF32, 0, "conv"),
      tensor({1, 2, 2, 3}, kF32, 0, "prob"),
  };
  FbTable dequantize = {{0, fb_u32(0)}, {1, fb_ints({1})}, {2, fb_ints({2})}};
  FbTable conv_options = {{0, fb_u8(1)},
                          {1, fb_i32(s.conv_stride)},
                          {2, fb_i32(s.conv_stride)},
                          {3, fb_u8(s.conv_activation)}};
  FbTable conv = {{0, fb_u32(s.conv_opcode_index)},
                  {1, fb_ints(s.conv_inputs)},
                  {2, fb_ints({4})},
                  {3, fb_u8(1)},  // BuiltinOptions_Conv2DOptions
                  {4, fb_table(conv_options)}};
  FbTable logistic = {{0, fb_u32(2)}, {1, fb_ints({4})}, {2, fb_ints({5})}};
  std::vector<FbTable> ops = {dequantize, conv, logistic};
  if (s.logistic_before_conv) ops = {dequantize, logistic, conv};
  FbTable subgraph = {{0, fb_tables(tensors)},
                      {1, fb_ints({0})},
                      {2, fb_ints(s.model_outputs)},
                      {3, fb_tables(ops)},
                      {4, fb_string("main")}};
  std::vector<FbTable> subgraphs = {subgraph};
  if (s.two_subgraphs) subgraphs.push_back(subgraph);
  std::vector<FbTable> buffers = {
      {},
      {{0, fb_bytes(raw(s.filter_fp16.data(), 2 * s.filter_fp16.size()))}},
      {{0, fb_bytes(raw(s.bias.data(), 4 * s.bias.size()))}},
  };
  const FbTable model = {{0, fb_u32(s.version)},
                         {1, fb_tables({opcode(6), opcode(3), opcode(14)})},
                         {2, fb_tables(subgraphs)},
                         {3, fb_string("tiny test model")},
                         {4, fb_tables(buffers)}};
  return fb_finish(model, "TFL3");
}

}  // namespace ace::hand::test
