#ifdef ACE_HAVE_GRPC

#include "pipeline/grpc/wire_update.hpp"

#include "pipeline/grpc/skeleton_layout.hpp"

namespace ace::grpc_stream {

namespace {

constexpr std::array<float, 16> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

void init_hand(handtracking::Hand& hand) {
  to_matrix(kIdentity, *hand.mutable_wristmatrix());
  auto* joints = hand.mutable_skeleton()->mutable_jointmatrices();
  joints->Clear();
  for (int j = 0; j < kSkeletonJoints; ++j) to_matrix(kIdentity, *joints->Add());
}

void apply_hand(const StreamedHand& s, handtracking::Hand& hand) {
  if (!s.valid) return;
  to_matrix(s.wrist, *hand.mutable_wristmatrix());
  auto* joints = hand.mutable_skeleton()->mutable_jointmatrices();
  for (int j = 0; j < kSkeletonJoints; ++j) {
    handtracking::Matrix4x4& m = *joints->Mutable(j);
    const auto& p = s.joints[static_cast<std::size_t>(j)];
    m.set_m03(p[0]);
    m.set_m13(p[1]);
    m.set_m23(p[2]);
  }
}

}  // namespace

void to_matrix(const std::array<float, 16>& m, handtracking::Matrix4x4& out) {
  out.set_m00(m[0]);
  out.set_m01(m[1]);
  out.set_m02(m[2]);
  out.set_m03(m[3]);
  out.set_m10(m[4]);
  out.set_m11(m[5]);
  out.set_m12(m[6]);
  out.set_m13(m[7]);
  out.set_m20(m[8]);
  out.set_m21(m[9]);
  out.set_m22(m[10]);
  out.set_m23(m[11]);
  out.set_m30(m[12]);
  out.set_m31(m[13]);
  out.set_m32(m[14]);
  out.set_m33(m[15]);
}

std::array<float, 16> from_matrix(const handtracking::Matrix4x4& m) {
  return {m.m00(), m.m01(), m.m02(), m.m03(), m.m10(), m.m11(), m.m12(), m.m13(),
          m.m20(), m.m21(), m.m22(), m.m23(), m.m30(), m.m31(), m.m32(), m.m33()};
}

void init_update(handtracking::HandUpdate& update) {
  init_hand(*update.mutable_left_hand());
  init_hand(*update.mutable_right_hand());
  to_matrix(wire_head(), *update.mutable_head());
}

void apply_sample(const HandStreamSample& sample, handtracking::HandUpdate& update) {
  apply_hand(sample.hand[0], *update.mutable_left_hand());
  apply_hand(sample.hand[1], *update.mutable_right_hand());
}

}  // namespace ace::grpc_stream

#endif
