#pragma once
// Runs a TFLite model from the hand pipeline on XNNPACK.
//
// load() reads and checks the model, builds the XNNPACK runtime and allocates every buffer.
// invoke() then only computes: it allocates nothing, never blocks and takes bounded time.
// Inputs and outputs are float32 spans in the model's own layout (NHWC for images).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "firmware_like/status.hpp"
#include "pipeline/hand/precision.hpp"
#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand {

enum class InvokeStatus : std::uint8_t { kOk, kNotLoaded, kBackendFailed };

struct InterpreterOptions {
  int threads = 1;  // 1 runs on the caller's thread with no thread pool
  // kInt8 needs `int8_ranges` (activation ranges by tensor name, pipeline/hand/int8_ranges.hpp).
  Precision precision = Precision::kFp32;
  std::span<const TensorRange> int8_ranges{};
  // Keeps every operator's output in a buffer of its own, readable with activation(): for
  // calibrating int8 ranges, slower than a normal run.
  bool record_activations = false;
};

class Interpreter {
 public:
  Interpreter();
  ~Interpreter();
  Interpreter(Interpreter&&) noexcept;
  Interpreter& operator=(Interpreter&&) noexcept;

  // False in builds without XNNPACK (cross builds for now): load() then always fails.
  static bool backend_available();

  Status load(const std::string& path, InterpreterOptions options = {});
  Status load(tflite::Model model, InterpreterOptions options = {});
  bool loaded() const { return impl_ != nullptr; }

  std::size_t input_count() const;
  std::size_t output_count() const;
  std::span<float> input(std::size_t i = 0);
  std::span<const float> output(std::size_t i) const;
  const tflite::Tensor& input_tensor(std::size_t i = 0) const;  // name and shape
  const tflite::Tensor& output_tensor(std::size_t i) const;
  // Tensor `tensor`'s values after the last invoke(), when loaded with record_activations (or
  // when it is an input or output); empty otherwise.
  std::span<const float> activation(int tensor) const;
  // Position of the output called `name` among the outputs, or -1.
  int find_output(std::string_view name) const;

  InvokeStatus invoke() noexcept;

  const tflite::Model& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ace::hand
