#include "pipeline/hand/xnn_graph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "pipeline/hand/op_check.hpp"

// The build decides (pipeline/hand/module.mk): a cross compiler may see the host's header.
#ifndef ACE_HAND_HAVE_XNNPACK
#define ACE_HAND_HAVE_XNNPACK 0
#endif
#if ACE_HAND_HAVE_XNNPACK
#include <xnnpack.h>
#endif

namespace ace::hand {

#if ACE_HAND_HAVE_XNNPACK
namespace {

using tflite::BuiltinOp;
using tflite::Operator;
using tflite::Tensor;

const char* status_text(xnn_status s) {
  switch (s) {
    case xnn_status_success:
      return "success";
    case xnn_status_uninitialized:
      return "uninitialized";
    case xnn_status_invalid_parameter:
      return "invalid parameter";
    case xnn_status_invalid_state:
      return "invalid state";
    case xnn_status_unsupported_parameter:
      return "unsupported parameter";
    case xnn_status_unsupported_hardware:
      return "unsupported hardware";
    case xnn_status_out_of_memory:
      return "out of memory";
  }
  return "unknown status";
}

// int8 weights, their per-channel scales and int32 biases: XNNPACK packs them when the runtime
// is created; they live as long as the graph all the same.
struct QuantStore {
  std::vector<std::vector<std::int8_t>> filters;
  std::vector<std::vector<std::int32_t>> biases;
  std::vector<std::vector<float>> scales;
};

std::vector<std::size_t> dims_of(const Tensor& t) {
  return std::vector<std::size_t>(t.shape.begin(), t.shape.end());
}

}  // namespace

struct XnnGraph::Impl {
  xnn_subgraph_t subgraph = nullptr;
  xnn_runtime_t runtime = nullptr;
  pthreadpool_t pool = nullptr;
  std::vector<std::vector<float>> zero_biases;  // for convolutions without a bias tensor
  QuantStore quant;

  ~Impl() {
    if (runtime != nullptr) xnn_delete_runtime(runtime);
    if (subgraph != nullptr) xnn_delete_subgraph(subgraph);
    if (pool != nullptr) pthreadpool_destroy(pool);
  }
};

namespace {

// Defines XNNPACK values for TFLite tensors and nodes for TFLite operators.
class Builder {
 public:
  Builder(const tflite::Model& model, xnn_subgraph_t subgraph,
          std::vector<std::vector<float>>& zero_biases, QuantStore& store,
          const GraphPrecision& precision)
      : model_(model),
        subgraph_(subgraph),
        zero_biases_(zero_biases),
        store_(store),
        ids_(model.tensors().size(), XNN_INVALID_VALUE_ID),
        q_ids_(model.tensors().size(), XNN_INVALID_VALUE_ID),
        ranges_(model.tensors().size()) {
    if (precision.precision == Precision::kInt8) {
      for (std::size_t t = 0; t < model.tensors().size(); ++t) {
        for (const TensorRange& r : precision.ranges) {
          if (model.tensor(static_cast<int>(t)).name == r.tensor) ranges_[t] = {true, r.lo, r.hi};
        }
      }
    }
    // MEAN keeps 4-D [N,1,1,C] in XNNPACK; TFLite's [N,C] has the same memory.
    for (const Operator& op : model.operators()) {
      if (op.code == BuiltinOp::kMean && !op.options.keep_dims) {
        mean_outputs_.push_back(op.outputs[0]);
      }
    }
  }

  Status define_external(const ExternalTensor& e, std::uint32_t external_id) {
    const std::uint32_t flags =
        e.is_input ? XNN_VALUE_FLAG_EXTERNAL_INPUT : XNN_VALUE_FLAG_EXTERNAL_OUTPUT;
    return define(e.tensor, nullptr, external_id, flags);
  }

  Status define_operator(std::size_t index) {
    const Operator& op = model_.operators()[index];
    const std::string where =
        "operator " + std::to_string(index) + " (" + tflite::op_name(op.code) + ")";
    if (quantizable(op)) return define_quantized(op, where);
    float lo = 0, hi = 0;
    (void)activation_range(op.options.activation, lo, hi);
    std::uint32_t in = 0, out = 0;
    if (Status s = activation(op.inputs[0], in); !s) return std::move(s).context(where);
    if (Status s = activation(op.outputs[0], out); !s) return std::move(s).context(where);
    xnn_status st = xnn_status_success;
    switch (op.code) {
      case BuiltinOp::kConv2d:
      case BuiltinOp::kDepthwiseConv2d: {
        const Tensor& input = model_.tensor(op.inputs[0]);
        const Tensor& filter = model_.tensor(op.inputs[1]);
        Window2d w = operator_window(model_, op);
        (void)tf_window(op.options.padding, input.dim(1), input.dim(2), w);
        const std::uint32_t filter_id = constant(op.inputs[1], dims_of(filter));
        const std::uint32_t bias_id =
            bias(op, static_cast<std::size_t>(op.code == BuiltinOp::kConv2d ? filter.dim(0)
                                                                            : filter.dim(3)));
        if (filter_id == XNN_INVALID_VALUE_ID || bias_id == XNN_INVALID_VALUE_ID) break;
        const auto u = [](int v) { return static_cast<std::uint32_t>(v); };
        if (op.code == BuiltinOp::kConv2d) {
          st = xnn_define_convolution_2d(
              subgraph_, u(w.pad_top), u(w.pad_right), u(w.pad_bottom), u(w.pad_left),
              u(w.kernel_h), u(w.kernel_w), u(w.stride_h), u(w.stride_w), u(w.dilation_h),
              u(w.dilation_w), 1, static_cast<std::size_t>(input.dim(3)),
              static_cast<std::size_t>(filter.dim(0)), lo, hi, in, filter_id, bias_id, out, 0);
        } else {
          st = xnn_define_depthwise_convolution_2d(
              subgraph_, u(w.pad_top), u(w.pad_right), u(w.pad_bottom), u(w.pad_left),
              u(w.kernel_h), u(w.kernel_w), u(w.stride_h), u(w.stride_w), u(w.dilation_h),
              u(w.dilation_w), u(op.options.depth_multiplier),
              static_cast<std::size_t>(input.dim(3)), lo, hi, in, filter_id, bias_id, out, 0);
        }
        break;
      }
      case BuiltinOp::kMaxPool2d: {
        const Tensor& input = model_.tensor(op.inputs[0]);
        Window2d w = operator_window(model_, op);
        (void)tf_window(op.options.padding, input.dim(1), input.dim(2), w);
        const auto u = [](int v) { return static_cast<std::uint32_t>(v); };
        st = xnn_define_max_pooling_2d(subgraph_, u(w.pad_top), u(w.pad_right), u(w.pad_bottom),
                                       u(w.pad_left), u(w.kernel_h), u(w.kernel_w), u(w.stride_h),
                                       u(w.stride_w), 1, 1, lo, hi, in, out, 0);
        break;
      }
      case BuiltinOp::kAdd: {
        std::uint32_t in2 = 0;
        if (Status s = activation(op.inputs[1], in2); !s) return std::move(s).context(where);
        st = xnn_define_add2(subgraph_, lo, hi, in, in2, out, 0);
        break;
      }
      case BuiltinOp::kLogistic:
        st = xnn_define_sigmoid(subgraph_, in, out, 0);
        break;
      case BuiltinOp::kPrelu: {
        const Tensor& slope = model_.tensor(op.inputs[1]);
        const std::uint32_t slope_id = constant(op.inputs[1], {slope.elements()});
        if (slope_id == XNN_INVALID_VALUE_ID) break;
        st = xnn_define_prelu(subgraph_, in, slope_id, out, 0);
        break;
      }
      case BuiltinOp::kMean:
        st = xnn_define_global_average_pooling_2d(subgraph_, lo, hi, in, out, 0);
        break;
      case BuiltinOp::kFullyConnected: {
        const Tensor& filter = model_.tensor(op.inputs[1]);
        const std::uint32_t filter_id = constant(op.inputs[1], dims_of(filter));
        const std::uint32_t bias_id = bias(op, static_cast<std::size_t>(filter.dim(0)));
        if (filter_id == XNN_INVALID_VALUE_ID || bias_id == XNN_INVALID_VALUE_ID) break;
        // The input may be a 4-D MEAN output; the flag flattens it to [batch, in].
        const std::uint32_t flags =
            xnn_dims(op.inputs[0]).size() != 2 ? XNN_FLAG_TENSORFLOW_RESHAPE_2D : 0;
        st = xnn_define_fully_connected(subgraph_, lo, hi, in, filter_id, bias_id, out, flags);
        break;
      }
      case BuiltinOp::kPad: {
        const Tensor& pads = model_.tensor(op.inputs[1]);
        std::size_t pre[XNN_MAX_TENSOR_DIMS] = {};
        std::size_t post[XNN_MAX_TENSOR_DIMS] = {};
        const std::size_t rank = pads.i32.size() / 2;
        if (rank > XNN_MAX_TENSOR_DIMS) return Status::error(where + ": rank too high");
        for (std::size_t d = 0; d < rank; ++d) {
          pre[d] = static_cast<std::size_t>(pads.i32[2 * d]);
          post[d] = static_cast<std::size_t>(pads.i32[2 * d + 1]);
        }
        st = xnn_define_static_constant_pad(subgraph_, pre, post, 0.0f, in, out, 0);
        break;
      }
      case BuiltinOp::kResizeBilinear: {
        const Tensor& output = model_.tensor(op.outputs[0]);
        std::uint32_t flags = XNN_FLAG_TENSORFLOW_LEGACY_MODE;
        if (op.options.half_pixel_centers) flags = 0;
        if (op.options.align_corners) flags = XNN_FLAG_ALIGN_CORNERS;
        st = xnn_define_static_resize_bilinear_2d(
            subgraph_, static_cast<std::size_t>(output.dim(1)),
            static_cast<std::size_t>(output.dim(2)), in, out, flags);
        break;
      }
      case BuiltinOp::kReshape: {
        const std::vector<std::size_t> shape = xnn_dims(op.outputs[0]);
        st = xnn_define_static_reshape(subgraph_, shape.size(), shape.data(), in, out, 0);
        break;
      }
      default:
        return Status::error(where + ": has no XNNPACK mapping in this build" +
                             (op.code == BuiltinOp::kConcatenation
                                  ? std::string(" (a CONCATENATION must feed model outputs only)")
                                  : std::string()));
    }
    if (!error_.empty()) return Status::error(where + ": " + error_);
    if (st != xnn_status_success) {
      return Status::error(where + ": XNNPACK rejected the node: " + status_text(st));
    }
    return Status::ok();
  }

 private:
  std::vector<std::size_t> xnn_dims(int t) const {
    const Tensor& tensor = model_.tensor(t);
    if (std::find(mean_outputs_.begin(), mean_outputs_.end(), t) != mean_outputs_.end()) {
      return {static_cast<std::size_t>(tensor.dim(0)), 1, 1,
              static_cast<std::size_t>(tensor.dim(1))};
    }
    return dims_of(tensor);
  }

  Status define(int t, const void* data, std::uint32_t external_id, std::uint32_t flags) {
    const std::vector<std::size_t> dims = xnn_dims(t);
    std::uint32_t id = XNN_INVALID_VALUE_ID;
    const xnn_status st = xnn_define_tensor_value(subgraph_, xnn_datatype_fp32, dims.size(),
                                                  dims.data(), data, external_id, flags, &id);
    if (st != xnn_status_success) {
      return Status::error("tensor '" + model_.tensor(t).name +
                           "': XNNPACK rejected the value: " + status_text(st));
    }
    ids_[static_cast<std::size_t>(t)] = id;
    return Status::ok();
  }

  // The fp32 value of tensor t; a tensor a quantized operator wrote is converted first.
  Status activation(int t, std::uint32_t& id) {
    const auto ti = static_cast<std::size_t>(t);
    if (ids_[ti] == XNN_INVALID_VALUE_ID) {
      if (Status s = define(t, nullptr, XNN_INVALID_VALUE_ID, 0); !s) return s;
      if (q_ids_[ti] != XNN_INVALID_VALUE_ID) {
        if (Status s = convert(q_ids_[ti], ids_[ti], t); !s) return s;
      }
    }
    id = ids_[ti];
    return Status::ok();
  }

  // ---- int8 ------------------------------------------------------------------------------
  struct Range {
    bool known = false;
    float lo = 0, hi = 0;
  };
  struct QuantParams {
    float scale = 1;
    std::int32_t zero_point = 0;
  };

  bool has_range(int t) const { return t >= 0 && ranges_[static_cast<std::size_t>(t)].known; }

  bool quantizable(const Operator& op) const {
    switch (op.code) {
      case BuiltinOp::kConv2d:
      case BuiltinOp::kDepthwiseConv2d:
        return has_range(op.inputs[0]) && has_range(op.outputs[0]) &&
               model_.tensor(op.inputs[1]).constant;
      case BuiltinOp::kAdd:
        return has_range(op.inputs[0]) && has_range(op.inputs[1]) && has_range(op.outputs[0]) &&
               !model_.tensor(op.inputs[0]).constant && !model_.tensor(op.inputs[1]).constant;
      default:
        return false;
    }
  }

  // Asymmetric int8 over the calibrated range widened to hold 0 (zero padding must be exact).
  QuantParams params_of(int t) const {
    const Range& r = ranges_[static_cast<std::size_t>(t)];
    const float lo = std::min(r.lo, 0.0f);
    const float hi = std::max(r.hi, 0.0f);
    QuantParams q;
    q.scale = hi > lo ? (hi - lo) / 255.0f : 1.0f / 255.0f;
    q.zero_point =
        static_cast<std::int32_t>(std::clamp(std::lround(-128.0f - lo / q.scale), -128L, 127L));
    return q;
  }

  Status convert(std::uint32_t from, std::uint32_t to, int t) {
    if (const xnn_status st = xnn_define_convert(subgraph_, from, to, 0);
        st != xnn_status_success) {
      return Status::error("tensor '" + model_.tensor(t).name +
                           "': XNNPACK rejected the int8 convert: " + status_text(st));
    }
    return Status::ok();
  }

  Status define_q(int t, std::uint32_t& id) {
    const std::vector<std::size_t> dims = xnn_dims(t);
    const QuantParams q = params_of(t);
    const xnn_status st = xnn_define_quantized_tensor_value(
        subgraph_, xnn_datatype_qint8, q.zero_point, q.scale, dims.size(), dims.data(), nullptr,
        XNN_INVALID_VALUE_ID, 0, &id);
    if (st != xnn_status_success) {
      return Status::error("tensor '" + model_.tensor(t).name +
                           "': XNNPACK rejected the int8 value: " + status_text(st));
    }
    return Status::ok();
  }

  // The int8 value of tensor t, converted from its fp32 value when an fp32 operator wrote it.
  Status q_input(int t, std::uint32_t& id) {
    const auto ti = static_cast<std::size_t>(t);
    if (q_ids_[ti] == XNN_INVALID_VALUE_ID) {
      std::uint32_t f = 0;
      if (Status s = activation(t, f); !s) return s;
      if (Status s = define_q(t, q_ids_[ti]); !s) return s;
      if (Status s = convert(f, q_ids_[ti], t); !s) return s;
    }
    id = q_ids_[ti];
    return Status::ok();
  }

  // Per-output-channel symmetric int8 weights, and int32 biases in input_scale * weight_scale.
  Status q_weights(const Operator& op, float input_scale, std::uint32_t& filter_id,
                   std::uint32_t& bias_id) {
    const Tensor& filter = model_.tensor(op.inputs[1]);
    const bool depthwise = op.code == BuiltinOp::kDepthwiseConv2d;
    const std::size_t channel_dim = depthwise ? 3 : 0;
    const auto channels = static_cast<std::size_t>(filter.dim(static_cast<int>(channel_dim)));
    const std::size_t n = filter.elements();
    // Element e's output channel: leading dimension (conv) or innermost (depthwise).
    const auto channel_of = [&](std::size_t e) {
      return depthwise ? e % channels : e / (n / channels);
    };
    std::vector<float> scale(channels, 0.0f);
    for (std::size_t e = 0; e < n; ++e) {
      scale[channel_of(e)] = std::max(scale[channel_of(e)], std::fabs(filter.f32[e]));
    }
    for (float& s : scale) s = s > 0 ? s / 127.0f : 1.0f;
    std::vector<std::int8_t> q(n);
    for (std::size_t e = 0; e < n; ++e) {
      q[e] = static_cast<std::int8_t>(
          std::clamp(std::lround(filter.f32[e] / scale[channel_of(e)]), -127L, 127L));
    }
    std::vector<float> bias_scale(channels);
    std::vector<std::int32_t> b(channels, 0);
    const bool has_bias = op.inputs.size() > 2 && op.inputs[2] >= 0;
    for (std::size_t c = 0; c < channels; ++c) {
      bias_scale[c] = input_scale * scale[c];
      if (has_bias) {
        b[c] = static_cast<std::int32_t>(
            std::lround(static_cast<double>(model_.tensor(op.inputs[2]).f32[c]) / bias_scale[c]));
      }
    }
    store_.filters.push_back(std::move(q));
    store_.scales.push_back(std::move(scale));
    const std::vector<std::size_t> fdims = dims_of(filter);
    xnn_status st = xnn_define_channelwise_quantized_tensor_value(
        subgraph_, xnn_datatype_qcint8, store_.scales.back().data(), fdims.size(), channel_dim,
        fdims.data(), store_.filters.back().data(), XNN_INVALID_VALUE_ID, 0, &filter_id);
    if (st != xnn_status_success) {
      return Status::error(std::string("int8 filter: XNNPACK rejected the value: ") +
                           status_text(st));
    }
    store_.biases.push_back(std::move(b));
    store_.scales.push_back(std::move(bias_scale));
    const std::size_t bdims[1] = {channels};
    st = xnn_define_channelwise_quantized_tensor_value(
        subgraph_, xnn_datatype_qcint32, store_.scales.back().data(), 1, 0, bdims,
        store_.biases.back().data(), XNN_INVALID_VALUE_ID, 0, &bias_id);
    if (st != xnn_status_success) {
      return Status::error(std::string("int8 bias: XNNPACK rejected the value: ") +
                           status_text(st));
    }
    return Status::ok();
  }

  Status define_quantized(const Operator& op, const std::string& where) {
    float lo = 0, hi = 0;
    (void)activation_range(op.options.activation, lo, hi);
    std::uint32_t in = 0, out = 0;
    if (Status s = q_input(op.inputs[0], in); !s) return std::move(s).context(where);
    const int out_t = op.outputs[0];
    const auto out_ti = static_cast<std::size_t>(out_t);
    if (Status s = define_q(out_t, q_ids_[out_ti]); !s) return std::move(s).context(where);
    out = q_ids_[out_ti];
    xnn_status st = xnn_status_success;
    if (op.code == BuiltinOp::kAdd) {
      std::uint32_t in2 = 0;
      if (Status s = q_input(op.inputs[1], in2); !s) return std::move(s).context(where);
      st = xnn_define_add2(subgraph_, lo, hi, in, in2, out, 0);
    } else {
      const Tensor& input = model_.tensor(op.inputs[0]);
      const Tensor& filter = model_.tensor(op.inputs[1]);
      Window2d w = operator_window(model_, op);
      (void)tf_window(op.options.padding, input.dim(1), input.dim(2), w);
      std::uint32_t filter_id = 0, bias_id = 0;
      if (Status s = q_weights(op, params_of(op.inputs[0]).scale, filter_id, bias_id); !s) {
        return std::move(s).context(where);
      }
      const auto u = [](int v) { return static_cast<std::uint32_t>(v); };
      if (op.code == BuiltinOp::kConv2d) {
        st = xnn_define_convolution_2d(
            subgraph_, u(w.pad_top), u(w.pad_right), u(w.pad_bottom), u(w.pad_left), u(w.kernel_h),
            u(w.kernel_w), u(w.stride_h), u(w.stride_w), u(w.dilation_h), u(w.dilation_w), 1,
            static_cast<std::size_t>(input.dim(3)), static_cast<std::size_t>(filter.dim(0)), lo, hi,
            in, filter_id, bias_id, out, 0);
      } else {
        st = xnn_define_depthwise_convolution_2d(
            subgraph_, u(w.pad_top), u(w.pad_right), u(w.pad_bottom), u(w.pad_left), u(w.kernel_h),
            u(w.kernel_w), u(w.stride_h), u(w.stride_w), u(w.dilation_h), u(w.dilation_w),
            u(op.options.depth_multiplier), static_cast<std::size_t>(input.dim(3)), lo, hi, in,
            filter_id, bias_id, out, 0);
      }
    }
    if (st != xnn_status_success) {
      return Status::error(where + ": XNNPACK rejected the int8 node: " + status_text(st));
    }
    // A model output written by a quantized operator: its external fp32 value is converted.
    if (ids_[out_ti] != XNN_INVALID_VALUE_ID) {
      if (Status s = convert(out, ids_[out_ti], out_t); !s) return std::move(s).context(where);
    }
    return Status::ok();
  }

  // Constants get a value per use, so each use can have the dimensions its node expects.
  std::uint32_t constant(int t, const std::vector<std::size_t>& dims) {
    return static_value(model_.tensor(t).f32.data(), dims, model_.tensor(t).name);
  }

  std::uint32_t static_value(const float* data, const std::vector<std::size_t>& dims,
                             const std::string& name) {
    std::uint32_t id = XNN_INVALID_VALUE_ID;
    const xnn_status st = xnn_define_tensor_value(subgraph_, xnn_datatype_fp32, dims.size(),
                                                  dims.data(), data, XNN_INVALID_VALUE_ID, 0, &id);
    if (st != xnn_status_success) {
      error_ = "constant '" + name + "': XNNPACK rejected the value: " + status_text(st);
      return XNN_INVALID_VALUE_ID;
    }
    return id;
  }

  std::uint32_t bias(const Operator& op, std::size_t channels) {
    if (op.inputs.size() > 2 && op.inputs[2] >= 0) return constant(op.inputs[2], {channels});
    zero_biases_.emplace_back(channels, 0.0f);
    return static_value(zero_biases_.back().data(), {channels}, "zero bias");
  }

  const tflite::Model& model_;
  xnn_subgraph_t subgraph_;
  std::vector<std::vector<float>>& zero_biases_;
  QuantStore& store_;
  std::vector<std::uint32_t> ids_;    // fp32 values
  std::vector<std::uint32_t> q_ids_;  // int8 values
  std::vector<Range> ranges_;
  std::vector<int> mean_outputs_;
  std::string error_;
};

}  // namespace

XnnGraph::XnnGraph() = default;
XnnGraph::~XnnGraph() = default;

bool XnnGraph::available() {
  return true;
}

Status XnnGraph::build(const tflite::Model& model, const std::vector<ExternalTensor>& externals,
                       const std::vector<std::size_t>& host_ops, int threads,
                       const GraphPrecision& precision) {
  impl_.reset();
  auto impl = std::make_unique<Impl>();
  if (const xnn_status st = xnn_initialize(nullptr); st != xnn_status_success) {
    return Status::error(std::string("XNNPACK initialisation failed: ") + status_text(st));
  }
  const auto external_count = static_cast<std::uint32_t>(externals.size());
  if (const xnn_status st = xnn_create_subgraph(external_count, 0, &impl->subgraph);
      st != xnn_status_success) {
    return Status::error(std::string("cannot create an XNNPACK subgraph: ") + status_text(st));
  }
  Builder builder(model, impl->subgraph, impl->zero_biases, impl->quant, precision);
  for (std::uint32_t i = 0; i < external_count; ++i) {
    if (Status s = builder.define_external(externals[i], i); !s) return s;
  }
  for (std::size_t i = 0; i < model.operators().size(); ++i) {
    if (std::find(host_ops.begin(), host_ops.end(), i) != host_ops.end()) continue;
    if (Status s = builder.define_operator(i); !s) return s;
  }
  if (threads > 1) {
    impl->pool = pthreadpool_create(static_cast<std::size_t>(threads));
    if (impl->pool == nullptr) return Status::error("cannot create the XNNPACK thread pool");
  }
  // fp16 is forced, not hinted: a hint silently falls back to fp32 where fp16 is missing.
  const std::uint32_t runtime_flags =
      precision.precision == Precision::kFp16 ? XNN_FLAG_FORCE_FP16_INFERENCE : 0;
  if (const xnn_status st =
          xnn_create_runtime_v2(impl->subgraph, impl->pool, runtime_flags, &impl->runtime);
      st != xnn_status_success) {
    if (precision.precision == Precision::kFp16) {
      return Status::error(std::string("fp16 inference is not supported by this XNNPACK on this "
                                       "CPU (XNNPACK: ") +
                           status_text(st) + "); use fp32 or int8");
    }
    return Status::error(std::string("cannot create the XNNPACK runtime: ") + status_text(st));
  }
  // The runtime no longer needs the subgraph; static data stays owned by the model.
  xnn_delete_subgraph(impl->subgraph);
  impl->subgraph = nullptr;
  // Binding once here keeps invoke() free of setup work: XNNPACK's setup builds indirection
  // buffers and may allocate.
  std::vector<xnn_external_value> values;
  for (std::uint32_t i = 0; i < external_count; ++i) values.push_back({i, externals[i].data});
  if (const xnn_status st = xnn_setup_runtime(impl->runtime, values.size(), values.data());
      st != xnn_status_success) {
    return Status::error(std::string("cannot bind the XNNPACK runtime buffers: ") +
                         status_text(st));
  }
  impl_ = std::move(impl);
  return Status::ok();
}

bool XnnGraph::invoke() noexcept {
  return impl_ != nullptr && xnn_invoke_runtime(impl_->runtime) == xnn_status_success;
}

#else  // !ACE_HAND_HAVE_XNNPACK

struct XnnGraph::Impl {};
XnnGraph::XnnGraph() = default;
XnnGraph::~XnnGraph() = default;
bool XnnGraph::available() {
  return false;
}
Status XnnGraph::build(const tflite::Model&, const std::vector<ExternalTensor>&,
                       const std::vector<std::size_t>&, int, const GraphPrecision&) {
  return Status::error("this build has no XNNPACK (install libxnnpack-dev and rebuild)");
}
bool XnnGraph::invoke() noexcept {
  return false;
}

#endif

}  // namespace ace::hand
