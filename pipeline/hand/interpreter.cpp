#include "pipeline/hand/interpreter.hpp"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "pipeline/hand/op_check.hpp"
#include "pipeline/hand/xnn_graph.hpp"

namespace ace::hand {
namespace {

using tflite::BuiltinOp;

constexpr std::size_t kPadFloats = (kExternalPaddingBytes + sizeof(float) - 1) / sizeof(float);

// A CONCATENATION done on the host after the runtime: this XNNPACK has no concatenate node.
struct HostConcat {
  struct Part {
    const float* data;
    std::size_t chunk;  // floats copied per outer step
  };
  std::vector<Part> parts;
  float* out = nullptr;
  std::size_t outer = 1;
};

}  // namespace

struct Interpreter::Impl {
  tflite::Model model;
  XnnGraph graph;
  std::vector<int> buffer_tensor;           // tensor index of each buffer
  std::vector<std::vector<float>> buffers;  // model inputs, outputs and host-op inputs
  std::vector<std::size_t> input_buffer;    // buffer of each model input
  std::vector<std::size_t> output_buffer;   // buffer of each model output
  std::vector<HostConcat> concats;

  std::size_t buffer_for(int tensor) {
    const auto it = std::find(buffer_tensor.begin(), buffer_tensor.end(), tensor);
    if (it != buffer_tensor.end()) return static_cast<std::size_t>(it - buffer_tensor.begin());
    buffer_tensor.push_back(tensor);
    buffers.emplace_back(model.tensor(tensor).elements() + kPadFloats, 0.0f);
    return buffers.size() - 1;
  }
  float* data_of(int tensor) { return buffers[buffer_for(tensor)].data(); }
};

Interpreter::Interpreter() = default;
Interpreter::~Interpreter() = default;
Interpreter::Interpreter(Interpreter&&) noexcept = default;
Interpreter& Interpreter::operator=(Interpreter&&) noexcept = default;

bool Interpreter::backend_available() {
  return XnnGraph::available();
}

Status Interpreter::load(const std::string& path, InterpreterOptions options) {
  tflite::Model model;
  if (Status s = model.load(path); !s) return s;
  return load(std::move(model), options).context("model '" + path + "'");
}

Status Interpreter::load(tflite::Model model, InterpreterOptions options) {
  impl_.reset();
  if (Status s = check_model(model); !s) return s;
  auto impl = std::make_unique<Impl>();
  impl->model = std::move(model);
  const tflite::Model& m = impl->model;

  // CONCATENATIONs that only feed model outputs or other such CONCATENATIONs run on the host.
  std::vector<std::size_t> host_ops;
  std::vector<char> read_by_graph(m.tensors().size(), 0);
  for (std::size_t i = m.operators().size(); i-- > 0;) {
    const tflite::Operator& op = m.operators()[i];
    const bool host = op.code == BuiltinOp::kConcatenation &&
                      !read_by_graph[static_cast<std::size_t>(op.outputs[0])];
    if (host) {
      host_ops.insert(host_ops.begin(), i);
      continue;
    }
    for (const int in : op.inputs) {
      if (in >= 0) read_by_graph[static_cast<std::size_t>(in)] = 1;
    }
  }
  // Buffer order: inputs, then outputs, then host-op inputs; XNNPACK sees all but the outputs
  // that host ops produce.
  std::vector<int> host_outputs;
  for (const std::size_t i : host_ops) host_outputs.push_back(m.operators()[i].outputs[0]);
  std::vector<ExternalTensor> externals;
  const auto add_external = [&](int tensor, bool is_input) {
    const std::size_t before = impl->buffers.size();
    const std::size_t b = impl->buffer_for(tensor);
    const bool from_host =
        std::find(host_outputs.begin(), host_outputs.end(), tensor) != host_outputs.end();
    if (b == before && !from_host) externals.push_back({tensor, impl->buffers[b].data(), is_input});
    return b;
  };
  for (const int t : m.inputs()) impl->input_buffer.push_back(add_external(t, true));
  for (const int t : m.outputs()) {
    if (m.tensor(t).constant) {
      return Status::error("model output '" + m.tensor(t).name + "' is a constant");
    }
    impl->output_buffer.push_back(add_external(t, false));
  }
  for (const std::size_t i : host_ops) {
    const tflite::Operator& op = m.operators()[i];
    for (const int in : op.inputs) add_external(in, false);
  }
  if (options.record_activations) {
    for (const tflite::Operator& op : m.operators()) add_external(op.outputs[0], false);
  }
  // Buffers are all created now, so their data pointers are final.
  for (const std::size_t i : host_ops) {
    const tflite::Operator& op = m.operators()[i];
    const tflite::Tensor& out = m.tensor(op.outputs[0]);
    const int axis = op.options.axis < 0 ? op.options.axis + out.rank() : op.options.axis;
    HostConcat c;
    c.out = impl->data_of(op.outputs[0]);
    for (int d = 0; d < axis; ++d) c.outer *= static_cast<std::size_t>(out.dim(d));
    for (const int in : op.inputs) {
      const tflite::Tensor& t = m.tensor(in);
      c.parts.push_back({impl->data_of(in), t.elements() / c.outer});
    }
    impl->concats.push_back(std::move(c));
  }
  const GraphPrecision precision{options.precision, options.int8_ranges};
  if (Status s = impl->graph.build(m, externals, host_ops, options.threads, precision); !s) {
    return s;
  }
  impl_ = std::move(impl);
  return Status::ok();
}

std::size_t Interpreter::input_count() const {
  return impl_ ? impl_->input_buffer.size() : 0;
}
std::size_t Interpreter::output_count() const {
  return impl_ ? impl_->output_buffer.size() : 0;
}

std::span<float> Interpreter::input(std::size_t i) {
  if (!impl_ || i >= impl_->input_buffer.size()) return {};
  std::vector<float>& b = impl_->buffers[impl_->input_buffer[i]];
  return {b.data(), b.size() - kPadFloats};
}

std::span<const float> Interpreter::output(std::size_t i) const {
  if (!impl_ || i >= impl_->output_buffer.size()) return {};
  const std::vector<float>& b = impl_->buffers[impl_->output_buffer[i]];
  return {b.data(), b.size() - kPadFloats};
}

const tflite::Tensor& Interpreter::input_tensor(std::size_t i) const {
  return impl_->model.tensor(impl_->model.inputs().at(i));
}

const tflite::Tensor& Interpreter::output_tensor(std::size_t i) const {
  return impl_->model.tensor(impl_->model.outputs().at(i));
}

std::span<const float> Interpreter::activation(int tensor) const {
  if (!impl_) return {};
  const auto& bt = impl_->buffer_tensor;
  const auto it = std::find(bt.begin(), bt.end(), tensor);
  if (it == bt.end()) return {};
  const std::vector<float>& b = impl_->buffers[static_cast<std::size_t>(it - bt.begin())];
  return {b.data(), b.size() - kPadFloats};
}

int Interpreter::find_output(std::string_view name) const {
  for (std::size_t i = 0; i < output_count(); ++i) {
    if (output_tensor(i).name == name) return static_cast<int>(i);
  }
  return -1;
}

const tflite::Model& Interpreter::model() const {
  return impl_->model;
}

InvokeStatus Interpreter::invoke() noexcept {
  if (!impl_) return InvokeStatus::kNotLoaded;
  if (!impl_->graph.invoke()) return InvokeStatus::kBackendFailed;
  for (const HostConcat& c : impl_->concats) {
    float* out = c.out;
    for (std::size_t o = 0; o < c.outer; ++o) {
      for (const HostConcat::Part& p : c.parts) {
        std::memcpy(out, p.data + o * p.chunk, p.chunk * sizeof(float));
        out += p.chunk;
      }
    }
  }
  return InvokeStatus::kOk;
}

}  // namespace ace::hand
