#pragma once
// What the hand-tracking stream publishes: per robot arm the wrist target and the 25-joint
// skeleton, already in the frames the Vision-Pro protocol carries (docs/grpc.md). The producer
// (control loop, `ace stream`) writes it into a HandStreamChannel; the server's own thread reads
// the newest value, so the producer never waits for a client.

#include <array>
#include <cstdint>

#include "firmware_like/latest_value.hpp"
#include "firmware_like/message.hpp"

namespace ace::grpc_stream {

inline constexpr int kSkeletonJoints = 25;

struct StreamedHand {
  bool valid = false;             // false: the slot repeats its previous content (hold)
  std::array<float, 16> wrist{};  // row-major 4x4, the wire frame (wire_wrist())
  std::array<std::array<float, 3>, kSkeletonJoints> joints{};  // wrist-local [m]
};

struct HandStreamSample {
  StreamedHand hand[2];  // robot left, robot right
};

using HandStreamMsg = Stamped<HandStreamSample>;
using HandStreamChannel = LatestValue<HandStreamMsg>;

}  // namespace ace::grpc_stream
