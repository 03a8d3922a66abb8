#include "pipeline/hand/tflite_model.hpp"

#include <cstring>
#include <fstream>
#include <utility>

#include "pipeline/hand/flatbuffer.hpp"
#include "pipeline/hand/half.hpp"
#include "pipeline/hand/tflite_options.hpp"

namespace ace::hand::tflite {
namespace {

namespace f = field;

std::size_t element_bytes(TensorType type) {
  switch (type) {
    case TensorType::kFloat32:
    case TensorType::kInt32:
      return 4;
    case TensorType::kFloat16:
    case TensorType::kInt16:
      return 2;
    case TensorType::kUint8:
    case TensorType::kInt8:
    case TensorType::kBool:
      return 1;
    case TensorType::kInt64:
    case TensorType::kFloat64:
    case TensorType::kComplex64:
      return 8;
    default:
      return 0;
  }
}

std::string tensor_where(std::size_t i, const std::string& name) {
  return "tensor " + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
}

// Reads a vector of tensor indices, each in [lowest, count).
std::vector<int> read_indices(fb::Reader& r, const fb::Table& t, int index, int lowest,
                              std::size_t count, const std::string& where) {
  const fb::Vector v = r.vector(t, index, 4, where.c_str());
  std::vector<int> out;
  if (r.failed()) return out;
  out.reserve(v.size);
  for (std::uint32_t i = 0; i < v.size && !r.failed(); ++i) {
    const std::int32_t value = r.i32_at(v, i, where.c_str());
    if (value < lowest || static_cast<std::int64_t>(value) >= static_cast<std::int64_t>(count)) {
      r.fail(where + ": tensor index " + std::to_string(value) + " is out of range (" +
             std::to_string(count) + " tensors)");
      break;
    }
    out.push_back(value);
  }
  return out;
}

void fill_constant(Tensor& t, std::span<const std::uint8_t> data) {
  const std::size_t n = t.elements();
  if (t.type == TensorType::kFloat32) {
    t.f32.resize(n);
    std::memcpy(t.f32.data(), data.data(), n * 4);
  } else if (t.type == TensorType::kFloat16) {
    t.f32.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t h;
      std::memcpy(&h, data.data() + 2 * i, 2);
      t.f32[i] = half_to_float(h);
    }
  } else {
    t.i32.resize(n);
    std::memcpy(t.i32.data(), data.data(), n * 4);
  }
  t.constant = true;
}

Tensor read_tensor(fb::Reader& r, const fb::Table& tt, std::size_t i, const fb::Vector& buffers) {
  Tensor t;
  t.name = r.string(tt, f::tensor::kName, "tensor name");
  const std::string where = tensor_where(i, t.name);
  const fb::Vector shape = r.vector(tt, f::tensor::kShape, 4, where.c_str());
  if (r.failed()) return t;
  if (shape.size > kMaxRank) {
    r.fail(where + ": rank " + std::to_string(shape.size) + " exceeds " + std::to_string(kMaxRank));
    return t;
  }
  std::size_t elements = 1;
  for (std::uint32_t d = 0; d < shape.size; ++d) {
    const std::int32_t dim = r.i32_at(shape, d, where.c_str());
    if (dim < 1 || static_cast<std::size_t>(dim) > kMaxTensorElements ||
        elements * static_cast<std::size_t>(dim) > kMaxTensorElements) {
      r.fail(where + ": dimension " + std::to_string(d) + " is " + std::to_string(dim) +
             (dim < 1 ? " (dynamic or empty shapes are not supported)" : ", tensor too large"));
      return t;
    }
    elements *= static_cast<std::size_t>(dim);
    t.shape.push_back(dim);
  }
  const std::uint8_t type = r.u8(tt, f::tensor::kType, 0, where.c_str());
  t.type = static_cast<TensorType>(type);
  if (r.failed()) return t;
  if (element_bytes(t.type) == 0) {
    r.fail(where + ": unknown tensor type " + std::to_string(type));
    return t;
  }
  const fb::Table quant = r.table(tt, f::tensor::kQuantization, where.c_str());
  if (quant.present && r.vector(quant, 2, 4, "quantization scale").size != 0 && !r.failed()) {
    r.fail(where + ": quantized tensors are not supported");
    return t;
  }
  if (r.table(tt, f::tensor::kSparsity, where.c_str()).present && !r.failed()) {
    r.fail(where + ": sparse tensors are not supported");
    return t;
  }

  const std::uint32_t buffer = r.u32(tt, f::tensor::kBuffer, 0, where.c_str());
  if (r.failed()) return t;
  if (buffer >= buffers.size) {
    r.fail(where + ": buffer index " + std::to_string(buffer) + " is out of range (" +
           std::to_string(buffers.size) + " buffers)");
    return t;
  }
  const fb::Table bt = r.table_at(buffers, buffer, "buffer");
  const fb::Vector data = r.vector(bt, f::buffer::kData, 1, "buffer data");
  if (r.u64(bt, f::buffer::kOffset, 0, "buffer offset") > 1 && !r.failed()) {
    r.fail(where + ": data stored outside the flatbuffer is not supported");
  }
  if (r.failed() || data.size == 0) return t;
  if (t.type != TensorType::kFloat32 && t.type != TensorType::kFloat16 &&
      t.type != TensorType::kInt32) {
    r.fail(where + ": constant tensors of type " + type_name(t.type) + " are not supported");
    return t;
  }
  const std::size_t expected = elements * element_bytes(t.type);
  if (data.size != expected) {
    r.fail(where + ": buffer holds " + std::to_string(data.size) + " bytes, shape needs " +
           std::to_string(expected));
    return t;
  }
  fill_constant(t, r.bytes_of(data));
  return t;
}

}  // namespace

std::size_t Tensor::elements() const {
  std::size_t n = 1;
  for (const std::int32_t d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

Status Model::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Status::error("cannot open model file '" + path + "'");
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uint64_t>(size) > kMaxFileBytes) {
    return Status::error("model file '" + path + "' is larger than " +
                         std::to_string(kMaxFileBytes >> 20) + " MiB");
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    return Status::error("cannot read model file '" + path + "'");
  }
  return parse(bytes).context("model '" + path + "'");
}

Status Model::parse(std::span<const std::uint8_t> bytes) {
  *this = Model();
  fb::Reader r(bytes);
  const fb::Table root = r.root(kFileIdentifier);
  const std::uint32_t version = r.u32(root, f::model::kVersion, 0, "model version");
  if (!r.failed() && version != kSchemaVersion) {
    r.fail("schema version " + std::to_string(version) + ", expected " +
           std::to_string(kSchemaVersion));
  }
  description_ = r.string(root, f::model::kDescription, "model description");

  const fb::Vector codes = r.vector(root, f::model::kOperatorCodes, 4, "operator codes");
  std::vector<BuiltinOp> code_of;
  std::vector<std::string> custom_of;
  for (std::uint32_t i = 0; i < codes.size && !r.failed(); ++i) {
    const fb::Table ct = r.table_at(codes, i, "operator code");
    // Codes above 127 live in builtin_code; older files only fill the deprecated byte.
    const auto deprecated = static_cast<std::int8_t>(
        r.u8(ct, f::operator_code::kDeprecatedBuiltinCode, 0, "operator code"));
    const std::int32_t builtin = r.i32(ct, f::operator_code::kBuiltinCode, 0, "operator code");
    code_of.push_back(static_cast<BuiltinOp>(builtin > deprecated ? builtin : deprecated));
    custom_of.push_back(r.string(ct, f::operator_code::kCustomCode, "custom code"));
  }

  const fb::Vector subgraphs = r.vector(root, f::model::kSubgraphs, 4, "subgraphs");
  if (!r.failed() && subgraphs.size != 1) {
    r.fail("the model has " + std::to_string(subgraphs.size) +
           " subgraphs; exactly one is supported");
  }
  const fb::Vector buffers = r.vector(root, f::model::kBuffers, 4, "buffers");
  const fb::Table sg = r.table_at(subgraphs, 0, "subgraph");
  if (r.failed()) return Status::error(r.error());

  const fb::Vector tensors = r.vector(sg, f::subgraph::kTensors, 4, "tensors");
  for (std::uint32_t i = 0; i < tensors.size && !r.failed(); ++i) {
    const fb::Table tt = r.table_at(tensors, i, "tensor");
    tensors_.push_back(read_tensor(r, tt, i, buffers));
  }
  inputs_ = read_indices(r, sg, f::subgraph::kInputs, 0, tensors_.size(), "subgraph inputs");
  outputs_ = read_indices(r, sg, f::subgraph::kOutputs, 0, tensors_.size(), "subgraph outputs");
  if (!r.failed() && (inputs_.empty() || outputs_.empty())) {
    r.fail("the subgraph has no inputs or no outputs");
  }

  const fb::Vector ops = r.vector(sg, f::subgraph::kOperators, 4, "operators");
  for (std::uint32_t i = 0; i < ops.size && !r.failed(); ++i) {
    const fb::Table ot = r.table_at(ops, i, "operator");
    const std::uint32_t opcode = r.u32(ot, f::op::kOpcodeIndex, 0, "opcode index");
    if (r.failed()) break;
    std::string where = "operator " + std::to_string(i);
    if (opcode >= code_of.size()) {
      r.fail(where + ": opcode index " + std::to_string(opcode) + " is out of range (" +
             std::to_string(code_of.size()) + " codes)");
      break;
    }
    Operator op;
    op.code = code_of[opcode];
    op.custom_code = custom_of[opcode];
    where += " (" + std::string(op_name(op.code)) + ")";
    op.inputs = read_indices(r, ot, f::op::kInputs, -1, tensors_.size(), where + " inputs");
    op.outputs = read_indices(r, ot, f::op::kOutputs, 0, tensors_.size(), where + " outputs");
    read_options(r, ot, op, where);
    operators_.push_back(std::move(op));
  }
  if (r.failed()) {
    const std::string message = r.error();
    *this = Model();
    return Status::error(message);
  }
  if (Status s = check_dataflow(); !s) {
    *this = Model();
    return s;
  }
  fold_constant_dequantize();
  release_unused_constants();
  return Status::ok();
}

// Every tensor an operator reads must be constant, a model input or written by an earlier
// operator; every tensor is written at most once. Interpreters can then run operators in file
// order without any scheduling.
Status Model::check_dataflow() const {
  std::vector<char> ready(tensors_.size(), 0);
  for (std::size_t i = 0; i < tensors_.size(); ++i) ready[i] = tensors_[i].constant;
  for (const int in : inputs_) {
    if (tensors_[static_cast<std::size_t>(in)].constant) {
      return Status::error(tensor_where(static_cast<std::size_t>(in), tensor(in).name) +
                           " is a model input but has constant data");
    }
    ready[static_cast<std::size_t>(in)] = 1;
  }
  for (std::size_t i = 0; i < operators_.size(); ++i) {
    const Operator& op = operators_[i];
    const std::string where = "operator " + std::to_string(i) + " (" + op_name(op.code) + ")";
    for (const int in : op.inputs) {
      if (in >= 0 && !ready[static_cast<std::size_t>(in)]) {
        return Status::error(where + " reads " +
                             tensor_where(static_cast<std::size_t>(in), tensor(in).name) +
                             " before anything writes it");
      }
    }
    for (const int out : op.outputs) {
      if (ready[static_cast<std::size_t>(out)]) {
        return Status::error(where + " writes " +
                             tensor_where(static_cast<std::size_t>(out), tensor(out).name) +
                             ", which is already constant, an input or written before");
      }
      ready[static_cast<std::size_t>(out)] = 1;
    }
  }
  for (const int out : outputs_) {
    if (!ready[static_cast<std::size_t>(out)]) {
      return Status::error("model output " +
                           tensor_where(static_cast<std::size_t>(out), tensor(out).name) +
                           " is never written");
    }
  }
  return Status::ok();
}

void Model::fold_constant_dequantize() {
  std::vector<Operator> kept;
  kept.reserve(operators_.size());
  for (Operator& op : operators_) {
    if (op.code == BuiltinOp::kDequantize && op.inputs.size() == 1 && op.outputs.size() == 1 &&
        op.inputs[0] >= 0) {
      const Tensor& in = tensors_[static_cast<std::size_t>(op.inputs[0])];
      Tensor& out = tensors_[static_cast<std::size_t>(op.outputs[0])];
      if (in.constant && !in.f32.empty() && out.type == TensorType::kFloat32 &&
          out.elements() == in.elements()) {
        out.f32 = in.f32;
        out.constant = true;
        ++folded_dequantize_ops_;
        continue;
      }
    }
    kept.push_back(std::move(op));
  }
  operators_ = std::move(kept);
}

void Model::release_unused_constants() {
  std::vector<char> used(tensors_.size(), 0);
  for (const Operator& op : operators_) {
    for (const int in : op.inputs) {
      if (in >= 0) used[static_cast<std::size_t>(in)] = 1;
    }
  }
  for (const int out : outputs_) used[static_cast<std::size_t>(out)] = 1;
  for (std::size_t i = 0; i < tensors_.size(); ++i) {
    if (!used[i] && tensors_[i].constant) {
      std::vector<float>().swap(tensors_[i].f32);
      std::vector<std::int32_t>().swap(tensors_[i].i32);
    }
  }
}

}  // namespace ace::hand::tflite
