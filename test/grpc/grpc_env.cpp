#include "test/grpc/grpc_env.hpp"

#include "pipeline/grpc/skeleton_layout.hpp"

namespace ace::grpc_test {

grpc_stream::HandStreamMsg numbered_sample(int n, bool both) {
  grpc_stream::HandStreamMsg m{};
  m.header.seq = static_cast<std::uint64_t>(n);
  for (int h = 0; h < (both ? 2 : 1); ++h) {
    mapping::Pose pose;
    pose.position = Eigen::Vector3d(0.001 * n, h == 0 ? 0.3 : -0.3, 0.2);
    auto& slot = m.payload.hand[h];
    slot.valid = true;
    grpc_stream::wire_wrist(pose, slot.wrist);
    slot.joints[9] = {0.0f, 0.0f, 0.001f * static_cast<float>(n)};
  }
  return m;
}

}  // namespace ace::grpc_test
