// libFuzzer target: the gRPC control service's handlers (AceControl) over the episode recorder,
// as `ace run --grpc --record` serves them. The input is a sequence of calls, each a method and
// its request message as protobuf bytes (parsed as gRPC would hand them over); the handlers run
// on a real Recorder writing into a scratch folder. Nothing may crash, hang or throw; every
// refused call says why; and an episode recorded after an accepted task holds that task in its
// file, exactly (what the control service accepted is what the dataset says).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#ifdef ACE_HAVE_GRPC
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>
#include <stdlib.h>

#include <filesystem>

#include "pipeline/grpc/recorder_control.hpp"
#include "pipeline/grpc/services.hpp"
#include "pipeline/recorder/episode_control.hpp"
#include "pipeline/recorder/episode_inspect.hpp"
#include "pipeline/recorder/recorder.hpp"

namespace pb = ace::control;

namespace {

struct Rig {
  std::string folder;
  ace::recorder::Recorder recorder;
  std::unique_ptr<ace::recorder::EpisodeControl> episodes;
  std::unique_ptr<ace::grpc_stream::RecorderControl> control;
  std::unique_ptr<ace::grpc_stream::ControlServiceImpl> service;
  ace::mapping::Mode mode = ace::mapping::Mode::normal;
  Rig() {
    char pattern[] = "/tmp/ace-grpc-fuzz-XXXXXX";
    folder = mkdtemp(pattern);
    ace::recorder::SessionConfig session;
    session.folder = folder;
    session.episode.flush_interval = 10 * ace::kNanosPerMilli;
    episodes = std::make_unique<ace::recorder::EpisodeControl>(recorder, session);
    ace::grpc_stream::ModeHooks hooks;
    hooks.mode = [this] { return mode; };
    hooks.set_mode = [this](ace::mapping::Mode m) {
      mode = m;
      return ace::Status::ok();
    };
    hooks.estop = [] {};
    hooks.start_tracking = [] {};
    hooks.estopped = [] { return false; };
    control = std::make_unique<ace::grpc_stream::RecorderControl>(*episodes, hooks);
    service = std::make_unique<ace::grpc_stream::ControlServiceImpl>(control.get());
  }
};

void check_reply(const pb::Reply& r) {
  if (!r.accepted() && r.message().empty()) std::abort();  // a refusal says why
}

template <class Message>
bool parse(FuzzedDataProvider& in, Message& m) {
  const std::string bytes = in.ConsumeRandomLengthString(96);
  return m.ParseFromString(bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)quiet;
  static Rig rig;
  FuzzedDataProvider in(data, size);
  std::string next_task;     // the task the next episode gets (the last one accepted)
  std::string episode_task;  // the task of the episode this input started
  bool started = false;
  for (int call = 0; call < 8 && in.remaining_bytes() > 0; ++call) {
    pb::Reply reply;
    switch (in.ConsumeIntegralInRange<int>(0, 8)) {
      case 0: {
        pb::StartRequest r;
        if (!parse(in, r) || started) break;
        rig.service->StartEpisode(nullptr, &r, &reply);
        check_reply(reply);
        if (reply.accepted()) {
          if (!r.task().empty()) next_task = r.task();
          episode_task = next_task;
          started = true;
        }
        break;
      }
      case 1:
        rig.service->StopEpisode(nullptr, nullptr, &reply);
        check_reply(reply);
        break;
      case 2:
        rig.service->DiscardEpisode(nullptr, nullptr, &reply);
        check_reply(reply);
        break;
      case 3: {
        pb::MarkRequest r;
        if (!parse(in, r)) break;
        rig.service->MarkOutcome(nullptr, &r, &reply);
        check_reply(reply);
        break;
      }
      case 4: {
        pb::ModeRequest r;
        if (!parse(in, r)) break;
        rig.service->SetMode(nullptr, &r, &reply);
        check_reply(reply);
        break;
      }
      case 5: {
        pb::TaskRequest r;
        if (!parse(in, r)) break;
        rig.service->SetTask(nullptr, &r, &reply);
        check_reply(reply);
        if (reply.accepted()) next_task = r.task();  // for the next episode, not this one
        break;
      }
      case 6:
        rig.service->EStop(nullptr, nullptr, &reply);
        check_reply(reply);
        break;
      case 7:
        rig.service->StartTracking(nullptr, nullptr, &reply);
        check_reply(reply);
        break;
      default: {
        pb::StatusReply s;
        rig.service->GetStatus(nullptr, nullptr, &s);
        break;
      }
    }
  }
  // End the episode and read what the file says.
  pb::Reply stop;
  rig.service->StopEpisode(nullptr, nullptr, &stop);
  rig.episodes->wait_idle();
  pb::StatusReply s;
  rig.service->GetStatus(nullptr, nullptr, &s);
  if (started && !episode_task.empty() && s.state() == pb::IDLE && !s.episode_path().empty() &&
      std::filesystem::exists(s.episode_path())) {
    ace::recorder::EpisodeReport report;
    if (ace::recorder::inspect_episode(s.episode_path(), report)) {
      for (const auto& [key, value] : report.attributes) {
        if (key == "task" && value != episode_task) std::abort();  // the file lies about it
      }
    }
  }
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(rig.folder, ec)) {
    std::filesystem::remove(e.path(), ec);
  }
  return 0;
}

#else
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) {
  return 0;
}
#endif
