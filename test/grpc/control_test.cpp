// The control service: each RPC reaches the handler and its answer comes back; with the
// recorder's EpisodeControl behind RecorderControl, an episode started and stopped over gRPC
// is a file on disk.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "pipeline/grpc/recorder_control.hpp"
#include "pipeline/grpc/server.hpp"
#include "test/grpc/fake_control.hpp"

#ifdef ACE_HAVE_GRPC
#include <grpcpp/grpcpp.h>

#include "pipeline/grpc/proto/ace_control.grpc.pb.h"
#endif

#include <CppUTest/TestHarness.h>

#ifdef ACE_HAVE_GRPC

using namespace ace::grpc_stream;
namespace pb = ace::control;

namespace {

std::unique_ptr<pb::AceControl::Stub> control_stub(const StreamServer& server) {
  return pb::AceControl::NewStub(
      grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
}

void deadline(grpc::ClientContext& c) {
  c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
}

pb::StatusReply get_status(pb::AceControl::Stub& stub) {
  grpc::ClientContext c;
  deadline(c);
  pb::StatusReply r;
  CHECK_TRUE(stub.GetStatus(&c, pb::StatusRequest(), &r).ok());
  return r;
}

template <class Call, class Request>
pb::Reply call(Call rpc, const Request& request) {
  grpc::ClientContext c;
  deadline(c);
  pb::Reply r;
  CHECK_TRUE(rpc(&c, request, &r).ok());
  return r;
}

}  // namespace

TEST_GROUP(ControlService) {
  std::unique_ptr<HandStreamChannel> channel;
  std::unique_ptr<StreamServer> server;
  ace::grpc_test::FakeControl handler;
  std::unique_ptr<pb::AceControl::Stub> stub;
  void setup() override {
    channel = std::make_unique<HandStreamChannel>();
    server = std::make_unique<StreamServer>();
    ServerOptions o;
    o.port = 0;
    CHECK_TRUE(server->start(o, *channel, &handler).is_ok());
    stub = control_stub(*server);
  }
  void teardown() override {
    stub.reset();
    server.reset();
  }
};

TEST(ControlService, EveryRequestReachesTheHandlerInOrder) {
  pb::StartRequest start;
  start.set_task("cups");
  start.set_operator_name("ana");
  CHECK_TRUE(call([&](auto* c, auto& q, auto* r) { return stub->StartEpisode(c, q, r); }, start)
                 .accepted());
  pb::MarkRequest mark;
  mark.set_outcome(pb::SUCCESS);
  CHECK_TRUE(
      call([&](auto* c, auto& q, auto* r) { return stub->MarkOutcome(c, q, r); }, mark).accepted());
  CHECK_TRUE(
      call([&](auto* c, auto& q, auto* r) { return stub->StopEpisode(c, q, r); }, pb::Empty())
          .accepted());
  CHECK_TRUE(
      call([&](auto* c, auto& q, auto* r) { return stub->DiscardEpisode(c, q, r); }, pb::Empty())
          .accepted());
  const auto calls = handler.calls();
  CHECK_EQUAL(4u, calls.size());
  CHECK_EQUAL(std::string("start cups ana"), calls[0]);
  CHECK_EQUAL(std::string("mark success"), calls[1]);
  CHECK_EQUAL(std::string("stop"), calls[2]);
  CHECK_EQUAL(std::string("discard"), calls[3]);
}

TEST(ControlService, StatusCarriesTheHandlersState) {
  ControlStatus s;
  s.state = ace::recorder::EpisodeState::Recording;
  s.episode_path = "/data/episode_3.hdf5";
  s.outcome = ace::recorder::Outcome::Failure;
  s.episodes_recorded = 3;
  s.mode = ace::mapping::Mode::mirror;
  s.started = true;
  s.frames_written = 1200;
  s.frames_dropped = 0;
  s.message = "recording";
  handler.set_status(s);
  const pb::StatusReply r = get_status(*stub);
  CHECK_EQUAL(pb::RECORDING, r.state());
  CHECK_EQUAL(std::string("/data/episode_3.hdf5"), r.episode_path());
  CHECK_EQUAL(pb::FAILURE, r.outcome());
  CHECK_EQUAL(3u, r.episodes_recorded());
  CHECK_EQUAL(pb::MIRROR, r.mode());
  CHECK_TRUE(r.started());
  CHECK_EQUAL(1200u, r.frames_written());
  CHECK_EQUAL(std::string("recording"), r.message());
}

TEST(ControlService, ModeSwitchRefusalsComeBackWithTheReason) {
  pb::ModeRequest m;
  m.set_mode(pb::MIRROR);
  CHECK_TRUE(call([&](auto* c, auto& q, auto* r) { return stub->SetMode(c, q, r); }, m).accepted());
  CHECK_EQUAL(pb::MIRROR, get_status(*stub).mode());
  m.set_mode(pb::BIMANUAL);
  const pb::Reply refused =
      call([&](auto* c, auto& q, auto* r) { return stub->SetMode(c, q, r); }, m);
  CHECK_FALSE(refused.accepted());
  CHECK_EQUAL(std::string("bimanual needs a restart"), refused.message());
  m.set_mode(pb::MODE_UNSPECIFIED);
  CHECK_FALSE(
      call([&](auto* c, auto& q, auto* r) { return stub->SetMode(c, q, r); }, m).accepted());
}

TEST(ControlService, EStopStartTrackingAndTaskReachTheHandlerAndShowInStatus) {
  CHECK_FALSE(get_status(*stub).estopped());
  CHECK_TRUE(
      call([&](auto* c, auto& q, auto* r) { return stub->StartTracking(c, q, r); }, pb::Empty())
          .accepted());
  pb::TaskRequest task;
  task.set_task("pour water");
  CHECK_TRUE(
      call([&](auto* c, auto& q, auto* r) { return stub->SetTask(c, q, r); }, task).accepted());
  const pb::Reply stopped =
      call([&](auto* c, auto& q, auto* r) { return stub->EStop(c, q, r); }, pb::Empty());
  CHECK_TRUE(stopped.accepted());
  CHECK_EQUAL(std::string("emergency stop latched"), stopped.message());
  const auto calls = handler.calls();
  CHECK_EQUAL(3u, calls.size());
  CHECK_EQUAL(std::string("start tracking"), calls[0]);
  CHECK_EQUAL(std::string("task pour water"), calls[1]);
  CHECK_EQUAL(std::string("estop"), calls[2]);
  const pb::StatusReply r = get_status(*stub);
  CHECK_TRUE(r.estopped());
  CHECK_TRUE(r.started());
  CHECK_EQUAL(std::string("pour water"), r.task());
}

TEST(ControlService, AnEmptyTaskNameIsRefusedBeforeTheHandler) {
  const pb::Reply refused =
      call([&](auto* c, auto& q, auto* r) { return stub->SetTask(c, q, r); }, pb::TaskRequest());
  CHECK_FALSE(refused.accepted());
  CHECK_TRUE(refused.message().find("empty") != std::string::npos);
  CHECK_EQUAL(0u, handler.calls().size());
}

TEST_GROUP(ControlWithoutHandler){};

TEST(ControlWithoutHandler, EStopIsRefusedWithTheReasonWhenNoRobotIsDriven) {
  HandStreamChannel channel;
  StreamServer server;
  ServerOptions o;
  o.port = 0;
  CHECK_TRUE(server.start(o, channel, nullptr).is_ok());
  auto stub = control_stub(server);
  const pb::Reply refused =
      call([&](auto* c, auto& q, auto* r) { return stub->EStop(c, q, r); }, pb::Empty());
  CHECK_FALSE(refused.accepted());
  CHECK_TRUE(refused.message().find("drives no robot") != std::string::npos);
}

TEST(ControlWithoutHandler, RequestsAreRefusedAndStatusSaysWhy) {
  HandStreamChannel channel;
  StreamServer server;
  ServerOptions o;
  o.port = 0;
  CHECK_TRUE(server.start(o, channel, nullptr).is_ok());
  auto stub = control_stub(server);
  const pb::StatusReply s = get_status(*stub);
  CHECK_TRUE(s.message().find("no episode control") != std::string::npos);
  CHECK_FALSE(
      call([&](auto* c, auto& q, auto* r) { return stub->StopEpisode(c, q, r); }, pb::Empty())
          .accepted());
}

#if __has_include(<hdf5.h>)
#include "pipeline/recorder/recorder.hpp"

TEST_GROUP(RecorderOverGrpc){};

TEST(RecorderOverGrpc, ATaskThatIsNotPlainTextIsRefusedAndNothingStarts) {
  // Found by grpc_control_fuzz: "st\0\0\0" was accepted and the episode's task read "st".
  char pattern[] = "/tmp/ace-grpc-XXXXXX";
  const char* dir = mkdtemp(pattern);
  CHECK_TRUE(dir != nullptr);
  {
    ace::recorder::Recorder recorder;
    ace::recorder::SessionConfig session;
    session.folder = dir;
    ace::recorder::EpisodeControl episodes(recorder, session);
    RecorderControl control(episodes);
    HandStreamChannel channel;
    StreamServer server;
    ServerOptions o;
    o.port = 0;
    CHECK_TRUE(server.start(o, channel, &control).is_ok());
    auto stub = control_stub(server);
    pb::StartRequest start;
    start.set_task(std::string("st\0\0\0", 5));
    const pb::Reply r =
        call([&](auto* c, auto& q, auto* rep) { return stub->StartEpisode(c, q, rep); }, start);
    CHECK_FALSE(r.accepted());
    CHECK_TEXT(r.message().find("control character") != std::string::npos, r.message().c_str());
    pb::TaskRequest task;
    task.set_task("line\nbreak");
    CHECK_FALSE(call([&](auto* c, auto& q, auto* rep) { return stub->SetTask(c, q, rep); }, task)
                    .accepted());
    episodes.wait_idle();
    const pb::StatusReply s = get_status(*stub);
    CHECK_EQUAL(pb::IDLE, s.state());
    CHECK_EQUAL(0u, s.episodes_recorded());
  }
  std::filesystem::remove_all(dir);
}

TEST(RecorderOverGrpc, AnEpisodeStartedAndStoppedRemotelyIsWritten) {
  char pattern[] = "/tmp/ace-grpc-XXXXXX";
  const char* dir = mkdtemp(pattern);
  CHECK_TRUE(dir != nullptr);
  {
    ace::recorder::Recorder recorder;
    ace::recorder::SessionConfig session;
    session.folder = dir;
    session.episode.flush_interval = 50 * ace::kNanosPerMilli;
    ace::recorder::EpisodeControl episodes(recorder, session);
    ace::mapping::Mode mode = ace::mapping::Mode::normal;
    ModeHooks hooks;
    hooks.mode = [&] { return mode; };
    RecorderControl control(episodes, hooks);
    HandStreamChannel channel;
    StreamServer server;
    ServerOptions o;
    o.port = 0;
    CHECK_TRUE(server.start(o, channel, &control).is_ok());
    auto stub = control_stub(server);
    pb::StartRequest start;
    start.set_task("stack");
    CHECK_TRUE(call([&](auto* c, auto& q, auto* r) { return stub->StartEpisode(c, q, r); }, start)
                   .accepted());
    episodes.wait_idle();
    CHECK_EQUAL(pb::RECORDING, get_status(*stub).state());
    CHECK_TRUE(recorder.sink().offer(ace::recorder::ControlRecord{}));
    pb::MarkRequest mark;
    mark.set_outcome(pb::SUCCESS);
    CHECK_TRUE(call([&](auto* c, auto& q, auto* r) { return stub->MarkOutcome(c, q, r); }, mark)
                   .accepted());
    mark.set_outcome(pb::OUTCOME_UNKNOWN);
    CHECK_FALSE(call([&](auto* c, auto& q, auto* r) { return stub->MarkOutcome(c, q, r); }, mark)
                    .accepted());
    CHECK_TRUE(
        call([&](auto* c, auto& q, auto* r) { return stub->StopEpisode(c, q, r); }, pb::Empty())
            .accepted());
    episodes.wait_idle();
    const pb::StatusReply s = get_status(*stub);
    CHECK_EQUAL(pb::IDLE, s.state());
    CHECK_EQUAL(pb::SUCCESS, s.outcome());
    CHECK_EQUAL(1u, s.episodes_recorded());
    CHECK_TRUE(std::filesystem::exists(s.episode_path()));
    pb::ModeRequest m;
    m.set_mode(pb::MIRROR);
    const pb::Reply refused =
        call([&](auto* c, auto& q, auto* r) { return stub->SetMode(c, q, r); }, m);
    CHECK_FALSE(refused.accepted());
    CHECK_TRUE(refused.message().find("cannot change modes") != std::string::npos);
  }
  std::filesystem::remove_all(dir);
}
#endif

#endif  // ACE_HAVE_GRPC
