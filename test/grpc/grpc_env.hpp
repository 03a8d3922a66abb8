#pragma once
// Shared by the gRPC suites: a producer that publishes numbered samples and helpers to open
// client channels to a StreamServer.

#include <memory>
#include <string>

#include "pipeline/grpc/hand_sample.hpp"

namespace ace::grpc_test {

// Sample n: left wrist at x = n mm (robot frame), right hand invalid unless `both`; index tip of
// the left hand at z = n mm.
grpc_stream::HandStreamMsg numbered_sample(int n, bool both = false);

}  // namespace ace::grpc_test
