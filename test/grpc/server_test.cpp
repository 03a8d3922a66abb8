// The server end to end over loopback TCP with a C++ client built from the generated stubs:
// the stream's content and frames, several clients, holds, shutdown, binding, and the control
// service in front of a handler.

#include <chrono>
#include <memory>
#include <thread>

#include "pipeline/grpc/server.hpp"
#include "test/grpc/grpc_env.hpp"

#ifdef ACE_HAVE_GRPC
#include <grpcpp/grpcpp.h>

#include "pipeline/grpc/proto/ace_control.grpc.pb.h"
#include "pipeline/grpc/proto/handtracking.grpc.pb.h"
#endif

#include <CppUTest/TestHarness.h>

using namespace ace::grpc_stream;

#ifdef ACE_HAVE_GRPC

namespace {

struct Subscription {
  std::unique_ptr<handtracking::HandTrackingService::Stub> stub;
  grpc::ClientContext context;
  std::unique_ptr<grpc::ClientReader<handtracking::HandUpdate>> reader;
};

std::unique_ptr<Subscription> subscribe(const std::string& address) {
  auto s = std::make_unique<Subscription>();
  s->stub = handtracking::HandTrackingService::NewStub(
      grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  s->context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  s->reader = s->stub->StreamHandUpdates(&s->context, handtracking::HandUpdate());
  return s;
}

// Reads until an update whose left wrist (client frame) is at x = n mm.
bool read_until(Subscription& s, int n, handtracking::HandUpdate& u) {
  while (s.reader->Read(&u)) {
    if (std::abs(u.left_hand().wristmatrix().m03() - 0.001f * static_cast<float>(n)) < 1e-6f) {
      return true;
    }
  }
  return false;
}

// Publishes sample n every 2 ms until `stop`.
class Producer {
 public:
  Producer(HandStreamChannel& channel, bool both) : channel_(channel), both_(both) {
    thread_ = std::thread([this] {
      for (int n = 1; !stop_.load(); ++n) {
        channel_.write(ace::grpc_test::numbered_sample(n, both_));
        last_.store(n);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  ~Producer() {
    stop_.store(true);
    thread_.join();
  }
  int last() const { return last_.load(); }

 private:
  HandStreamChannel& channel_;
  bool both_;
  std::atomic<bool> stop_{false};
  std::atomic<int> last_{0};
  std::thread thread_;
};

ServerOptions ephemeral() {
  ServerOptions o;
  o.port = 0;
  return o;
}

}  // namespace

TEST_GROUP(StreamServer) {
  std::unique_ptr<HandStreamChannel> channel;
  std::unique_ptr<StreamServer> server;
  void setup() override {
    channel = std::make_unique<HandStreamChannel>();
    server = std::make_unique<StreamServer>();
  }
  void teardown() override {
    server.reset();
    channel.reset();
  }
};

TEST(StreamServer, StreamsBothHandsWith25JointsInTheWireFrames) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  CHECK_TRUE(server->port() > 0);
  channel->write(ace::grpc_test::numbered_sample(7, true));
  auto sub = subscribe(server->address());
  handtracking::HandUpdate u;
  CHECK_TRUE(read_until(*sub, 7, u));
  CHECK_EQUAL(25, u.left_hand().skeleton().jointmatrices_size());
  CHECK_EQUAL(25, u.right_hand().skeleton().jointmatrices_size());
  // Wire frame of robot (0.007, 0.3, 0.2): (x, z, -y).
  DOUBLES_EQUAL(0.007, u.left_hand().wristmatrix().m03(), 1e-6);
  DOUBLES_EQUAL(0.2, u.left_hand().wristmatrix().m13(), 1e-6);
  DOUBLES_EQUAL(-0.3, u.left_hand().wristmatrix().m23(), 1e-6);
  DOUBLES_EQUAL(0.3, u.right_hand().wristmatrix().m23(), 1e-6);
  DOUBLES_EQUAL(1.0, u.left_hand().wristmatrix().m33(), 0.0);
  // Joints: identity rotations carrying the position.
  const auto& tip = u.left_hand().skeleton().jointmatrices(9);
  DOUBLES_EQUAL(0.007, tip.m23(), 1e-7);
  DOUBLES_EQUAL(1.0, tip.m00(), 0.0);
  DOUBLES_EQUAL(1.0, tip.m11(), 0.0);
  DOUBLES_EQUAL(0.0, tip.m01(), 0.0);
  DOUBLES_EQUAL(1.5, u.head().m13(), 1e-6);
  sub->context.TryCancel();
}

TEST(StreamServer, EveryClientGetsTheNewestSamples) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  Producer producer(*channel, false);
  auto a = subscribe(server->address());
  auto b = subscribe(server->address());
  handtracking::HandUpdate ua, ub;
  for (int i = 0; i < 20; ++i) {
    CHECK_TRUE(a->reader->Read(&ua));
    CHECK_TRUE(b->reader->Read(&ub));
  }
  // Both are near the producer's newest sample, not replaying a backlog.
  const float newest = 0.001f * static_cast<float>(producer.last());
  CHECK_TRUE(newest - ua.left_hand().wristmatrix().m03() < 0.05f);
  CHECK_TRUE(newest - ub.left_hand().wristmatrix().m03() < 0.05f);
  CHECK_TRUE(server->counters().clients_total >= 2);
  a->context.TryCancel();
  b->context.TryCancel();
}

TEST(StreamServer, AnInvalidSlotHoldsWhatItSentLast) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  channel->write(ace::grpc_test::numbered_sample(3, true));
  auto sub = subscribe(server->address());
  handtracking::HandUpdate u;
  CHECK_TRUE(read_until(*sub, 3, u));
  auto next = ace::grpc_test::numbered_sample(4, true);
  next.payload.hand[1].valid = false;
  next.payload.hand[1].wrist[3] = 42.0f;  // must not be sent
  channel->write(next);
  CHECK_TRUE(read_until(*sub, 4, u));
  DOUBLES_EQUAL(0.003, u.right_hand().wristmatrix().m03(), 1e-6);
  DOUBLES_EQUAL(0.003, u.right_hand().skeleton().jointmatrices(9).m23(), 1e-7);
  sub->context.TryCancel();
}

TEST(StreamServer, AStalledClientNeverHoldsUpTheProducerOrTheOthers) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  auto stalled = subscribe(server->address());  // never reads
  auto live = subscribe(server->address());
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = 1; n <= 2000; ++n) channel->write(ace::grpc_test::numbered_sample(n));
  const auto write_time = std::chrono::steady_clock::now() - t0;
  CHECK_TRUE(write_time < std::chrono::milliseconds(50));  // 2000 wait-free writes
  handtracking::HandUpdate u;
  CHECK_TRUE(read_until(*live, 2000, u));
  stalled->context.TryCancel();
  live->context.TryCancel();
}

TEST(StreamServer, StopEndsOpenStreamsPromptly) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  channel->write(ace::grpc_test::numbered_sample(1));
  auto sub = subscribe(server->address());
  handtracking::HandUpdate u;
  CHECK_TRUE(sub->reader->Read(&u));
  const auto t0 = std::chrono::steady_clock::now();
  server->stop();
  CHECK_TRUE(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
  CHECK_FALSE(server->running());
  while (sub->reader->Read(&u)) {
  }
  sub->reader->Finish();
}

TEST(StreamServer, ListensOnLoopbackUnlessToldOtherwise) {
  CHECK_EQUAL(std::string("127.0.0.1"), ServerOptions{}.bind);
  CHECK_EQUAL(12345, ServerOptions{}.port);
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  CHECK_EQUAL("127.0.0.1:" + std::to_string(server->port()), server->address());
}

TEST(StreamServer, APortInUseIsAClearError) {
  CHECK_TRUE(server->start(ephemeral(), *channel, nullptr).is_ok());
  HandStreamChannel other_channel;
  StreamServer other;
  ServerOptions o;
  o.port = server->port();
  const ace::Status s = other.start(o, other_channel, nullptr);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("cannot listen") != std::string::npos);
}

#endif  // ACE_HAVE_GRPC

TEST_GROUP(ListenAddress){};

TEST(ListenAddress, AcceptsAddressLiteralsAndBracketsIpv6) {
  std::string a;
  CHECK_TRUE(listen_address("127.0.0.1", 12345, a).is_ok());
  CHECK_EQUAL(std::string("127.0.0.1:12345"), a);
  CHECK_TRUE(listen_address("::1", 80, a).is_ok());
  CHECK_EQUAL(std::string("[::1]:80"), a);
  CHECK_TRUE(listen_address("0.0.0.0", 0, a).is_ok());
  CHECK_EQUAL(std::string("0.0.0.0:0"), a);
}

TEST(ListenAddress, RejectsNamesAndBadPorts) {
  std::string a;
  CHECK_FALSE(listen_address("example.com", 1, a).is_ok());
  CHECK_FALSE(listen_address("127.0.0.1:5", 1, a).is_ok());
  CHECK_FALSE(listen_address("127.0.0.1", 70000, a).is_ok());
}

TEST(ListenAddress, WithoutGrpcStartFailsClearly) {
  if (grpc_available()) return;
  HandStreamChannel channel;
  StreamServer server;
  const ace::Status s = server.start(ServerOptions{}, channel, nullptr);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("no gRPC") != std::string::npos);
}
