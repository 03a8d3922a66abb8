// The console server end to end on loopback with a Beast client: the page's assets, the state
// (GET and pushed over /ws at the configured rate, newest only), controls reaching the handler
// with their refusals, the client limit, and the token.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "pipeline/web/web_server.hpp"
#include "test/common/skip.hpp"
#include "test/web/web_client.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::web;

namespace {

class FakeHandler final : public WebHandler {
 public:
  std::string state_json() override {
    std::lock_guard lock(mutex_);
    return "{\"n\":" + std::to_string(++states_) + "}";
  }
  WebReply control(const std::string& action, const std::string& argument) override {
    std::lock_guard lock(mutex_);
    calls_.push_back(action + "(" + argument + ")");
    if (action == "mode_bimanual") return {false, "bimanual needs a restart"};
    return {true, "done " + action};
  }
  std::vector<std::string> calls() {
    std::lock_guard lock(mutex_);
    return calls_;
  }

 private:
  std::mutex mutex_;
  int states_ = 0;
  std::vector<std::string> calls_;
};

struct AssetDir {
  std::filesystem::path path;
  AssetDir() {
    char pattern[] = "/tmp/ace-web-XXXXXX";
    path = mkdtemp(pattern);
    std::filesystem::create_directories(path / "vendor");
    std::ofstream(path / "index.html") << "<!doctype html><title>ace console</title>";
    std::ofstream(path / "vendor" / "lib.js") << "export const x = 1;";
  }
  ~AssetDir() { std::filesystem::remove_all(path); }
};

}  // namespace

#ifdef ACE_HAVE_WEB

using ace::web_test::get;
using ace::web_test::post_control;
using ace::web_test::SocketReader;

TEST_GROUP(WebServer) {
  std::unique_ptr<AssetDir> assets;
  FakeHandler handler;
  std::unique_ptr<WebServer> server;
  void setup() override {
    assets = std::make_unique<AssetDir>();
    server = std::make_unique<WebServer>();
  }
  void teardown() override {
    server.reset();
    assets.reset();
  }
  WebOptions options() {
    WebOptions o;
    o.port = 0;
    o.root = assets->path.string();
    return o;
  }
};

TEST(WebServer, ServesThePageAndTheState) {
  CHECK_TRUE(server->start(options(), handler).is_ok());
  CHECK_TRUE(server->port() > 0);
  CHECK_EQUAL("http://127.0.0.1:" + std::to_string(server->port()) + "/", server->url());
  const auto page = get(server->port(), "/");
  CHECK_EQUAL(200, page.status);
  CHECK_TRUE(page.body.find("ace console") != std::string::npos);
  CHECK_EQUAL(200, get(server->port(), "/vendor/lib.js").status);
  CHECK_EQUAL(404, get(server->port(), "/../index.html").status);
  CHECK_EQUAL(404, get(server->port(), "/missing.js").status);
  const auto state = get(server->port(), "/api/state");
  CHECK_EQUAL(200, state.status);
  CHECK_EQUAL(std::string("application/json; charset=utf-8"), state.type);
  CHECK_EQUAL(std::string("{\"n\":1}"), state.body);
}

TEST(WebServer, ControlsReachTheHandlerAndRefusalsComeBack) {
  CHECK_TRUE(server->start(options(), handler).is_ok());
  const auto ok = post_control(server->port(), "set_task", "stack cups");
  CHECK_EQUAL(200, ok.status);
  CHECK_EQUAL(std::string("{\"accepted\":true,\"message\":\"done set_task\"}"), ok.body);
  const auto refused = post_control(server->port(), "mode_bimanual");
  CHECK_EQUAL(409, refused.status);
  CHECK_TRUE(refused.body.find("bimanual needs a restart") != std::string::npos);
  // Without the console header (what a form on another web site would send): not a control.
  const auto forged = ace::web_test::http_request(server->port(), boost::beast::http::verb::post,
                                                  "/api/control/estop", {}, "");
  CHECK_EQUAL(403, forged.status);
  CHECK_EQUAL(405, get(server->port(), "/api/control/estop").status);
  const auto calls = handler.calls();
  CHECK_EQUAL(2u, calls.size());
  CHECK_EQUAL(std::string("set_task(stack cups)"), calls[0]);
  CHECK_EQUAL(std::string("mode_bimanual()"), calls[1]);
  CHECK_EQUAL(2u, server->counters().controls + 1);  // the refused one is not counted
  CHECK_TRUE(server->counters().refused >= 1);
}

TEST(WebServer, TheSocketPushesStatesAtTheConfiguredRate) {
  WebOptions o = options();
  o.push_hz = 20;
  CHECK_TRUE(server->start(o, handler).is_ok());
  SocketReader reader(server->port());
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const int n = reader.messages();
  CHECK_FALSE(reader.failed());
  CHECK_TRUE(n >= 12 && n <= 23);  // 20 Hz for ~1 s, a loaded machine sends fewer
  CHECK_TRUE(reader.last().rfind("{\"n\":", 0) == 0);
  CHECK_EQUAL(1u, server->counters().clients);
}

TEST(WebServer, ClientsBeyondTheLimitAreRefused) {
  WebOptions o = options();
  o.max_clients = 2;
  CHECK_TRUE(server->start(o, handler).is_ok());
  SocketReader a(server->port()), b(server->port());
  for (int i = 0; i < 100 && server->counters().clients < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  SocketReader c(server->port());
  // The refusal (503 to the handshake) takes its time on a loaded machine: wait for it rather
  // than a fixed interval (a failed check here would leave the readers' threads running).
  for (int i = 0; i < 300 && !c.failed(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (int i = 0; i < 300 && a.messages() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK_TRUE(c.failed());
  CHECK_EQUAL(0, c.messages());
  CHECK_TRUE(a.messages() > 0);
  CHECK_EQUAL(2u, server->counters().clients);
}

TEST(WebServer, ATokenIsRequiredWhenSet) {
  WebOptions o = options();
  o.token = "0123456789abcdef";
  CHECK_TRUE(server->start(o, handler).is_ok());
  CHECK_EQUAL(403, get(server->port(), "/api/state").status);
  CHECK_EQUAL(403, get(server->port(), "/").status);
  CHECK_EQUAL(200, get(server->port(), "/?token=0123456789abcdef").status);
  CHECK_EQUAL(403, post_control(server->port(), "estop").status);
  CHECK_EQUAL(200, post_control(server->port(), "estop", "", "0123456789abcdef").status);
  SocketReader refused(server->port());
  SocketReader allowed(server->port(), "?token=0123456789abcdef");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  CHECK_TRUE(refused.failed());
  CHECK_TRUE(allowed.messages() > 0);
  CHECK_TRUE(server->url().find("?token=0123456789abcdef") != std::string::npos);
}

TEST(WebServer, StopsPromptlyWithClientsConnected) {
  CHECK_TRUE(server->start(options(), handler).is_ok());
  SocketReader a(server->port()), b(server->port());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = std::chrono::steady_clock::now();
  server->stop();
  CHECK_TRUE(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
  CHECK_FALSE(server->running());
}

TEST(WebServer, APortInUseIsAClearError) {
  CHECK_TRUE(server->start(options(), handler).is_ok());
  WebServer other;
  WebOptions o = options();
  o.port = server->port();
  const ace::Status s = other.start(o, handler);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("cannot listen") != std::string::npos);
}

#else

TEST_GROUP(WebServer){};

TEST(WebServer, WithoutTheLibraryStartFailsClearly) {
  WebServer server;
  FakeHandler handler;
  AssetDir assets;
  WebOptions o;
  o.root = assets.path.string();
  const ace::Status s = server.start(o, handler);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("no HTTP server") != std::string::npos);
  ace::test_support::report_skip("this build has no Boost.Beast (cross build)");
}

#endif
