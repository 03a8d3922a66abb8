#include "pipeline/hand/op_check.hpp"

#include <algorithm>
#include <limits>

namespace ace::hand {
namespace {

using tflite::Activation;
using tflite::BuiltinOp;
using tflite::Model;
using tflite::Operator;
using tflite::Tensor;
using tflite::TensorType;

class Checker {
 public:
  Checker(const Model& model, const Operator& op, std::size_t index)
      : model_(model),
        op_(op),
        where_("operator " + std::to_string(index) + " (" + tflite::op_name(op.code) + ")") {}

  Status fail(const std::string& what) const { return Status::error(where_ + ": " + what); }

  bool arity(std::size_t min_inputs, std::size_t max_inputs, std::size_t outputs) const {
    return op_.inputs.size() >= min_inputs && op_.inputs.size() <= max_inputs &&
           op_.outputs.size() == outputs;
  }
  // nullptr for an omitted optional input.
  const Tensor* in(std::size_t i) const {
    return op_.inputs[i] < 0 ? nullptr : &model_.tensor(op_.inputs[i]);
  }
  const Tensor& out() const { return model_.tensor(op_.outputs[0]); }

  static bool is_activation(const Tensor* t) {
    return t != nullptr && !t->constant && t->type == TensorType::kFloat32;
  }
  static bool is_float_constant(const Tensor* t) {
    return t != nullptr && t->constant && !t->f32.empty();
  }
  static bool is_int_constant(const Tensor* t) {
    return t != nullptr && t->constant && t->type == TensorType::kInt32;
  }

 private:
  const Model& model_;
  const Operator& op_;
  std::string where_;
};

std::string shape_text(const Tensor& t) {
  std::string s = "[";
  for (std::size_t i = 0; i < t.shape.size(); ++i) {
    s += (i ? "," : "") + std::to_string(t.shape[i]);
  }
  return s + "]";
}

bool activation_ok(Activation a) {
  float lo = 0, hi = 0;
  return activation_range(a, lo, hi);
}

Status check_window_op(const Checker& c, const Model& model, const Operator& op) {
  const bool conv = op.code == BuiltinOp::kConv2d;
  const bool depthwise = op.code == BuiltinOp::kDepthwiseConv2d;
  const bool pool = !conv && !depthwise;
  if (pool ? !c.arity(1, 1, 1) : !c.arity(2, 3, 1)) return c.fail("wrong number of tensors");
  const Tensor* input = c.in(0);
  if (!Checker::is_activation(input) || input->rank() != 4) {
    return c.fail("input must be a float32 NHWC activation");
  }
  const Tensor& output = c.out();
  if (output.type != TensorType::kFloat32 || output.rank() != 4 || output.constant) {
    return c.fail("output must be a float32 NHWC tensor");
  }
  if (!activation_ok(op.options.activation)) return c.fail("unsupported fused activation");
  const int channels = input->dim(3);
  int out_channels = channels;
  if (!pool) {
    const Tensor* filter = c.in(1);
    if (!Checker::is_float_constant(filter) || filter->rank() != 4) {
      return c.fail("filter must be a constant 4-D float tensor");
    }
    if (conv && filter->dim(3) != channels) {
      return c.fail("filter " + shape_text(*filter) + " does not match input " +
                    shape_text(*input));
    }
    if (depthwise &&
        (filter->dim(0) != 1 || filter->dim(3) != channels * op.options.depth_multiplier)) {
      return c.fail("depthwise filter " + shape_text(*filter) + " does not match input " +
                    shape_text(*input) + " with depth multiplier " +
                    std::to_string(op.options.depth_multiplier));
    }
    out_channels = conv ? filter->dim(0) : filter->dim(3);
    const Tensor* bias = op.inputs.size() > 2 ? c.in(2) : nullptr;
    if (bias != nullptr && (!Checker::is_float_constant(bias) ||
                            bias->elements() != static_cast<std::size_t>(out_channels))) {
      return c.fail("bias must be a constant float vector of " + std::to_string(out_channels));
    }
  }
  Window2d w = operator_window(model, op);
  if (!tf_window(op.options.padding, input->dim(1), input->dim(2), w)) {
    return c.fail("window does not fit the input " + shape_text(*input));
  }
  if (output.dim(0) != input->dim(0) || output.dim(1) != w.out_h || output.dim(2) != w.out_w ||
      output.dim(3) != out_channels) {
    return c.fail("output " + shape_text(output) + " does not match input " + shape_text(*input) +
                  " (expected [" + std::to_string(input->dim(0)) + "," + std::to_string(w.out_h) +
                  "," + std::to_string(w.out_w) + "," + std::to_string(out_channels) + "])");
  }
  return Status::ok();
}

bool same_shape(const Tensor& a, const Tensor& b) {
  return a.shape == b.shape;
}

Status check_elementwise(const Checker& c, const Operator& op) {
  const bool binary = op.code == BuiltinOp::kAdd || op.code == BuiltinOp::kPrelu;
  if (!c.arity(binary ? 2 : 1, binary ? 2 : 1, 1)) return c.fail("wrong number of tensors");
  const Tensor* a = c.in(0);
  const Tensor& out = c.out();
  if (!Checker::is_activation(a) || out.type != TensorType::kFloat32 || !same_shape(*a, out)) {
    return c.fail("input and output must be float32 tensors of the same shape");
  }
  if (op.code == BuiltinOp::kAdd) {
    const Tensor* b = c.in(1);
    if (!Checker::is_activation(b) || !same_shape(*a, *b)) {
      return c.fail("both inputs must be float32 activations of the same shape");
    }
    if (!activation_ok(op.options.activation)) return c.fail("unsupported fused activation");
  }
  if (op.code == BuiltinOp::kPrelu) {
    const Tensor* slope = c.in(1);
    if (a->rank() != 4 || !Checker::is_float_constant(slope) ||
        slope->elements() != static_cast<std::size_t>(a->dim(3)) ||
        (slope->rank() > 0 && slope->dim(slope->rank() - 1) != a->dim(3))) {
      return c.fail("slope must be a constant per-channel vector of an NHWC input");
    }
  }
  return Status::ok();
}

Status check_mean(const Checker& c, const Operator& op) {
  if (!c.arity(2, 2, 1)) return c.fail("wrong number of tensors");
  const Tensor* in = c.in(0);
  const Tensor* axes = c.in(1);
  if (!Checker::is_activation(in) || in->rank() != 4) return c.fail("input must be NHWC float32");
  if (!Checker::is_int_constant(axes) || axes->i32.size() != 2 ||
      !((axes->i32[0] == 1 && axes->i32[1] == 2) || (axes->i32[0] == 2 && axes->i32[1] == 1))) {
    return c.fail("only the mean over height and width (axes 1, 2) is supported");
  }
  const Tensor& out = c.out();
  const bool flat = out.rank() == 2 && out.dim(0) == in->dim(0) && out.dim(1) == in->dim(3);
  const bool kept = out.rank() == 4 && out.dim(0) == in->dim(0) && out.dim(1) == 1 &&
                    out.dim(2) == 1 && out.dim(3) == in->dim(3);
  if (out.type != TensorType::kFloat32 || !(op.options.keep_dims ? kept : flat)) {
    return c.fail("output " + shape_text(out) + " does not match input " + shape_text(*in));
  }
  return Status::ok();
}

Status check_fully_connected(const Checker& c, const Operator& op) {
  if (!c.arity(2, 3, 1)) return c.fail("wrong number of tensors");
  const Tensor* in = c.in(0);
  const Tensor* filter = c.in(1);
  const Tensor* bias = op.inputs.size() > 2 ? c.in(2) : nullptr;
  const Tensor& out = c.out();
  if (!Checker::is_activation(in) || in->rank() < 1) return c.fail("input must be float32");
  if (!Checker::is_float_constant(filter) || filter->rank() != 2) {
    return c.fail("weights must be a constant [out, in] float matrix");
  }
  const std::size_t in_size = static_cast<std::size_t>(filter->dim(1));
  if (in->elements() % in_size != 0) {
    return c.fail("input " + shape_text(*in) + " is not a whole number of rows of " +
                  std::to_string(in_size));
  }
  const std::size_t batch = in->elements() / in_size;
  if (out.type != TensorType::kFloat32 || out.rank() != 2 ||
      static_cast<std::size_t>(out.dim(0)) != batch || out.dim(1) != filter->dim(0) ||
      op.options.keep_num_dims) {
    return c.fail("output " + shape_text(out) + " must be [" + std::to_string(batch) + "," +
                  std::to_string(filter->dim(0)) + "]");
  }
  if (bias != nullptr && (!Checker::is_float_constant(bias) ||
                          bias->elements() != static_cast<std::size_t>(filter->dim(0)))) {
    return c.fail("bias must be a constant float vector of " + std::to_string(filter->dim(0)));
  }
  if (!activation_ok(op.options.activation)) return c.fail("unsupported fused activation");
  return Status::ok();
}

Status check_pad(const Checker& c) {
  if (!c.arity(2, 2, 1)) return c.fail("wrong number of tensors");
  const Tensor* in = c.in(0);
  const Tensor* pads = c.in(1);
  const Tensor& out = c.out();
  if (!Checker::is_activation(in) || out.type != TensorType::kFloat32 || out.rank() != in->rank()) {
    return c.fail("input and output must be float32 tensors of the same rank");
  }
  if (!Checker::is_int_constant(pads) ||
      pads->i32.size() != 2 * static_cast<std::size_t>(in->rank())) {
    return c.fail("paddings must be a constant int32 [rank, 2] tensor");
  }
  for (int d = 0; d < in->rank(); ++d) {
    const std::int64_t before = pads->i32[2 * static_cast<std::size_t>(d)];
    const std::int64_t after = pads->i32[2 * static_cast<std::size_t>(d) + 1];
    if (before < 0 || after < 0 || in->dim(d) + before + after != out.dim(d)) {
      return c.fail("paddings do not take " + shape_text(*in) + " to " + shape_text(out));
    }
  }
  return Status::ok();
}

Status check_resize(const Checker& c, const Operator& op) {
  if (!c.arity(2, 2, 1)) return c.fail("wrong number of tensors");
  const Tensor* in = c.in(0);
  const Tensor* size = c.in(1);
  const Tensor& out = c.out();
  if (!Checker::is_activation(in) || in->rank() != 4 || out.rank() != 4 ||
      out.type != TensorType::kFloat32) {
    return c.fail("input and output must be float32 NHWC tensors");
  }
  if (!Checker::is_int_constant(size) || size->i32.size() != 2 || size->i32[0] != out.dim(1) ||
      size->i32[1] != out.dim(2) || out.dim(0) != in->dim(0) || out.dim(3) != in->dim(3)) {
    return c.fail("size must be a constant matching output " + shape_text(out));
  }
  if (op.options.align_corners && op.options.half_pixel_centers) {
    return c.fail("align_corners and half_pixel_centers are mutually exclusive");
  }
  return Status::ok();
}

Status check_reshape(const Checker& c) {
  if (!c.arity(1, 2, 1)) return c.fail("wrong number of tensors");
  const Tensor* in = c.in(0);
  const Tensor& out = c.out();
  if (!Checker::is_activation(in) || out.type != TensorType::kFloat32 ||
      in->elements() != out.elements()) {
    return c.fail("output " + shape_text(out) + " must hold as many float32 values as input " +
                  shape_text(*in));
  }
  return Status::ok();
}

Status check_concatenation(const Checker& c, const Operator& op) {
  if (op.inputs.empty() || op.outputs.size() != 1) return c.fail("wrong number of tensors");
  const Tensor& out = c.out();
  const int rank = out.rank();
  const int axis = op.options.axis < 0 ? op.options.axis + rank : op.options.axis;
  if (rank == 0 || axis < 0 || axis >= rank || op.options.activation != Activation::kNone) {
    return c.fail("bad axis or fused activation");
  }
  std::int64_t total = 0;
  for (std::size_t i = 0; i < op.inputs.size(); ++i) {
    const Tensor* in = c.in(i);
    if (!Checker::is_activation(in) || in->rank() != rank) {
      return c.fail("inputs must be float32 activations of the output's rank");
    }
    for (int d = 0; d < rank; ++d) {
      if (d != axis && in->dim(d) != out.dim(d)) {
        return c.fail("input " + shape_text(*in) + " does not fit output " + shape_text(out));
      }
    }
    total += in->dim(axis);
  }
  if (total != out.dim(axis)) return c.fail("inputs do not add up to " + shape_text(out));
  return Status::ok();
}

}  // namespace

bool tf_window(tflite::Padding padding, int in_h, int in_w, Window2d& w) {
  // 64-bit: hostile files can pair a huge kernel with a large dilation.
  const std::int64_t eff_h = std::int64_t{w.kernel_h - 1} * w.dilation_h + 1;
  const std::int64_t eff_w = std::int64_t{w.kernel_w - 1} * w.dilation_w + 1;
  if (w.kernel_h < 1 || w.kernel_w < 1 || w.stride_h < 1 || w.stride_w < 1 || w.dilation_h < 1 ||
      w.dilation_w < 1 || eff_h > in_h + std::int64_t{1 << 20} ||
      eff_w > in_w + std::int64_t{1 << 20}) {
    return false;
  }
  if (padding == tflite::Padding::kSame) {
    w.out_h = (in_h + w.stride_h - 1) / w.stride_h;
    w.out_w = (in_w + w.stride_w - 1) / w.stride_w;
    const std::int64_t total_h =
        std::max<std::int64_t>(std::int64_t{w.out_h - 1} * w.stride_h + eff_h - in_h, 0);
    const std::int64_t total_w =
        std::max<std::int64_t>(std::int64_t{w.out_w - 1} * w.stride_w + eff_w - in_w, 0);
    w.pad_top = static_cast<int>(total_h / 2);
    w.pad_bottom = static_cast<int>(total_h - w.pad_top);
    w.pad_left = static_cast<int>(total_w / 2);
    w.pad_right = static_cast<int>(total_w - w.pad_left);
  } else {
    if (in_h < eff_h || in_w < eff_w) return false;
    w.out_h = static_cast<int>((in_h - eff_h) / w.stride_h + 1);
    w.out_w = static_cast<int>((in_w - eff_w) / w.stride_w + 1);
    w.pad_top = w.pad_bottom = w.pad_left = w.pad_right = 0;
  }
  return w.out_h > 0 && w.out_w > 0;
}

Window2d operator_window(const Model& model, const Operator& op) {
  Window2d w;
  w.stride_h = op.options.stride_h;
  w.stride_w = op.options.stride_w;
  if (op.code == BuiltinOp::kConv2d || op.code == BuiltinOp::kDepthwiseConv2d) {
    const Tensor& filter = model.tensor(op.inputs[1]);
    w.kernel_h = filter.dim(1);
    w.kernel_w = filter.dim(2);
    w.dilation_h = op.options.dilation_h;
    w.dilation_w = op.options.dilation_w;
  } else {
    w.kernel_h = op.options.filter_h;
    w.kernel_w = op.options.filter_w;
  }
  return w;
}

bool activation_range(Activation activation, float& lo, float& hi) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  switch (activation) {
    case Activation::kNone:
      lo = -inf, hi = inf;
      return true;
    case Activation::kRelu:
      lo = 0.0f, hi = inf;
      return true;
    case Activation::kReluN1To1:
      lo = -1.0f, hi = 1.0f;
      return true;
    case Activation::kRelu6:
      lo = 0.0f, hi = 6.0f;
      return true;
    default:
      return false;
  }
}

bool supported_operator(BuiltinOp code) {
  switch (code) {
    case BuiltinOp::kConv2d:
    case BuiltinOp::kDepthwiseConv2d:
    case BuiltinOp::kMaxPool2d:
    case BuiltinOp::kAdd:
    case BuiltinOp::kLogistic:
    case BuiltinOp::kPrelu:
    case BuiltinOp::kMean:
    case BuiltinOp::kFullyConnected:
    case BuiltinOp::kPad:
    case BuiltinOp::kResizeBilinear:
    case BuiltinOp::kReshape:
    case BuiltinOp::kConcatenation:
      return true;
    default:
      return false;
  }
}

Status check_operator(const Model& model, std::size_t index) {
  const Operator& op = model.operators()[index];
  const Checker c(model, op, index);
  switch (op.code) {
    case BuiltinOp::kConv2d:
    case BuiltinOp::kDepthwiseConv2d:
    case BuiltinOp::kMaxPool2d:
      return check_window_op(c, model, op);
    case BuiltinOp::kAdd:
    case BuiltinOp::kLogistic:
    case BuiltinOp::kPrelu:
      return check_elementwise(c, op);
    case BuiltinOp::kMean:
      return check_mean(c, op);
    case BuiltinOp::kFullyConnected:
      return check_fully_connected(c, op);
    case BuiltinOp::kPad:
      return check_pad(c);
    case BuiltinOp::kResizeBilinear:
      return check_resize(c, op);
    case BuiltinOp::kReshape:
      return check_reshape(c);
    case BuiltinOp::kConcatenation:
      return check_concatenation(c, op);
    default:
      break;
  }
  if (static_cast<std::int32_t>(op.code) == 32) {
    return c.fail("custom operator '" + op.custom_code + "' is not supported");
  }
  return c.fail("builtin operator code " + std::to_string(static_cast<std::int32_t>(op.code)) +
                " is not supported");
}

Status check_model(const Model& model) {
  for (const int i : model.inputs()) {
    if (model.tensor(i).type != TensorType::kFloat32) {
      return Status::error("model input '" + model.tensor(i).name + "' is not float32");
    }
  }
  for (std::size_t i = 0; i < model.operators().size(); ++i) {
    if (Status s = check_operator(model, i); !s) return s;
  }
  return Status::ok();
}

}  // namespace ace::hand
