#ifdef ACE_HAVE_GRPC

#include "pipeline/grpc/services.hpp"
#include "pipeline/grpc/wire_update.hpp"

namespace ace::grpc_stream {

namespace {

// How often a waiting stream looks at cancellation and shutdown.
constexpr Nanos kWakeCheck = 100 * kNanosPerMilli;

}  // namespace

::grpc::Status HandTrackingServiceImpl::StreamHandUpdates(
    ::grpc::ServerContext* context, const handtracking::HandUpdate* /*request: always empty*/,
    ::grpc::ServerWriter<handtracking::HandUpdate>* writer) {
  stats_.clients.fetch_add(1, std::memory_order_relaxed);
  stats_.clients_total.fetch_add(1, std::memory_order_relaxed);
  handtracking::HandUpdate update;
  init_update(update);
  HandStreamMsg msg{};
  std::uint64_t last = 0;
  while (!quit_.load(std::memory_order_acquire) && !context->IsCancelled()) {
    const std::uint64_t n = hub_.wait_newer(last, msg, kWakeCheck);
    if (n == 0) continue;
    last = n;
    apply_sample(msg.payload, update);
    if (!writer->Write(update)) break;  // the client went away
    stats_.messages.fetch_add(1, std::memory_order_relaxed);
  }
  stats_.clients.fetch_sub(1, std::memory_order_relaxed);
  return ::grpc::Status::OK;
}

}  // namespace ace::grpc_stream

#endif
