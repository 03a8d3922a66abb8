#pragma once
// The parts of TFLite's schema (tensorflow/lite/schema/schema.fbs, schema version 3) that the
// reader uses: enum values and the field index of every table member read.

#include <cstdint>

namespace ace::hand::tflite {

inline constexpr std::uint32_t kSchemaVersion = 3;
inline constexpr char kFileIdentifier[] = "TFL3";

enum class TensorType : std::uint8_t {
  kFloat32 = 0,
  kFloat16 = 1,
  kInt32 = 2,
  kUint8 = 3,
  kInt64 = 4,
  kString = 5,
  kBool = 6,
  kInt16 = 7,
  kComplex64 = 8,
  kInt8 = 9,
  kFloat64 = 10,
};

enum class BuiltinOp : std::int32_t {
  kAdd = 0,
  kAveragePool2d = 1,
  kConcatenation = 2,
  kConv2d = 3,
  kDepthwiseConv2d = 4,
  kDequantize = 6,
  kFullyConnected = 9,
  kLogistic = 14,
  kMaxPool2d = 17,
  kMul = 18,
  kRelu = 19,
  kRelu6 = 21,
  kReshape = 22,
  kResizeBilinear = 23,
  kPad = 34,
  kMean = 40,
  kPrelu = 54,
};

// BuiltinOptions union member ids.
enum class OptionsType : std::uint8_t {
  kNone = 0,
  kConv2d = 1,
  kDepthwiseConv2d = 2,
  kPool2d = 5,
  kFullyConnected = 8,
  kConcatenation = 10,
  kAdd = 11,
  kResizeBilinear = 15,
  kReshape = 17,
  kMul = 21,
  kPad = 22,
  kReducer = 27,
};

enum class Padding : std::uint8_t { kSame = 0, kValid = 1 };

enum class Activation : std::uint8_t {
  kNone = 0,
  kRelu = 1,
  kReluN1To1 = 2,
  kRelu6 = 3,
  kTanh = 4,
  kSignBit = 5,
};

// Field indices (the vtable slot is 4 + 2 * index).
namespace field {
namespace model {
inline constexpr int kVersion = 0, kOperatorCodes = 1, kSubgraphs = 2, kDescription = 3,
                     kBuffers = 4;
}
namespace operator_code {
inline constexpr int kDeprecatedBuiltinCode = 0, kCustomCode = 1, kBuiltinCode = 3;
}
namespace subgraph {
inline constexpr int kTensors = 0, kInputs = 1, kOutputs = 2, kOperators = 3;
}
namespace tensor {
inline constexpr int kShape = 0, kType = 1, kBuffer = 2, kName = 3, kQuantization = 4,
                     kSparsity = 6;
}
namespace op {
inline constexpr int kOpcodeIndex = 0, kInputs = 1, kOutputs = 2, kOptionsType = 3, kOptions = 4;
}
namespace buffer {
inline constexpr int kData = 0, kOffset = 1, kSize = 2;
}
namespace conv {  // Conv2DOptions
inline constexpr int kPadding = 0, kStrideW = 1, kStrideH = 2, kActivation = 3, kDilationW = 4,
                     kDilationH = 5;
}
namespace depthwise {  // DepthwiseConv2DOptions
inline constexpr int kPadding = 0, kStrideW = 1, kStrideH = 2, kDepthMultiplier = 3,
                     kActivation = 4, kDilationW = 5, kDilationH = 6;
}
namespace pool {  // Pool2DOptions
inline constexpr int kPadding = 0, kStrideW = 1, kStrideH = 2, kFilterW = 3, kFilterH = 4,
                     kActivation = 5;
}
namespace fully_connected {
inline constexpr int kActivation = 0, kWeightsFormat = 1, kKeepNumDims = 2;
}
namespace add {  // AddOptions and MulOptions
inline constexpr int kActivation = 0;
}
namespace concatenation {
inline constexpr int kAxis = 0, kActivation = 1;
}
namespace reducer {
inline constexpr int kKeepDims = 0;
}
namespace resize_bilinear {
inline constexpr int kAlignCorners = 2, kHalfPixelCenters = 3;
}
}  // namespace field

}  // namespace ace::hand::tflite
