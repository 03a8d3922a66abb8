#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand::tflite {

const char* op_name(BuiltinOp code) {
  switch (code) {
    case BuiltinOp::kAdd:
      return "ADD";
    case BuiltinOp::kAveragePool2d:
      return "AVERAGE_POOL_2D";
    case BuiltinOp::kConcatenation:
      return "CONCATENATION";
    case BuiltinOp::kConv2d:
      return "CONV_2D";
    case BuiltinOp::kDepthwiseConv2d:
      return "DEPTHWISE_CONV_2D";
    case BuiltinOp::kDequantize:
      return "DEQUANTIZE";
    case BuiltinOp::kFullyConnected:
      return "FULLY_CONNECTED";
    case BuiltinOp::kLogistic:
      return "LOGISTIC";
    case BuiltinOp::kMaxPool2d:
      return "MAX_POOL_2D";
    case BuiltinOp::kMul:
      return "MUL";
    case BuiltinOp::kRelu:
      return "RELU";
    case BuiltinOp::kRelu6:
      return "RELU6";
    case BuiltinOp::kReshape:
      return "RESHAPE";
    case BuiltinOp::kResizeBilinear:
      return "RESIZE_BILINEAR";
    case BuiltinOp::kPad:
      return "PAD";
    case BuiltinOp::kMean:
      return "MEAN";
    case BuiltinOp::kPrelu:
      return "PRELU";
  }
  return static_cast<std::int32_t>(code) == 32 ? "CUSTOM" : "builtin operator";
}

const char* type_name(TensorType type) {
  switch (type) {
    case TensorType::kFloat32:
      return "FLOAT32";
    case TensorType::kFloat16:
      return "FLOAT16";
    case TensorType::kInt32:
      return "INT32";
    case TensorType::kUint8:
      return "UINT8";
    case TensorType::kInt64:
      return "INT64";
    case TensorType::kString:
      return "STRING";
    case TensorType::kBool:
      return "BOOL";
    case TensorType::kInt16:
      return "INT16";
    case TensorType::kComplex64:
      return "COMPLEX64";
    case TensorType::kInt8:
      return "INT8";
    case TensorType::kFloat64:
      return "FLOAT64";
  }
  return "unknown";
}

}  // namespace ace::hand::tflite
