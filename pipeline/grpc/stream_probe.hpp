#pragma once
// Measures the hand-tracking stream through a real client on this machine: one-way latency
// (sample written into the channel -> message read by the client, one sample in flight at a
// time) and the message rate a client receives while the producer writes at a given rate.
// Used by `ace stream --probe`; the numbers in docs/grpc.md come from it.

#include <cstddef>
#include <cstdint>

#include "firmware_like/status.hpp"
#include "pipeline/grpc/hand_sample.hpp"

namespace ace::grpc_stream {

struct ProbeOptions {
  int latency_samples = 300;
  double rate_hz = 30.0;  // producer rate for the rate phase; <= 0: as fast as possible
  double rate_seconds = 3.0;
};

struct ProbeResult {
  double latency_p50_us = 0, latency_p99_us = 0, latency_max_us = 0;
  double produced_hz = 0;  // samples written per second in the rate phase
  double received_hz = 0;  // messages the client read per second
  std::size_t message_bytes = 0;
};

// The server must be running and its channel's writer must be idle: the probe writes.
Status probe_stream(const std::string& address, HandStreamChannel& channel,
                    const ProbeOptions& options, ProbeResult& result);

}  // namespace ace::grpc_stream
