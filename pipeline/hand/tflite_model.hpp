#pragma once
// A TFLite model read into plain structures: one subgraph's tensors and operators.
//
// Reading validates the whole file (offsets, sizes, tensor indices, operator order) and turns
// every constant float tensor into fp32 once: FLOAT16 weights are converted and DEQUANTIZE
// operators whose input is constant are folded away, so the operator list holds compute only.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/tflite_schema.hpp"

namespace ace::hand::tflite {

struct Tensor {
  std::string name;
  std::vector<std::int32_t> shape;  // every dimension >= 1; empty for a scalar
  TensorType type = TensorType::kFloat32;
  bool constant = false;
  std::vector<float> f32;         // constant float contents (from FLOAT32 or FLOAT16 data)
  std::vector<std::int32_t> i32;  // constant INT32 contents

  std::size_t elements() const;
  int dim(int i) const { return shape[static_cast<std::size_t>(i)]; }
  int rank() const { return static_cast<int>(shape.size()); }
};

struct Options {
  Padding padding = Padding::kSame;
  int stride_w = 1;
  int stride_h = 1;
  int dilation_w = 1;
  int dilation_h = 1;
  int depth_multiplier = 1;
  int filter_w = 1;
  int filter_h = 1;
  Activation activation = Activation::kNone;
  bool keep_dims = false;
  bool keep_num_dims = false;
  bool align_corners = false;
  bool half_pixel_centers = false;
  int axis = 0;
};

struct Operator {
  BuiltinOp code = BuiltinOp::kAdd;  // may hold a code this reader has no name for
  std::string custom_code;           // for CUSTOM operators, in messages
  std::vector<int> inputs;           // tensor indices; -1 marks an omitted optional input
  std::vector<int> outputs;
  Options options;
};

// Largest tensor accepted: protects later allocations from a hostile shape.
inline constexpr std::size_t kMaxTensorElements = std::size_t{1} << 26;
inline constexpr int kMaxRank = 6;
inline constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;

class Model {
 public:
  Status load(const std::string& path);
  Status parse(std::span<const std::uint8_t> bytes);

  const std::vector<Tensor>& tensors() const { return tensors_; }
  const Tensor& tensor(int index) const { return tensors_[static_cast<std::size_t>(index)]; }
  const std::vector<Operator>& operators() const { return operators_; }
  const std::vector<int>& inputs() const { return inputs_; }
  const std::vector<int>& outputs() const { return outputs_; }
  const std::string& description() const { return description_; }
  std::size_t folded_dequantize_ops() const { return folded_dequantize_ops_; }

 private:
  Status check_dataflow() const;
  void fold_constant_dequantize();
  void release_unused_constants();

  std::vector<Tensor> tensors_;
  std::vector<Operator> operators_;
  std::vector<int> inputs_;
  std::vector<int> outputs_;
  std::string description_;
  std::size_t folded_dequantize_ops_ = 0;
};

const char* op_name(BuiltinOp code);
const char* type_name(TensorType type);

}  // namespace ace::hand::tflite
