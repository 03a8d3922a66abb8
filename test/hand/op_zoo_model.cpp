#include "test/hand/op_zoo_model.hpp"

#include <cstring>
#include <string>

#include "test/hand/fb_writer.hpp"

namespace ace::hand::test {
namespace {

constexpr std::uint8_t kF32 = 0, kI32 = 2;

// Builtin operator codes and BuiltinOptions ids of schema.fbs.
enum Code : std::uint8_t {
  kAdd = 0,
  kConcat = 2,
  kConv = 3,
  kDepthwise = 4,
  kFc = 9,
  kLogistic = 14,
  kMaxPool = 17,
  kReshape = 22,
  kResize = 23,
  kPad = 34,
  kMean = 40,
  kPrelu = 54,
};

class ZooBuilder {
 public:
  int activation(std::vector<std::int32_t> shape, const char* name) {
    return add_tensor(std::move(shape), kF32, {}, name);
  }
  int floats(std::vector<std::int32_t> shape, const char* name) {
    std::size_t n = 1;
    for (const std::int32_t d : shape) n *= static_cast<std::size_t>(d);
    std::vector<float> values(n);
    for (float& v : values) v = next_weight();
    std::vector<std::uint8_t> bytes(4 * n);
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return add_tensor(std::move(shape), kF32, std::move(bytes), name);
  }
  int ints(std::vector<std::int32_t> values, const char* name) {
    std::vector<std::uint8_t> bytes(4 * values.size());
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return add_tensor({static_cast<std::int32_t>(values.size())}, kI32, std::move(bytes), name);
  }
  // A [rows, 2] int32 constant (PAD's paddings).
  int int_matrix(std::vector<std::int32_t> values, const char* name) {
    const int t = ints(values, name);
    tensors_[static_cast<std::size_t>(t)][0].second =
        fb_ints({static_cast<std::int32_t>(values.size() / 2), 2});
    return t;
  }

  void op(Code code, std::vector<std::int32_t> inputs, std::vector<std::int32_t> outputs,
          std::uint8_t options_type = 0, FbTable options = {}) {
    std::uint32_t index = 0;
    while (index < codes_.size() && codes_[index] != code) ++index;
    if (index == codes_.size()) codes_.push_back(code);
    FbTable t = {
        {0, fb_u32(index)}, {1, fb_ints(std::move(inputs))}, {2, fb_ints(std::move(outputs))}};
    if (options_type != 0) {
      t.emplace_back(3, fb_u8(options_type));
      t.emplace_back(4, fb_table(std::move(options)));
    }
    ops_.push_back(std::move(t));
  }

  std::vector<std::uint8_t> finish(int input, std::vector<std::int32_t> outputs) {
    std::vector<FbTable> codes;
    for (const std::uint8_t c : codes_) codes.push_back({{0, fb_u8(c)}, {3, fb_i32(c)}});
    const FbTable subgraph = {{0, fb_tables(tensors_)},
                              {1, fb_ints({input})},
                              {2, fb_ints(std::move(outputs))},
                              {3, fb_tables(ops_)}};
    const FbTable model = {{0, fb_u32(3)},
                           {1, fb_tables(codes)},
                           {2, fb_tables({subgraph})},
                           {4, fb_tables(buffers_)}};
    return fb_finish(model, "TFL3");
  }

 private:
  int add_tensor(std::vector<std::int32_t> shape, std::uint8_t type, std::vector<std::uint8_t> data,
                 const char* name) {
    std::uint32_t buffer = 0;
    if (!data.empty()) {
      buffer = static_cast<std::uint32_t>(buffers_.size());
      buffers_.push_back({{0, fb_bytes(std::move(data))}});
    }
    tensors_.push_back({{0, fb_ints(std::move(shape))},
                        {1, fb_u8(type)},
                        {2, fb_u32(buffer)},
                        {3, fb_string(name)}});
    return static_cast<int>(tensors_.size() - 1);
  }
  float next_weight() {
    state_ ^= state_ << 13, state_ ^= state_ >> 17, state_ ^= state_ << 5;
    return static_cast<float>(state_ % 2001) / 1000.0f - 1.0f;  // [-1, 1]
  }

  std::vector<FbTable> tensors_;
  std::vector<FbTable> ops_;
  std::vector<FbTable> buffers_ = {{}};
  std::vector<std::uint8_t> codes_;
  std::uint32_t state_ = 88172645u;
};

}  // namespace

std::vector<std::uint8_t> build_op_zoo_model() {
  ZooBuilder b;
  const int input = b.activation({1, 4, 4, 2}, "input");
  const int pads = b.int_matrix({0, 0, 0, 0, 0, 0, 0, 2}, "paddings");
  const int padded = b.activation({1, 4, 4, 4}, "padded");
  b.op(kPad, {input, pads}, {padded}, 22, {});
  const int slope = b.floats({1, 1, 4}, "slope");
  const int prelu = b.activation({1, 4, 4, 4}, "prelu");
  b.op(kPrelu, {padded, slope}, {prelu});
  const int dw_filter = b.floats({1, 3, 3, 4}, "dw_filter");
  const int dw_bias = b.floats({4}, "dw_bias");
  const int dw = b.activation({1, 4, 4, 4}, "depthwise");
  b.op(kDepthwise, {prelu, dw_filter, dw_bias}, {dw}, 2,
       {{0, fb_u8(0)}, {1, fb_i32(1)}, {2, fb_i32(1)}, {3, fb_i32(1)}});
  const int sum = b.activation({1, 4, 4, 4}, "sum");
  b.op(kAdd, {dw, prelu}, {sum}, 11, {{0, fb_u8(1)}});  // RELU
  const int pooled = b.activation({1, 2, 2, 4}, "pooled");
  b.op(kMaxPool, {sum}, {pooled}, 5,
       {{0, fb_u8(1)}, {1, fb_i32(2)}, {2, fb_i32(2)}, {3, fb_i32(2)}, {4, fb_i32(2)}});
  const int size = b.ints({4, 4}, "size");
  const int resized = b.activation({1, 4, 4, 4}, "resized");
  b.op(kResize, {pooled, size}, {resized}, 15, {{3, fb_u8(1)}});  // half_pixel_centers
  const int conv_filter = b.floats({3, 3, 3, 4}, "conv_filter");
  const int conv_bias = b.floats({3}, "conv_bias");
  const int conv = b.activation({1, 2, 2, 3}, "conv");
  b.op(kConv, {resized, conv_filter, conv_bias}, {conv}, 1,
       {{0, fb_u8(0)}, {1, fb_i32(2)}, {2, fb_i32(2)}});
  const int axes = b.ints({1, 2}, "axes");
  const int mean = b.activation({1, 3}, "mean");
  b.op(kMean, {conv, axes}, {mean}, 27, {});
  const int fc_weights = b.floats({5, 3}, "fc_weights");
  const int fc_bias = b.floats({5}, "fc_bias");
  const int fc = b.activation({1, 5}, "fc");
  b.op(kFc, {mean, fc_weights, fc_bias}, {fc}, 8, {});
  const int prob = b.activation({1, 5}, "prob");
  b.op(kLogistic, {fc}, {prob});
  const int pointwise_filter = b.floats({3, 1, 1, 4}, "pointwise_filter");
  const int pointwise = b.activation({1, 4, 4, 3}, "pointwise");
  b.op(kConv, {resized, pointwise_filter, -1}, {pointwise}, 1,
       {{0, fb_u8(1)}, {1, fb_i32(1)}, {2, fb_i32(1)}, {3, fb_u8(3)}});  // RELU6
  const int shape = b.ints({1, -1, 3}, "shape");
  const int rows_a = b.activation({1, 4, 3}, "rows_a");
  b.op(kReshape, {conv, shape}, {rows_a}, 17, {});
  const int rows_b = b.activation({1, 16, 3}, "rows_b");
  b.op(kReshape, {pointwise, shape}, {rows_b}, 17, {});
  const int concat = b.activation({1, 20, 3}, "concat");
  b.op(kConcat, {rows_a, rows_b}, {concat}, 10, {{0, fb_i32(1)}});
  return b.finish(input, {prob, concat});
}

}  // namespace ace::hand::test
