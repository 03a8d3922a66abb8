#include "test/hand/reference_interpreter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ace::hand::test {
namespace {

using tflite::Activation;
using tflite::BuiltinOp;
using tflite::Operator;
using tflite::Tensor;

struct Pads {
  int out, before;
};

// TensorFlow's rule, restated here on purpose rather than shared with the pipeline code.
Pads tf_pads(bool same, int in, int kernel, int stride, int dilation) {
  const int effective = (kernel - 1) * dilation + 1;
  if (!same) return {(in - effective) / stride + 1, 0};
  const int out = (in + stride - 1) / stride;
  const int total = std::max((out - 1) * stride + effective - in, 0);
  return {out, total / 2};
}

double clamp(double v, Activation a) {
  switch (a) {
    case Activation::kRelu:
      return std::max(v, 0.0);
    case Activation::kRelu6:
      return std::min(std::max(v, 0.0), 6.0);
    case Activation::kReluN1To1:
      return std::min(std::max(v, -1.0), 1.0);
    default:
      return v;
  }
}

class Run {
 public:
  Run(const tflite::Model& m, std::vector<std::vector<float>>& v) : m_(m), v_(v) {}

  const Tensor& t(int i) const { return m_.tensor(i); }
  const std::vector<float>& in(const Operator& op, std::size_t k) const {
    const int i = op.inputs[k];
    return t(i).constant ? t(i).f32 : v_[static_cast<std::size_t>(i)];
  }
  std::vector<float>& out(const Operator& op) {
    std::vector<float>& o = v_[static_cast<std::size_t>(op.outputs[0])];
    o.assign(t(op.outputs[0]).elements(), 0.0f);
    return o;
  }

  void conv(const Operator& op, bool depthwise) {
    const Tensor& x = t(op.inputs[0]);
    const Tensor& w = t(op.inputs[1]);
    const std::vector<float>& xv = in(op, 0);
    const std::vector<float>& wv = in(op, 1);
    const bool has_bias = op.inputs.size() > 2 && op.inputs[2] >= 0;
    const int n = x.dim(0), ih = x.dim(1), iw = x.dim(2), ic = x.dim(3);
    const int kh = w.dim(1), kw = w.dim(2);
    const int oc = depthwise ? w.dim(3) : w.dim(0);
    const int mult = depthwise ? oc / ic : 1;
    const bool same = op.options.padding == tflite::Padding::kSame;
    const Pads ph = tf_pads(same, ih, kh, op.options.stride_h, op.options.dilation_h);
    const Pads pw = tf_pads(same, iw, kw, op.options.stride_w, op.options.dilation_w);
    std::vector<float>& y = out(op);
    for (int b = 0; b < n; ++b)
      for (int oy = 0; oy < ph.out; ++oy)
        for (int ox = 0; ox < pw.out; ++ox)
          for (int o = 0; o < oc; ++o) {
            double acc = has_bias ? in(op, 2)[static_cast<std::size_t>(o)] : 0.0;
            for (int ky = 0; ky < kh; ++ky) {
              const int y_in = oy * op.options.stride_h - ph.before + ky * op.options.dilation_h;
              if (y_in < 0 || y_in >= ih) continue;
              for (int kx = 0; kx < kw; ++kx) {
                const int x_in = ox * op.options.stride_w - pw.before + kx * op.options.dilation_w;
                if (x_in < 0 || x_in >= iw) continue;
                const std::size_t pixel =
                    ((static_cast<std::size_t>(b) * ih + y_in) * iw + x_in) * ic;
                if (depthwise) {
                  const std::size_t wi = (static_cast<std::size_t>(ky) * kw + kx) * oc + o;
                  acc += static_cast<double>(xv[pixel + o / mult]) * wv[wi];
                } else {
                  for (int c = 0; c < ic; ++c) {
                    const std::size_t wi =
                        ((static_cast<std::size_t>(o) * kh + ky) * kw + kx) * ic + c;
                    acc += static_cast<double>(xv[pixel + c]) * wv[wi];
                  }
                }
              }
            }
            y[((static_cast<std::size_t>(b) * ph.out + oy) * pw.out + ox) * oc + o] =
                static_cast<float>(clamp(acc, op.options.activation));
          }
  }

  void max_pool(const Operator& op) {
    const Tensor& x = t(op.inputs[0]);
    const std::vector<float>& xv = in(op, 0);
    const int n = x.dim(0), ih = x.dim(1), iw = x.dim(2), c = x.dim(3);
    const bool same = op.options.padding == tflite::Padding::kSame;
    const Pads ph = tf_pads(same, ih, op.options.filter_h, op.options.stride_h, 1);
    const Pads pw = tf_pads(same, iw, op.options.filter_w, op.options.stride_w, 1);
    std::vector<float>& y = out(op);
    std::size_t k = 0;
    for (int b = 0; b < n; ++b)
      for (int oy = 0; oy < ph.out; ++oy)
        for (int ox = 0; ox < pw.out; ++ox)
          for (int ch = 0; ch < c; ++ch) {
            double best = -std::numeric_limits<double>::infinity();
            for (int ky = 0; ky < op.options.filter_h; ++ky)
              for (int kx = 0; kx < op.options.filter_w; ++kx) {
                const int yy = oy * op.options.stride_h - ph.before + ky;
                const int xx = ox * op.options.stride_w - pw.before + kx;
                if (yy < 0 || yy >= ih || xx < 0 || xx >= iw) continue;
                best = std::max<double>(
                    best, xv[((static_cast<std::size_t>(b) * ih + yy) * iw + xx) * c + ch]);
              }
            y[k++] = static_cast<float>(clamp(best, op.options.activation));
          }
  }

  void mean(const Operator& op) {
    const Tensor& x = t(op.inputs[0]);
    const std::vector<float>& xv = in(op, 0);
    const int n = x.dim(0), hw = x.dim(1) * x.dim(2), c = x.dim(3);
    std::vector<float>& y = out(op);
    for (int b = 0; b < n; ++b)
      for (int ch = 0; ch < c; ++ch) {
        double sum = 0;
        for (int p = 0; p < hw; ++p) sum += xv[(static_cast<std::size_t>(b) * hw + p) * c + ch];
        y[static_cast<std::size_t>(b) * c + ch] = static_cast<float>(sum / hw);
      }
  }

  void fully_connected(const Operator& op) {
    const Tensor& w = t(op.inputs[1]);
    const std::vector<float>& xv = in(op, 0);
    const std::vector<float>& wv = in(op, 1);
    const bool has_bias = op.inputs.size() > 2 && op.inputs[2] >= 0;
    const std::size_t outs = static_cast<std::size_t>(w.dim(0));
    const std::size_t ins = static_cast<std::size_t>(w.dim(1));
    const std::size_t batch = xv.size() / ins;
    std::vector<float>& y = out(op);
    for (std::size_t b = 0; b < batch; ++b)
      for (std::size_t o = 0; o < outs; ++o) {
        double acc = has_bias ? in(op, 2)[o] : 0.0;
        for (std::size_t i = 0; i < ins; ++i) {
          acc += static_cast<double>(xv[b * ins + i]) * wv[o * ins + i];
        }
        y[b * outs + o] = static_cast<float>(clamp(acc, op.options.activation));
      }
  }

  void elementwise(const Operator& op) {
    const std::vector<float>& a = in(op, 0);
    std::vector<float>& y = out(op);
    const std::size_t c = static_cast<std::size_t>(t(op.inputs[0]).shape.back());
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double x = a[i];
      switch (op.code) {
        case BuiltinOp::kAdd:
          y[i] = static_cast<float>(clamp(x + in(op, 1)[i], op.options.activation));
          break;
        case BuiltinOp::kLogistic:
          y[i] = static_cast<float>(1.0 / (1.0 + std::exp(-x)));
          break;
        case BuiltinOp::kPrelu:
          y[i] = static_cast<float>(x >= 0 ? x : x * in(op, 1)[i % c]);
          break;
        default:
          break;
      }
    }
  }

  void pad(const Operator& op) {
    const Tensor& x = t(op.inputs[0]);
    const Tensor& yt = t(op.outputs[0]);
    const std::vector<std::int32_t>& p = t(op.inputs[1]).i32;
    const std::vector<float>& xv = in(op, 0);
    std::vector<float>& y = out(op);
    const int rank = x.rank();
    std::vector<int> idx(static_cast<std::size_t>(rank), 0);
    for (std::size_t i = 0; i < xv.size(); ++i) {
      std::size_t rest = i, offset = 0, stride = 1;
      for (int d = rank - 1; d >= 0; --d) {
        const std::size_t dim = static_cast<std::size_t>(x.dim(d));
        const std::size_t coordinate = rest % dim + static_cast<std::size_t>(p[2 * d]);
        rest /= dim;
        offset += coordinate * stride;
        stride *= static_cast<std::size_t>(yt.dim(d));
      }
      y[offset] = xv[i];
    }
  }

  void resize(const Operator& op) {
    const Tensor& x = t(op.inputs[0]);
    const Tensor& yt = t(op.outputs[0]);
    const std::vector<float>& xv = in(op, 0);
    std::vector<float>& y = out(op);
    const int n = x.dim(0), ih = x.dim(1), iw = x.dim(2), c = x.dim(3);
    const int oh = yt.dim(1), ow = yt.dim(2);
    const auto source = [&](int o, int in_size, int out_size) {
      if (op.options.align_corners && out_size > 1) {
        return o * static_cast<double>(in_size - 1) / (out_size - 1);
      }
      const double scale = static_cast<double>(in_size) / out_size;
      if (op.options.half_pixel_centers) return std::max((o + 0.5) * scale - 0.5, 0.0);
      return o * scale;
    };
    std::size_t k = 0;
    for (int b = 0; b < n; ++b)
      for (int oy = 0; oy < oh; ++oy) {
        const double sy = source(oy, ih, oh);
        const int y0 = std::min(static_cast<int>(std::floor(sy)), ih - 1);
        const int y1 = std::min(y0 + 1, ih - 1);
        const double fy = sy - y0;
        for (int ox = 0; ox < ow; ++ox) {
          const double sx = source(ox, iw, ow);
          const int x0 = std::min(static_cast<int>(std::floor(sx)), iw - 1);
          const int x1 = std::min(x0 + 1, iw - 1);
          const double fx = sx - x0;
          const auto at = [&](int yy, int xx, int ch) {
            return static_cast<double>(
                xv[((static_cast<std::size_t>(b) * ih + yy) * iw + xx) * c + ch]);
          };
          for (int ch = 0; ch < c; ++ch) {
            const double top = at(y0, x0, ch) * (1 - fx) + at(y0, x1, ch) * fx;
            const double bottom = at(y1, x0, ch) * (1 - fx) + at(y1, x1, ch) * fx;
            y[k++] = static_cast<float>(top * (1 - fy) + bottom * fy);
          }
        }
      }
  }

  void concatenation(const Operator& op) {
    const Tensor& yt = t(op.outputs[0]);
    const int axis = op.options.axis < 0 ? op.options.axis + yt.rank() : op.options.axis;
    std::size_t outer = 1;
    for (int d = 0; d < axis; ++d) outer *= static_cast<std::size_t>(yt.dim(d));
    std::vector<float>& y = out(op);
    std::size_t k = 0;
    for (std::size_t o = 0; o < outer; ++o)
      for (std::size_t i = 0; i < op.inputs.size(); ++i) {
        const std::vector<float>& xv = in(op, i);
        const std::size_t chunk = xv.size() / outer;
        for (std::size_t j = 0; j < chunk; ++j) y[k++] = xv[o * chunk + j];
      }
  }

 private:
  const tflite::Model& m_;
  std::vector<std::vector<float>>& v_;
};

}  // namespace

ReferenceInterpreter::ReferenceInterpreter(const tflite::Model& model)
    : model_(model), values_(model.tensors().size()) {
  for (const int i : model.inputs())
    values_[static_cast<std::size_t>(i)].assign(model.tensor(i).elements(), 0.0f);
}

bool ReferenceInterpreter::run(std::string& error) {
  Run r(model_, values_);
  for (const Operator& op : model_.operators()) {
    switch (op.code) {
      case BuiltinOp::kConv2d:
        r.conv(op, false);
        break;
      case BuiltinOp::kDepthwiseConv2d:
        r.conv(op, true);
        break;
      case BuiltinOp::kMaxPool2d:
        r.max_pool(op);
        break;
      case BuiltinOp::kMean:
        r.mean(op);
        break;
      case BuiltinOp::kFullyConnected:
        r.fully_connected(op);
        break;
      case BuiltinOp::kAdd:
      case BuiltinOp::kLogistic:
      case BuiltinOp::kPrelu:
        r.elementwise(op);
        break;
      case BuiltinOp::kPad:
        r.pad(op);
        break;
      case BuiltinOp::kResizeBilinear:
        r.resize(op);
        break;
      case BuiltinOp::kReshape:
        r.out(op) = r.in(op, 0);
        break;
      case BuiltinOp::kConcatenation:
        r.concatenation(op);
        break;
      default:
        error = std::string("reference has no ") + tflite::op_name(op.code);
        return false;
    }
  }
  return true;
}

}  // namespace ace::hand::test
