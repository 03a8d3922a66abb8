#pragma once
// The second inference backend: the same TFLite model rebuilt layer by layer as an OpenCV dnn
// network (OpenCV 4.6, CPU). It is 3-5x slower than XNNPACK and allocates while running, so
// it is not for the tracker; tests use it to cross-check the XNNPACK backend with code that
// shares nothing with it but the parsed model.
//
// Mapping: CONV_2D/DEPTHWISE_CONV_2D -> Convolution (filters OHWI / [1,kh,kw,C] reordered to
// OIHW; depthwise as group = C), fused RELU/RELU6/RELU_N1_TO_1 -> ReLU/ReLU6 layers, ADD ->
// Eltwise sum, MAX_POOL_2D -> Pooling max, MEAN -> global average Pooling, FULLY_CONNECTED ->
// InnerProduct, LOGISTIC -> Sigmoid, PRELU -> PReLU, PAD -> Padding, RESIZE_BILINEAR -> Resize.
// OpenCV's Convolution refuses asymmetric padding, so TF-SAME convolutions whose padding is
// uneven get an explicit Padding layer in front. The network is NCHW: inputs and outputs are
// converted from and to TFLite's NHWC here; RESHAPE and CONCATENATION (which only assemble the
// palm model's outputs) run on the host in NHWC order.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand {

class OpencvNet {
 public:
  OpencvNet();
  ~OpencvNet();
  OpencvNet(const OpencvNet&) = delete;
  OpencvNet& operator=(const OpencvNet&) = delete;

  // False in builds without OpenCV dnn: build() then fails with a message.
  static bool available();

  // Checks the model (check_model) and builds the network. The model must outlive this object.
  Status build(const tflite::Model& model);

  // The model input in TFLite layout (NHWC), to fill before run().
  std::span<float> input(std::size_t i = 0);
  Status run();
  // Output i of the model in TFLite layout, valid after run().
  std::span<const float> output(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ace::hand
