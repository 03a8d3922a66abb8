#pragma once
// The arithmetic the landmark model runs in (docs/hand-tracking.md, "Precision"):
// - fp32: the model's own weights in float32 (the default, the accuracy reference);
// - fp16: XNNPACK's IEEE half-precision inference, where this XNNPACK and CPU support it;
// - int8: post-training static quantization: per-channel int8 weights from the model's
//   weights and per-tensor int8 activations from ranges calibrated on the reference video
//   (pipeline/hand/int8_ranges.cpp), only for the stock MediaPipe models.

#include <cstdint>
#include <optional>
#include <string_view>

namespace ace::hand {

enum class Precision : std::uint8_t { kFp32, kFp16, kInt8 };

inline const char* precision_name(Precision p) {
  switch (p) {
    case Precision::kFp16:
      return "fp16";
    case Precision::kInt8:
      return "int8";
    case Precision::kFp32:
      break;
  }
  return "fp32";
}

// "fp32", "fp16" or "int8"; anything else is empty.
inline std::optional<Precision> parse_precision(std::string_view text) {
  for (Precision p : {Precision::kFp32, Precision::kFp16, Precision::kInt8}) {
    if (text == precision_name(p)) return p;
  }
  return std::nullopt;
}

// Calibrated value range of one activation tensor, by its name in the model file.
struct TensorRange {
  const char* tensor;
  float lo;
  float hi;
};

}  // namespace ace::hand
