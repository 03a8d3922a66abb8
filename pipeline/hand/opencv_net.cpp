#include "pipeline/hand/opencv_net.hpp"

#include "pipeline/hand/op_check.hpp"

#if __has_include(<opencv2/dnn.hpp>)
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#define ACE_HAVE_OPENCV_DNN 1
#endif

#include <algorithm>
#include <cstring>
#include <map>

namespace ace::hand {

#ifdef ACE_HAVE_OPENCV_DNN

namespace {

using tflite::BuiltinOp;
using tflite::Tensor;

std::size_t product(const std::vector<std::int32_t>& shape, std::size_t from, std::size_t to) {
  std::size_t p = 1;
  for (std::size_t i = from; i < to && i < shape.size(); ++i)
    p *= static_cast<std::size_t>(shape[i]);
  return p;
}

// NCHW blob contents to NHWC order (or a plain copy for other ranks).
void to_tflite_layout(const cv::Mat& blob, const Tensor& t, std::vector<float>& out) {
  out.resize(t.elements());
  const float* src = blob.ptr<float>();
  if (t.rank() == 4 && blob.dims == 4) {
    const int n = t.dim(0), h = t.dim(1), w = t.dim(2), c = t.dim(3);
    for (int b = 0; b < n; ++b)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int k = 0; k < c; ++k)
            out[((static_cast<std::size_t>(b) * h + y) * w + x) * c + k] =
                src[((static_cast<std::size_t>(b) * c + k) * h + y) * w + x];
    return;
  }
  std::copy(src, src + std::min(out.size(), blob.total()), out.begin());
}

}  // namespace

struct OpencvNet::Impl {
  const tflite::Model* model = nullptr;
  cv::dnn::Net net;
  std::vector<float> input_nhwc;
  std::map<int, int> layer_of;             // tensor -> layer id
  std::map<int, std::vector<float>> host;  // tensors computed on the host (NHWC order)
  std::vector<int> fetch;                  // net tensors read back after forward
  std::map<int, std::vector<float>> fetched;
  std::vector<std::vector<float>> outputs;
  std::vector<std::string> layer_names{"_input"};  // by layer id

  int add(const std::string& type, cv::dnn::LayerParams& lp, const std::vector<int>& from) {
    lp.type = type;
    lp.name = type + "_" + std::to_string(layer_names.size());
    const int id = net.addLayer(lp.name, lp.type, lp);
    layer_names.resize(static_cast<std::size_t>(id) + 1);
    layer_names[static_cast<std::size_t>(id)] = lp.name;
    for (std::size_t i = 0; i < from.size(); ++i) net.connect(from[i], 0, id, static_cast<int>(i));
    return id;
  }

  int activation(tflite::Activation a, int id) {
    cv::dnn::LayerParams lp;
    switch (a) {
      case tflite::Activation::kNone:
        return id;
      case tflite::Activation::kRelu:
        return add("ReLU", lp, {id});
      case tflite::Activation::kRelu6:
        lp.set("min_value", 0.0f);
        lp.set("max_value", 6.0f);
        return add("ReLU6", lp, {id});
      case tflite::Activation::kReluN1To1:
        lp.set("min_value", -1.0f);
        lp.set("max_value", 1.0f);
        return add("ReLU6", lp, {id});
      default:
        return -1;
    }
  }

  Status layer_input(int tensor, int& id) const {
    const auto it = layer_of.find(tensor);
    if (it == layer_of.end()) {
      return Status::error("tensor " + std::to_string(tensor) +
                           " is not computed by the network (host-side result used inside it)");
    }
    id = it->second;
    return Status::ok();
  }

  Status convolution(const tflite::Operator& op, int in_id, int& out_id) {
    const Tensor& input = model->tensor(op.inputs[0]);
    const Tensor& filter = model->tensor(op.inputs[1]);
    Window2d w = operator_window(*model, op);
    (void)tf_window(op.options.padding, input.dim(1), input.dim(2), w);
    const bool depthwise = op.code == BuiltinOp::kDepthwiseConv2d;
    const int kh = w.kernel_h, kw = w.kernel_w;
    const int out_c = depthwise ? filter.dim(3) : filter.dim(0);
    const int in_c = depthwise ? 1 : filter.dim(3);
    cv::Mat weights(std::vector<int>{out_c, in_c, kh, kw}, CV_32F);
    float* wp = weights.ptr<float>();
    for (int o = 0; o < out_c; ++o)
      for (int i = 0; i < in_c; ++i)
        for (int y = 0; y < kh; ++y)
          for (int x = 0; x < kw; ++x) {
            const std::size_t src =
                depthwise ? (static_cast<std::size_t>(y) * kw + x) * out_c + o
                          : ((static_cast<std::size_t>(o) * kh + y) * kw + x) * in_c + i;
            wp[((static_cast<std::size_t>(o) * in_c + i) * kh + y) * kw + x] = filter.f32[src];
          }
    cv::dnn::LayerParams lp;
    lp.blobs.push_back(weights);
    const bool has_bias = op.inputs.size() > 2 && op.inputs[2] >= 0;
    if (has_bias) {
      const Tensor& b = model->tensor(op.inputs[2]);
      cv::Mat bias(1, out_c, CV_32F);
      std::memcpy(bias.ptr<float>(), b.f32.data(), sizeof(float) * static_cast<std::size_t>(out_c));
      lp.blobs.push_back(bias);
    }
    if (w.pad_top != w.pad_bottom || w.pad_left != w.pad_right) {
      // OpenCV 4.6's Convolution rejects asymmetric padding: pad explicitly first.
      cv::dnn::LayerParams pad;
      const int p[8] = {0, 0, 0, 0, w.pad_top, w.pad_bottom, w.pad_left, w.pad_right};
      pad.set("paddings", cv::dnn::DictValue::arrayInt(p, 8));
      in_id = add("Padding", pad, {in_id});
      w.pad_top = w.pad_bottom = w.pad_left = w.pad_right = 0;
    }
    lp.set("kernel_h", kh);
    lp.set("kernel_w", kw);
    lp.set("stride_h", w.stride_h);
    lp.set("stride_w", w.stride_w);
    lp.set("dilation_h", w.dilation_h);
    lp.set("dilation_w", w.dilation_w);
    lp.set("pad_h", w.pad_top);
    lp.set("pad_w", w.pad_left);
    lp.set("num_output", out_c);
    lp.set("group", depthwise ? input.dim(3) : 1);
    lp.set("bias_term", has_bias);
    out_id = activation(op.options.activation, add("Convolution", lp, {in_id}));
    return Status::ok();
  }

  Status map_operator(std::size_t index) {
    const tflite::Operator& op = model->operators()[index];
    const std::string where =
        "operator " + std::to_string(index) + " (" + tflite::op_name(op.code) + ")";
    const int out_tensor = op.outputs[0];
    if (op.code == BuiltinOp::kReshape || op.code == BuiltinOp::kConcatenation) {
      return host_operator(op, where);
    }
    int in_id = 0;
    if (Status s = layer_input(op.inputs[0], in_id); !s) return std::move(s).context(where);
    cv::dnn::LayerParams lp;
    int id = -1;
    switch (op.code) {
      case BuiltinOp::kConv2d:
      case BuiltinOp::kDepthwiseConv2d:
        if (Status s = convolution(op, in_id, id); !s) return std::move(s).context(where);
        break;
      case BuiltinOp::kAdd: {
        int in2 = 0;
        if (Status s = layer_input(op.inputs[1], in2); !s) return std::move(s).context(where);
        lp.set("operation", "sum");
        id = activation(op.options.activation, add("Eltwise", lp, {in_id, in2}));
        break;
      }
      case BuiltinOp::kMaxPool2d: {
        const Tensor& input = model->tensor(op.inputs[0]);
        Window2d w = operator_window(*model, op);
        (void)tf_window(op.options.padding, input.dim(1), input.dim(2), w);
        if (w.pad_top != w.pad_bottom || w.pad_left != w.pad_right) {
          return Status::error(where + ": asymmetric pooling padding is not supported");
        }
        lp.set("pool", "max");
        lp.set("kernel_h", w.kernel_h);
        lp.set("kernel_w", w.kernel_w);
        lp.set("stride_h", w.stride_h);
        lp.set("stride_w", w.stride_w);
        lp.set("pad_h", w.pad_top);
        lp.set("pad_w", w.pad_left);
        lp.set("ceil_mode", false);
        id = activation(op.options.activation, add("Pooling", lp, {in_id}));
        break;
      }
      case BuiltinOp::kMean:
        lp.set("pool", "ave");
        lp.set("global_pooling", true);
        id = add("Pooling", lp, {in_id});
        break;
      case BuiltinOp::kFullyConnected: {
        const Tensor& weights = model->tensor(op.inputs[1]);
        const int out_n = weights.dim(0), in_n = weights.dim(1);
        cv::Mat wm(out_n, in_n, CV_32F);
        std::memcpy(wm.ptr<float>(), weights.f32.data(), sizeof(float) * weights.f32.size());
        lp.blobs.push_back(wm);
        const bool has_bias = op.inputs.size() > 2 && op.inputs[2] >= 0;
        if (has_bias) {
          cv::Mat bias(1, out_n, CV_32F);
          std::memcpy(bias.ptr<float>(), model->tensor(op.inputs[2]).f32.data(),
                      sizeof(float) * static_cast<std::size_t>(out_n));
          lp.blobs.push_back(bias);
        }
        lp.set("num_output", out_n);
        lp.set("bias_term", has_bias);
        lp.set("axis", 1);
        id = activation(op.options.activation, add("InnerProduct", lp, {in_id}));
        break;
      }
      case BuiltinOp::kLogistic:
        id = add("Sigmoid", lp, {in_id});
        break;
      case BuiltinOp::kRelu:
        id = add("ReLU", lp, {in_id});
        break;
      case BuiltinOp::kRelu6:
        id = activation(tflite::Activation::kRelu6, in_id);
        break;
      case BuiltinOp::kPrelu: {
        const Tensor& alpha = model->tensor(op.inputs[1]);
        cv::Mat slope(1, static_cast<int>(alpha.f32.size()), CV_32F);
        std::memcpy(slope.ptr<float>(), alpha.f32.data(), sizeof(float) * alpha.f32.size());
        lp.blobs.push_back(slope);
        id = add("PReLU", lp, {in_id});
        break;
      }
      case BuiltinOp::kPad: {
        const Tensor& pads = model->tensor(op.inputs[1]);  // [4, 2], NHWC
        const auto& q = pads.i32;
        const int p[8] = {q[0], q[1], q[6], q[7], q[2], q[3], q[4], q[5]};  // to NCHW
        lp.set("paddings", cv::dnn::DictValue::arrayInt(p, 8));
        id = add("Padding", lp, {in_id});
        break;
      }
      case BuiltinOp::kResizeBilinear: {
        const Tensor& out = model->tensor(out_tensor);
        lp.set("interpolation", "bilinear");
        lp.set("height", out.dim(1));
        lp.set("width", out.dim(2));
        lp.set("align_corners", op.options.align_corners);
        lp.set("half_pixel_centers", op.options.half_pixel_centers);
        id = add("Resize", lp, {in_id});
        break;
      }
      default:
        return Status::error(where + ": no OpenCV dnn mapping");
    }
    if (id < 0) return Status::error(where + ": unsupported fused activation");
    layer_of[out_tensor] = id;
    return Status::ok();
  }

  // RESHAPE and CONCATENATION of NHWC data: recorded now, computed after forward().
  Status host_operator(const tflite::Operator& op, const std::string& where) {
    for (std::size_t i = 0; i < op.inputs.size(); ++i) {
      const int t = op.inputs[i];
      if (op.code == BuiltinOp::kReshape && i == 1) continue;  // the shape tensor
      if (host.count(t) != 0) continue;
      if (layer_of.count(t) == 0) return Status::error(where + ": input is not available");
      if (std::find(fetch.begin(), fetch.end(), t) == fetch.end()) fetch.push_back(t);
    }
    host[op.outputs[0]] = {};
    return Status::ok();
  }

  const std::vector<float>& value(int tensor) const {
    const auto h = host.find(tensor);
    if (h != host.end()) return h->second;
    return fetched.at(tensor);
  }

  void run_host_operators() {
    for (const tflite::Operator& op : model->operators()) {
      if (op.code == BuiltinOp::kReshape) {
        host[op.outputs[0]] = value(op.inputs[0]);
      } else if (op.code == BuiltinOp::kConcatenation) {
        const Tensor& out = model->tensor(op.outputs[0]);
        const int axis = op.options.axis < 0 ? op.options.axis + out.rank() : op.options.axis;
        const std::size_t outer = product(out.shape, 0, static_cast<std::size_t>(axis));
        std::vector<float>& dst = host[op.outputs[0]];
        dst.clear();
        dst.reserve(out.elements());
        for (std::size_t o = 0; o < outer; ++o) {
          for (const int t : op.inputs) {
            const Tensor& in = model->tensor(t);
            const std::size_t chunk =
                product(in.shape, static_cast<std::size_t>(axis), in.shape.size());
            const std::vector<float>& src = value(t);
            dst.insert(dst.end(), src.begin() + static_cast<std::ptrdiff_t>(o * chunk),
                       src.begin() + static_cast<std::ptrdiff_t>((o + 1) * chunk));
          }
        }
      }
    }
  }
};

OpencvNet::OpencvNet() = default;
OpencvNet::~OpencvNet() = default;

bool OpencvNet::available() {
  return true;
}

Status OpencvNet::build(const tflite::Model& model) {
  impl_.reset();
  if (Status s = check_model(model); !s) return s;
  if (model.inputs().size() != 1) return Status::error("OpenCV backend: one model input only");
  const Tensor& in = model.tensor(model.inputs()[0]);
  if (in.rank() != 4) return Status::error("OpenCV backend: the input must be NHWC");
  auto impl = std::make_unique<Impl>();
  impl->model = &model;
  impl->input_nhwc.assign(in.elements(), 0.0f);
  impl->layer_of[model.inputs()[0]] = 0;
  try {
    impl->net.setInputsNames({"input"});
    for (std::size_t i = 0; i < model.operators().size(); ++i) {
      if (Status s = impl->map_operator(i); !s) return std::move(s).context("OpenCV backend");
    }
    for (const int t : model.outputs()) {
      if (impl->host.count(t) == 0 &&
          std::find(impl->fetch.begin(), impl->fetch.end(), t) == impl->fetch.end()) {
        impl->fetch.push_back(t);
      }
    }
    impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  } catch (const cv::Exception& e) {
    return Status::error(std::string("OpenCV backend: ") + e.what());
  }
  impl->outputs.resize(model.outputs().size());
  impl_ = std::move(impl);
  return Status::ok();
}

std::span<float> OpencvNet::input(std::size_t i) {
  if (!impl_ || i != 0) return {};
  return impl_->input_nhwc;
}

Status OpencvNet::run() {
  if (!impl_) return Status::error("OpenCV backend: not built");
  Impl& m = *impl_;
  const Tensor& in = m.model->tensor(m.model->inputs()[0]);
  const int n = in.dim(0), h = in.dim(1), w = in.dim(2), c = in.dim(3);
  cv::Mat blob(std::vector<int>{n, c, h, w}, CV_32F);
  float* dst = blob.ptr<float>();
  for (int b = 0; b < n; ++b)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < c; ++k)
          dst[((static_cast<std::size_t>(b) * c + k) * h + y) * w + x] =
              m.input_nhwc[((static_cast<std::size_t>(b) * h + y) * w + x) * c + k];
  try {
    m.net.setInput(blob, "input");
    std::vector<cv::String> names;
    for (const int t : m.fetch) {
      names.push_back(m.layer_names[static_cast<std::size_t>(m.layer_of.at(t))]);
    }
    std::vector<cv::Mat> outs;
    m.net.forward(outs, names);
    for (std::size_t i = 0; i < m.fetch.size(); ++i) {
      to_tflite_layout(outs[i], m.model->tensor(m.fetch[i]), m.fetched[m.fetch[i]]);
    }
  } catch (const cv::Exception& e) {
    return Status::error(std::string("OpenCV backend: ") + e.what());
  }
  m.run_host_operators();
  for (std::size_t i = 0; i < m.model->outputs().size(); ++i) {
    m.outputs[i] = m.value(m.model->outputs()[i]);
  }
  return Status::ok();
}

std::span<const float> OpencvNet::output(std::size_t i) const {
  if (!impl_ || i >= impl_->outputs.size()) return {};
  return impl_->outputs[i];
}

#else  // no OpenCV dnn in this build

struct OpencvNet::Impl {};
OpencvNet::OpencvNet() = default;
OpencvNet::~OpencvNet() = default;
bool OpencvNet::available() {
  return false;
}
Status OpencvNet::build(const tflite::Model&) {
  return Status::error("this build has no OpenCV dnn (install libopencv-dnn-dev and rebuild)");
}
std::span<float> OpencvNet::input(std::size_t) {
  return {};
}
Status OpencvNet::run() {
  return Status::error("this build has no OpenCV dnn");
}
std::span<const float> OpencvNet::output(std::size_t) const {
  return {};
}

#endif

}  // namespace ace::hand
