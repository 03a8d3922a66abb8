#pragma once
// The one place that talks to XNNPACK: maps a checked TFLite model onto an XNNPACK subgraph
// and owns the runtime made from it.
//
// Every call into XNNPACK is here so that an XNNPACK update (its API moves between snapshots)
// touches one file. Built without XNNPACK, build() fails with a clear message.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/precision.hpp"
#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand {

// A tensor whose memory the caller owns: model inputs, model outputs, and the inputs of the
// CONCATENATION operators that run on the host after the runtime.
struct ExternalTensor {
  int tensor = -1;
  float* data = nullptr;  // padded by kExternalPaddingBytes
  bool is_input = false;
};

// XNNPACK may read (never write) this many bytes past the end of an external buffer.
inline constexpr std::size_t kExternalPaddingBytes = 16;

// kInt8 quantizes CONV_2D, DEPTHWISE_CONV_2D and ADD whose tensors all have a range in
// `ranges` (by tensor name); every other operator runs in fp32, with XNNPACK converts between.
struct GraphPrecision {
  Precision precision = Precision::kFp32;
  std::span<const TensorRange> ranges{};
};

class XnnGraph {
 public:
  XnnGraph();
  ~XnnGraph();
  XnnGraph(const XnnGraph&) = delete;
  XnnGraph& operator=(const XnnGraph&) = delete;

  static bool available();

  // Defines every operator except those listed in `host_ops` (indices into model.operators()),
  // creates the runtime and binds the external buffers once. The model must outlive the graph:
  // XNNPACK keeps pointers to its constant data.
  Status build(const tflite::Model& model, const std::vector<ExternalTensor>& externals,
               const std::vector<std::size_t>& host_ops, int threads,
               const GraphPrecision& precision = {});

  // Runs the runtime on the bound buffers. Allocation-free once built.
  bool invoke() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ace::hand
