#pragma once
// Stream samples to HandUpdate messages. A message always carries both hands, 25 joints each;
// a slot whose sample is not valid keeps what the message last held (the client sees a hold).

#ifdef ACE_HAVE_GRPC

#include "pipeline/grpc/hand_sample.hpp"
#include "pipeline/grpc/proto/handtracking.pb.h"

namespace ace::grpc_stream {

// An update with identity wrists and head, all joints at the origin.
void init_update(handtracking::HandUpdate& update);
void apply_sample(const HandStreamSample& sample, handtracking::HandUpdate& update);

void to_matrix(const std::array<float, 16>& m, handtracking::Matrix4x4& out);
std::array<float, 16> from_matrix(const handtracking::Matrix4x4& m);

}  // namespace ace::grpc_stream

#endif
