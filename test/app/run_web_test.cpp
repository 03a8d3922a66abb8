// The operator console on the running pipeline (simulated rig): ten WebSocket clients leave the
// control loop allocation-free and its period error where it is without them; an e-stop POSTed
// as the page's button does stops the robot (latency from the request to the robot stage's
// stop measured); `ace run --web --record` starts and stops an episode from the console and the
// file is on disk.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/run/pipeline.hpp"
#include "app/run/run_control.hpp"
#include "app/run/web_bridge.hpp"
#include "firmware_like/data_path.hpp"
#include "pipeline/web/web_server.hpp"
#include "test/app/run_child.hpp"
#include "test/recorder/temp_dir.hpp"
#include "test/web/web_client.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

#ifdef ACE_HAVE_WEB

using namespace ace;
using ace::app_test::sleep_ms;

namespace {

app::RunConfig sim_config() {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  return c;
}

struct LoopFigures {
  std::uint64_t allocations = 0;
  Nanos period_error_p99 = 0;
  std::uint64_t cycles = 0;
};

// Runs the pipeline for `ms` with `clients` console clients connected.
LoopFigures run_with_clients(int clients, int ms) {
  auto p = std::make_unique<app::Pipeline>();
  CHECK_TRUE(p->build(sim_config()).is_ok());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  web::WebServer server;
  web::WebOptions o;
  o.port = 0;
  o.root = resolve_data_path("app/web");
  o.push_hz = 10;
  CHECK_TRUE(server.start(o, bridge).is_ok());
  std::vector<std::unique_ptr<web_test::SocketReader>> readers;
  for (int i = 0; i < clients; ++i) {
    readers.push_back(std::make_unique<web_test::SocketReader>(server.port()));
  }
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  // As ace run's main thread does: the status line and the plots' figures every 100 ms.
  char line[1024];
  for (int t = 0; t < ms; t += 100) {
    p->format_status(line, sizeof line, t * 1e-3);
    bridge.publish_status_line(line);
    bridge.publish_figures(p->sample_live_figures());
    sleep_ms(100);
  }
  p->stop();
  for (const auto& r : readers) {
    CHECK_FALSE(r->failed());
    CHECK_TRUE(r->messages() >= ms / 100 / 2);  // each client was served all along
  }
  readers.clear();
  server.stop();
  LoopFigures f;
  f.allocations = p->allocations_after_start();
  f.period_error_p99 = p->control_loop().period_error().percentile(0.99);
  f.cycles = p->control_loop().counters().cycles;
  return f;
}

}  // namespace

TEST_GROUP(RunWeb){// Whole-pipeline test: plain new/delete (see safety_e2e_test.cpp).
                   void setup()
                       override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(RunWeb, TenConsoleClientsLeaveTheLoopAllocationFreeAndOnTime) {
  const LoopFigures without = run_with_clients(0, 1500);
  const LoopFigures with = run_with_clients(10, 1500);
  std::printf(
      "\n  control loop without clients: %llu cycles, period error p99 %.1f us; with ten: %llu "
      "cycles, p99 %.1f us\n",
      static_cast<unsigned long long>(without.cycles),
      static_cast<double>(without.period_error_p99) * 1e-3,
      static_cast<unsigned long long>(with.cycles),
      static_cast<double>(with.period_error_p99) * 1e-3);
  LONGS_EQUAL(0, without.allocations);
  LONGS_EQUAL(0, with.allocations);
  // The server runs on its own thread and reads only atomics: the loop's timing must not
  // change beyond what this shared machine does on its own. Generous bound (the figures are
  // in docs/console.md; bench numbers belong in a bench, this only catches a loop that waits).
  CHECK_TRUE(with.period_error_p99 <= 3 * without.period_error_p99 + 2 * kNanosPerMilli);
  CHECK_TRUE(static_cast<double>(with.cycles) >= 0.8 * static_cast<double>(without.cycles));
}

TEST(RunWeb, AnEStopFromTheConsoleStopsTheRobot) {
  auto p = std::make_unique<app::Pipeline>();
  CHECK_TRUE(p->build(sim_config()).is_ok());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  web::WebServer server;
  web::WebOptions o;
  o.port = 0;
  o.root = resolve_data_path("app/web");
  CHECK_TRUE(server.start(o, bridge).is_ok());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  for (int i = 0; i < 400 && p->sim_arm(1)->commands() < 300; ++i) sleep_ms(5);
  CHECK_FALSE(p->robot_stage(0)->stopped());
  const Nanos t0 = monotonic_now();
  const auto r = web_test::post_control(server.port(), "estop");
  Nanos stopped_at = 0;
  for (int i = 0; i < 2000 && stopped_at == 0; ++i) {
    if (p->robot_stage(0)->stopped() && p->robot_stage(1)->stopped())
      stopped_at = monotonic_now();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  CHECK_EQUAL(200, r.status);
  CHECK_TRUE(stopped_at != 0);
  std::printf("\n  console e-stop: request -> both robot stages stopped in %.2f ms\n",
              static_cast<double>(stopped_at - t0) * 1e-6);
  // No command reaches the robot once stopped.
  sleep_ms(50);
  const std::uint64_t sent = p->sim_arm(0)->commands();
  sleep_ms(200);
  CHECK_EQUAL(sent, p->sim_arm(0)->commands());
  const auto state = web_test::get(server.port(), "/api/state");
  CHECK_TRUE(state.body.find("\"estopped\":true") != std::string::npos);
  CHECK_TRUE(state.body.find("\"name\":\"estop\"") != std::string::npos);
  p->stop();
  server.stop();
}

namespace {

// The number after `"name":` at or after `from` in a JSON text; NaN when absent.
double number_after(const std::string& json, const std::string& name, std::size_t from = 0) {
  const std::size_t at = json.find("\"" + name + "\":", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + name.size() + 3, nullptr);
}

}  // namespace

TEST(RunWeb, TheStateCarriesTheLoopRatesAndEveryLatencyChannel) {
  auto p = std::make_unique<app::Pipeline>();
  const app::RunConfig config = sim_config();
  CHECK_TRUE(p->build(config).is_ok());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  char line[1024];
  for (int t = 0; t < 1200; t += 100) {
    p->format_status(line, sizeof line, t * 1e-3);
    bridge.publish_figures(p->sample_live_figures());
    sleep_ms(100);
  }
  const std::string state = bridge.state_json();
  p->stop();
  // The loops run at their configured rates (a loaded machine may miss some deadlines).
  const std::size_t control_at = state.find("\"control\":{");
  const std::size_t vision_at = state.find("\"vision\":{");
  CHECK_TRUE(control_at != std::string::npos && vision_at != std::string::npos);
  const double control_hz = number_after(state, "rate_hz", control_at);
  const double vision_hz = number_after(state, "rate_hz", vision_at);
  std::printf("\n  state: control %.1f Hz (configured %.0f), vision %.1f Hz (configured %.0f)\n",
              control_hz, config.rate_hz, vision_hz, config.vision_rate_hz);
  CHECK_TRUE(control_hz > 0.5 * config.rate_hz && control_hz < 1.05 * config.rate_hz);
  CHECK_TRUE(vision_hz > 0.5 * config.vision_rate_hz && vision_hz < 1.05 * config.vision_rate_hz);
  CHECK_TRUE(number_after(state, "overruns", control_at) >= 0);
  // Every channel of the simulated rig (exoskeleton, mapping, IK, commands, the scripted hand).
  for (int i = 0; i < static_cast<int>(app::Latency::Count); ++i) {
    const std::string name = app::latency_name(static_cast<app::Latency>(i));
    const std::size_t at = state.find("{\"name\":\"" + name + "\"");
    CHECK_TEXT(at != std::string::npos, name.c_str());
    const double newest = number_after(state, "newest_us", at);
    const double peak = number_after(state, "peak_us", at);
    CHECK_TEXT(newest > 0 && newest < 1e6, name.c_str());
    CHECK_TEXT(peak >= 0 && peak < 1e6, name.c_str());
  }
}

TEST(RunWeb, OtherInterfacesNeedTheExplicitFlagAndAToken) {
  {
    app_test::RunChild child;
    CHECK_TRUE(child.start({"--duration", "1", "--no-keys", "--web", "0.0.0.0:0"}, false));
    CHECK_EQUAL(2, child.wait_exit(10));
    CHECK_TRUE(child.output().find("add --web-remote") != std::string::npos);
  }
  {
    app_test::RunChild child;
    CHECK_TRUE(
        child.start({"--duration", "1", "--no-keys", "--web", "0.0.0.0:0", "--web-remote"}, false));
    CHECK_EQUAL(2, child.wait_exit(10));
    CHECK_TRUE(child.output().find("needs a token") != std::string::npos);
  }
}

TEST(RunWeb, AnEpisodeStartedAndStoppedFromTheConsoleIsOnDisk) {
  ace::recorder::test::TempDir dir;
  app_test::RunChild child;
  CHECK_TRUE(child.start({"--duration", "20", "--no-gesture", "--quiet", "--no-keys", "--web",
                          "127.0.0.1:0", "--record", dir.file("eps"), "--record-wait"},
                         false));
  CHECK_TRUE(child.wait_for("console on http://127.0.0.1:", 10));
  CHECK_TRUE(child.wait_for("/\n", 2));
  const std::string& out = child.output();
  const std::size_t at = out.find("console on http://127.0.0.1:") + 28;
  const int port = std::atoi(out.c_str() + at);
  CHECK_TRUE(port > 0);
  CHECK_EQUAL(200, web_test::post_control(port, "set_task", "stack cups").status);
  CHECK_EQUAL(200, web_test::post_control(port, "start_episode").status);
  bool recording = false;
  for (int i = 0; i < 100 && !recording; ++i) {
    recording =
        web_test::get(port, "/api/state").body.find("\"state\":\"recording\"") != std::string::npos;
    if (!recording) sleep_ms(50);
  }
  CHECK_TRUE(recording);
  sleep_ms(500);
  CHECK_EQUAL(200, web_test::post_control(port, "mark_success").status);
  CHECK_EQUAL(200, web_test::post_control(port, "stop_episode").status);
  bool saved = false;
  std::string state;
  for (int i = 0; i < 100 && !saved; ++i) {
    state = web_test::get(port, "/api/state").body;
    saved = state.find("\"recorded\":1") != std::string::npos;
    if (!saved) sleep_ms(50);
  }
  child.signal(SIGTERM);
  CHECK_EQUAL(0, child.wait_exit(15));
  if (!saved) FAIL(state.c_str());
  CHECK_TRUE(state.find("\"outcome\":\"success\"") != std::string::npos);
  CHECK_TRUE(state.find("\"task\":\"stack cups\"") != std::string::npos);
  CHECK_TRUE(std::filesystem::exists(dir.file("eps/episode_0.hdf5")));
}

#endif
