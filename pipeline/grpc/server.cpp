#include "pipeline/grpc/server.hpp"

#include "firmware_like/thread_plan.hpp"

#include <atomic>
#include <thread>

#ifdef ACE_HAVE_GRPC
#include <grpcpp/grpcpp.h>

#include "pipeline/grpc/sample_hub.hpp"
#include "pipeline/grpc/services.hpp"
#endif

namespace ace::grpc_stream {

namespace {

// What a client on this machine dials for a server bound to `bind`.
std::string dial_host(const std::string& bind) {
  if (bind == "0.0.0.0") return "127.0.0.1";
  if (bind == "::") return "::1";
  return bind;
}

}  // namespace

#ifdef ACE_HAVE_GRPC

bool grpc_available() noexcept {
  return true;
}

struct StreamServer::Impl {
  ServerOptions options;
  HandStreamChannel* channel = nullptr;
  SampleHub hub;
  StreamStats stats;
  std::atomic<bool> quit{false};
  std::atomic<std::uint64_t> samples{0};
  std::unique_ptr<HandTrackingServiceImpl> hand_service;
  std::unique_ptr<ControlServiceImpl> control_service;
  std::unique_ptr<::grpc::Server> server;
  std::thread pump;
  int port = 0;

  // The channel's only reader: takes the newest sample each poll period.
  void pump_main() {
    HandStreamMsg msg{};
    while (!quit.load(std::memory_order_acquire)) {
      if (channel->read_new(msg)) {
        hub.publish(msg);
        samples.fetch_add(1, std::memory_order_relaxed);
      }
      std::this_thread::sleep_for(std::chrono::nanoseconds(options.poll_period));
    }
  }
};

StreamServer::StreamServer() : impl_(std::make_unique<Impl>()) {}

StreamServer::~StreamServer() {
  stop();
}

Status StreamServer::start(const ServerOptions& options, HandStreamChannel& channel,
                           ControlHandler* control) {
  if (running()) return Status::error("gRPC server: already running");
  std::string address;
  if (Status s = listen_address(options.bind, options.port, address); !s) {
    return std::move(s).context("gRPC server");
  }
  if (options.poll_period <= 0) return Status::error("gRPC server: poll period must be > 0");
  if (!(options.max_rate_hz >= 0) || options.max_rate_hz > 1e6) {
    return Status::error("gRPC server: the stream rate cap must be 0 (none) or a rate in Hz");
  }
  if (options.max_streams < 1) {
    return Status::error("gRPC server: at least one hand-tracking stream must be allowed");
  }
  impl_ = std::make_unique<Impl>();
  Impl& m = *impl_;
  m.options = options;
  m.channel = &channel;
  StreamLimits limits;
  limits.max_rate_hz = options.max_rate_hz;
  limits.max_streams = options.max_streams;
  m.hand_service = std::make_unique<HandTrackingServiceImpl>(m.hub, m.stats, limits, m.quit);
  m.control_service = std::make_unique<ControlServiceImpl>(control);
  ::grpc::ServerBuilder builder;
  // gRPC sets SO_REUSEPORT by default: a second server on the same port would then share the
  // clients silently instead of failing.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(address, ::grpc::InsecureServerCredentials(), &m.port);
  builder.RegisterService(m.hand_service.get());
  builder.RegisterService(m.control_service.get());
  m.server = builder.BuildAndStart();
  if (!m.server || m.port == 0) {
    m.server.reset();
    return Status::error("gRPC server: cannot listen on " + address +
                         " (address in use, or not an address of this machine)");
  }
  m.pump = std::thread([&m] {
    (void)rt::apply_thread_class(rt::ThreadClass::kService, "grpc");
    m.pump_main();
  });
  return Status::ok();
}

void StreamServer::stop() {
  if (!impl_ || !impl_->server) return;
  Impl& m = *impl_;
  m.quit.store(true, std::memory_order_release);
  m.hub.close();
  m.server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
  m.server->Wait();
  if (m.pump.joinable()) m.pump.join();
  m.server.reset();
}

bool StreamServer::running() const noexcept {
  return impl_ && impl_->server != nullptr;
}

int StreamServer::port() const noexcept {
  return running() ? impl_->port : 0;
}

std::string StreamServer::address() const {
  if (!running()) return {};
  std::string out;
  (void)listen_address(dial_host(impl_->options.bind), impl_->port, out);
  return out;
}

ServerCounters StreamServer::counters() const noexcept {
  ServerCounters c;
  if (!impl_) return c;
  c.samples = impl_->samples.load(std::memory_order_relaxed);
  c.messages = impl_->stats.messages.load(std::memory_order_relaxed);
  c.clients = impl_->stats.clients.load(std::memory_order_relaxed);
  c.clients_total = impl_->stats.clients_total.load(std::memory_order_relaxed);
  c.refused = impl_->stats.refused.load(std::memory_order_relaxed);
  // The open count includes a refused stream for the moment it takes to refuse it.
  return c;
}

#else  // no gRPC in this build

bool grpc_available() noexcept {
  return false;
}

struct StreamServer::Impl {};

StreamServer::StreamServer() = default;
StreamServer::~StreamServer() = default;

Status StreamServer::start(const ServerOptions&, HandStreamChannel&, ControlHandler*) {
  return Status::error(
      "gRPC server: this build has no gRPC (host builds need libgrpc++-dev and "
      "protobuf-compiler-grpc; cross builds have none)");
}

void StreamServer::stop() {}
bool StreamServer::running() const noexcept {
  return false;
}
int StreamServer::port() const noexcept {
  return 0;
}
std::string StreamServer::address() const {
  (void)dial_host;
  return {};
}
ServerCounters StreamServer::counters() const noexcept {
  return {};
}

#endif

}  // namespace ace::grpc_stream
