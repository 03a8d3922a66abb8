#pragma once
// Shape and attribute checks for the operators the hand models use.
//
// A backend calls check_operator() before mapping an operator, so its kernels only ever see
// operators whose tensor shapes agree with the TFLite definition of that operator.

#include "firmware_like/status.hpp"
#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand {

struct Window2d {
  int kernel_h = 1, kernel_w = 1;
  int stride_h = 1, stride_w = 1;
  int dilation_h = 1, dilation_w = 1;
  int pad_top = 0, pad_bottom = 0, pad_left = 0, pad_right = 0;
  int out_h = 0, out_w = 0;
};

// TensorFlow's output size and padding: SAME gives ceil(in / stride) with the odd padding
// row/column at the bottom/right; VALID gives no padding. Returns false when no output fits.
bool tf_window(tflite::Padding padding, int in_h, int in_w, Window2d& w);

// The window of a convolution or pooling operator (from its filter tensor or pool options).
Window2d operator_window(const tflite::Model& model, const tflite::Operator& op);

// Output clamp of a fused activation; false for activations that are not a clamp.
bool activation_range(tflite::Activation activation, float& lo, float& hi);

// True when the operator is one of those check_operator() knows.
bool supported_operator(tflite::BuiltinOp code);

Status check_operator(const tflite::Model& model, std::size_t index);
Status check_model(const tflite::Model& model);

}  // namespace ace::hand
