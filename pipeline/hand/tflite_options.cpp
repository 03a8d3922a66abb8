#include "pipeline/hand/tflite_options.hpp"

namespace ace::hand::tflite {
namespace {

namespace f = field;

OptionsType expected_options(BuiltinOp code) {
  switch (code) {
    case BuiltinOp::kConv2d:
      return OptionsType::kConv2d;
    case BuiltinOp::kDepthwiseConv2d:
      return OptionsType::kDepthwiseConv2d;
    case BuiltinOp::kAveragePool2d:
    case BuiltinOp::kMaxPool2d:
      return OptionsType::kPool2d;
    case BuiltinOp::kFullyConnected:
      return OptionsType::kFullyConnected;
    case BuiltinOp::kConcatenation:
      return OptionsType::kConcatenation;
    case BuiltinOp::kAdd:
      return OptionsType::kAdd;
    case BuiltinOp::kMul:
      return OptionsType::kMul;
    case BuiltinOp::kResizeBilinear:
      return OptionsType::kResizeBilinear;
    case BuiltinOp::kReshape:
      return OptionsType::kReshape;
    case BuiltinOp::kPad:
      return OptionsType::kPad;
    case BuiltinOp::kMean:
      return OptionsType::kReducer;
    default:
      return OptionsType::kNone;
  }
}

class OptionReader {
 public:
  OptionReader(fb::Reader& reader, const fb::Table& table, const std::string& where)
      : reader_(reader), table_(table), where_(where) {}

  int positive(int index, int fallback, const char* name) {
    const std::int32_t v = reader_.i32(table_, index, fallback, name);
    if (!reader_.failed() && (v < 1 || v > 4096)) {
      reader_.fail(where_ + ": " + name + " is " + std::to_string(v) + ", expected 1..4096");
    }
    return v;
  }
  Padding padding(int index) {
    const std::uint8_t v = reader_.u8(table_, index, 0, "padding");
    if (!reader_.failed() && v > 1) {
      reader_.fail(where_ + ": unknown padding " + std::to_string(v));
    }
    return static_cast<Padding>(v);
  }
  Activation activation(int index) {
    const std::uint8_t v = reader_.u8(table_, index, 0, "fused activation");
    if (!reader_.failed() && v > static_cast<std::uint8_t>(Activation::kSignBit)) {
      reader_.fail(where_ + ": unknown fused activation " + std::to_string(v));
    }
    return static_cast<Activation>(v);
  }
  bool flag(int index, const char* name) { return reader_.u8(table_, index, 0, name) != 0; }
  int integer(int index, const char* name) { return reader_.i32(table_, index, 0, name); }

 private:
  fb::Reader& reader_;
  const fb::Table& table_;
  const std::string& where_;
};

}  // namespace

void read_options(fb::Reader& reader, const fb::Table& op_table, Operator& op,
                  const std::string& where) {
  const OptionsType expected = expected_options(op.code);
  const auto type =
      static_cast<OptionsType>(reader.u8(op_table, f::op::kOptionsType, 0, where.c_str()));
  if (reader.failed()) return;
  if (type != OptionsType::kNone && type != expected) {
    reader.fail(where + ": builtin options of type " + std::to_string(static_cast<int>(type)) +
                ", expected " + std::to_string(static_cast<int>(expected)));
    return;
  }
  // An absent options table means every field takes its schema default; strides and filter
  // sizes then default to 0, which the checks below reject.
  const fb::Table t = reader.table(op_table, f::op::kOptions, where.c_str());
  if (reader.failed()) return;
  OptionReader r(reader, t, where);
  Options& o = op.options;
  switch (op.code) {
    case BuiltinOp::kConv2d:
      o.padding = r.padding(f::conv::kPadding);
      o.stride_w = r.positive(f::conv::kStrideW, 0, "stride_w");
      o.stride_h = r.positive(f::conv::kStrideH, 0, "stride_h");
      o.activation = r.activation(f::conv::kActivation);
      o.dilation_w = r.positive(f::conv::kDilationW, 1, "dilation_w");
      o.dilation_h = r.positive(f::conv::kDilationH, 1, "dilation_h");
      break;
    case BuiltinOp::kDepthwiseConv2d:
      o.padding = r.padding(f::depthwise::kPadding);
      o.stride_w = r.positive(f::depthwise::kStrideW, 0, "stride_w");
      o.stride_h = r.positive(f::depthwise::kStrideH, 0, "stride_h");
      o.depth_multiplier = r.positive(f::depthwise::kDepthMultiplier, 1, "depth_multiplier");
      o.activation = r.activation(f::depthwise::kActivation);
      o.dilation_w = r.positive(f::depthwise::kDilationW, 1, "dilation_w");
      o.dilation_h = r.positive(f::depthwise::kDilationH, 1, "dilation_h");
      break;
    case BuiltinOp::kAveragePool2d:
    case BuiltinOp::kMaxPool2d:
      o.padding = r.padding(f::pool::kPadding);
      o.stride_w = r.positive(f::pool::kStrideW, 0, "stride_w");
      o.stride_h = r.positive(f::pool::kStrideH, 0, "stride_h");
      o.filter_w = r.positive(f::pool::kFilterW, 0, "filter_width");
      o.filter_h = r.positive(f::pool::kFilterH, 0, "filter_height");
      o.activation = r.activation(f::pool::kActivation);
      break;
    case BuiltinOp::kFullyConnected:
      o.activation = r.activation(f::fully_connected::kActivation);
      if (reader.u8(t, f::fully_connected::kWeightsFormat, 0, "weights_format") != 0 &&
          !reader.failed()) {
        reader.fail(where + ": shuffled fully-connected weights are not supported");
      }
      o.keep_num_dims = r.flag(f::fully_connected::kKeepNumDims, "keep_num_dims");
      break;
    case BuiltinOp::kAdd:
    case BuiltinOp::kMul:
      o.activation = r.activation(f::add::kActivation);
      break;
    case BuiltinOp::kConcatenation:
      o.axis = r.integer(f::concatenation::kAxis, "axis");
      o.activation = r.activation(f::concatenation::kActivation);
      break;
    case BuiltinOp::kMean:
      o.keep_dims = r.flag(f::reducer::kKeepDims, "keep_dims");
      break;
    case BuiltinOp::kResizeBilinear:
      o.align_corners = r.flag(f::resize_bilinear::kAlignCorners, "align_corners");
      o.half_pixel_centers = r.flag(f::resize_bilinear::kHalfPixelCenters, "half_pixel_centers");
      break;
    default:
      break;
  }
}

}  // namespace ace::hand::tflite
