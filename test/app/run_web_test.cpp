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
  CHECK_TRUE(bridge.enable_scene().is_ok());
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
  CHECK_TRUE(control_at != std::string::npos);
  const double control_hz = number_after(state, "rate_hz", control_at);
  std::printf("\n  state: control %.1f Hz (configured %.0f)", control_hz, config.rate_hz);
  CHECK_TRUE(control_hz > 0.5 * config.rate_hz && control_hz < 1.05 * config.rate_hz);
  // Each scripted hand has its own vision loop.
  for (const char* loop : {"\"vision_left\":{", "\"vision_right\":{"}) {
    const std::size_t vision_at = state.find(loop);
    CHECK_TEXT(vision_at != std::string::npos, loop);
    const double vision_hz = number_after(state, "rate_hz", vision_at);
    std::printf(", %s %.1f Hz (configured %.0f)", loop, vision_hz, config.vision_rate_hz);
    CHECK_TEXT(vision_hz > 0.5 * config.vision_rate_hz && vision_hz < 1.05 * config.vision_rate_hz,
               loop);
  }
  std::printf("\n");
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

namespace {

// The numbers of the JSON array that follows `"name":` at or after `from` (flattened, so an
// array of points gives x, y, z, x, ...); `end` is where the array closed.
std::vector<double> numbers_after(const std::string& json, const std::string& name,
                                  std::size_t from, std::size_t* end = nullptr) {
  std::vector<double> out;
  std::size_t at = json.find("\"" + name + "\":[", from);
  if (at == std::string::npos) return out;
  at += name.size() + 3;
  int depth = 0;
  for (; at < json.size(); ++at) {
    const char c = json[at];
    if (c == '[') {
      ++depth;
    } else if (c == ']') {
      if (--depth == 0) break;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      char* stop = nullptr;
      out.push_back(std::strtod(json.c_str() + at, &stop));
      at = static_cast<std::size_t>(stop - json.c_str()) - 1;
    }
  }
  if (end != nullptr) *end = at;
  return out;
}

}  // namespace

TEST(RunWeb, TheSceneHasEachArmsJointOriginsItsMeasuredJointsTargetAndSphere) {
  auto p = std::make_unique<app::Pipeline>();
  const app::RunConfig config = sim_config();
  CHECK_TRUE(p->build(config).is_ok());
  app::RunControl control(*p, nullptr);
  app::WebBridge bridge(*p, control);
  CHECK_TRUE(bridge.enable_scene().is_ok());
  // The run's own view of the measured joints: the renderer's channel, beside the console's.
  app::RobotStateChannel* own[2] = {p->enable_state_channel(0), p->enable_state_channel(1)};
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  sleep_ms(800);
  p->stop();
  const std::string state = bridge.state_json();
  // The xArm7 model file (robots/xarm7/xarm7.yaml), by hand: each joint's origin is a fixed
  // offset from the previous joint's frame, so the distance between consecutive origins is the
  // norm of that offset whatever the joints: base -> joint1 0.267; joint2 on joint1; 0.293;
  // 0.0525; |(0.0775, -0.3425)| = 0.351163; joint6 on joint5; |(0.076, 0.097)| = 0.123231; the
  // flange on joint7.
  const double links[] = {0.267, 0.0, 0.293, 0.0525, 0.351163, 0.0, 0.123231, 0.0};
  for (int r = 0; r < 2; ++r) {
    const char* side = r == 0 ? "left" : "right";
    const std::size_t at = state.find(std::string("{\"arm\":\"") + side + "\",\"measured\":true");
    CHECK_TEXT(at != std::string::npos, side);
    robot::RobotState last;
    CHECK_TRUE(own[r]->read_new(last));
    const std::vector<double> joints = numbers_after(state, "joints", at);
    LONGS_EQUAL(7, joints.size());
    for (int j = 0; j < 7; ++j)
      DOUBLES_EQUAL(last.arm[static_cast<std::size_t>(j)], joints[j], 1e-5);
    const std::vector<double> points = numbers_after(state, "points", at);
    LONGS_EQUAL(3 * 9, points.size());  // base, seven joints, the flange
    // The base where the configuration puts it (robot.<side>.base_position: 0, +-0.4, 0).
    DOUBLES_EQUAL(0.0, points[0], 1e-9);
    DOUBLES_EQUAL(r == 0 ? 0.4 : -0.4, points[1], 1e-9);
    DOUBLES_EQUAL(0.0, points[2], 1e-9);
    for (int k = 0; k < 8; ++k) {
      const double dx = points[3 * k + 3] - points[3 * k];
      const double dy = points[3 * k + 4] - points[3 * k + 1];
      const double dz = points[3 * k + 5] - points[3 * k + 2];
      DOUBLES_EQUAL(links[k], std::sqrt(dx * dx + dy * dy + dz * dz), 2e-5);
    }
    // The sphere of the mapping configuration, turned into the robot root frame; the mapped
    // target never outside it (the mapper projects it onto the sphere).
    const mapping::ArmMappingConfig& arm = r == 0 ? config.mapping.left : config.mapping.right;
    const Eigen::Vector3d centre = config.mapping.robot_from_target * arm.workspace_center;
    const std::size_t sphere_at = state.find("\"sphere\":", at);
    const std::vector<double> c = numbers_after(state, "center", sphere_at);
    LONGS_EQUAL(3, c.size());
    for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(centre[i], c[i], 1e-6);
    DOUBLES_EQUAL(arm.workspace_radius, number_after(state, "radius", sphere_at), 1e-6);
    const std::size_t target_at = state.find("\"target\":{\"active\":true", at);
    CHECK_TEXT(target_at != std::string::npos && target_at < sphere_at, side);
    const std::vector<double> t = numbers_after(state, "position", target_at);
    LONGS_EQUAL(3, t.size());
    const double from_centre = (Eigen::Vector3d(t[0], t[1], t[2]) - centre).norm();
    CHECK_TEXT(from_centre <= arm.workspace_radius + 1e-6, side);
  }
}

TEST(RunWeb, EveryPlatformsArmsAreInTheScene) {
  struct Platform {
    const char* config;
    int arms;
    int dof;  // of each arm, from its model file
  };
  // xArm7 (7), H1's arms (4), GR-1's (7), Franka (7), B1's Z1 (6), a one-arm rig.
  const Platform platforms[] = {
      {"configs/xarm7_ability.yaml", 2, 7}, {"configs/h1_inspire.yaml", 2, 4},
      {"configs/gr1_gripper.yaml", 2, 7},   {"configs/franka_gripper_bimanual.yaml", 2, 7},
      {"configs/b1_z1.yaml", 1, 6},         {"configs/single_arm_demo.yaml", 1, 7}};
  for (const Platform& platform : platforms) {
    app::RunConfig c = app::default_run_config();
    const Status l = app::load_run_config(platform.config, c);
    CHECK_TEXT(l.is_ok(), l.message().c_str());
    c.telemetry_file.clear();
    auto p = std::make_unique<app::Pipeline>();
    const Status b = p->build(c);
    CHECK_TEXT(b.is_ok(), b.message().c_str());
    app::RunControl control(*p, nullptr);
    app::WebBridge bridge(*p, control);
    const Status e = bridge.enable_scene();
    CHECK_TEXT(e.is_ok(), e.message().c_str());
    CHECK_TRUE(p->start().is_ok());
    sleep_ms(300);
    p->stop();
    const std::string state = bridge.state_json();
    int arms = 0;
    for (std::size_t at = state.find("\"measured\":true"); at != std::string::npos;
         at = state.find("\"measured\":true", at + 1)) {
      ++arms;
      CHECK_EQUAL_TEXT(static_cast<std::size_t>(platform.dof),
                       numbers_after(state, "joints", at).size(), platform.config);
      CHECK_EQUAL_TEXT(static_cast<std::size_t>(3 * (platform.dof + 2)),
                       numbers_after(state, "points", at).size(), platform.config);
    }
    CHECK_EQUAL_TEXT(platform.arms, arms, platform.config);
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

TEST(RunWeb, TheConsoleServesARehearsedHardwareConfiguration) {
  // configs/xarm7_ability-hw.yaml against its emulators (real wire backends): the page's state
  // shows both robot arms commanded and the 3D scene, and its e-stop stops them.
  app_test::RunChild child;
  CHECK_TRUE(child.start({"configs/xarm7_ability-hw.yaml", "--duration", "8", "--web", "0"}, false,
                         "rehearse"));
  CHECK_TRUE(child.wait_for("console on http://127.0.0.1:", 30));
  CHECK_TRUE(child.wait_for("/\n", 2));
  const std::string& out = child.output();
  const int port = std::atoi(out.c_str() + out.find("console on http://127.0.0.1:") + 28);
  CHECK_TRUE(port > 0);
  std::string state;
  bool commanded = false;
  for (int i = 0; i < 100 && !commanded; ++i) {
    state = web_test::get(port, "/api/state").body;
    commanded = state.find("\"scene\"") != std::string::npos &&
                state.find("\"commands_sent\":0,") == std::string::npos &&
                state.find("\"arm\":\"left\",\"commands_sent\":") != std::string::npos &&
                state.find("\"arm\":\"right\",\"commands_sent\":") != std::string::npos;
    if (!commanded) sleep_ms(50);
  }
  CHECK_TEXT(commanded, state.c_str());
  CHECK_EQUAL(200, web_test::post_control(port, "estop").status);
  bool stopped = false;
  for (int i = 0; i < 100 && !stopped; ++i) {
    state = web_test::get(port, "/api/state").body;
    stopped = state.find("\"estopped\":true") != std::string::npos;
    if (!stopped) sleep_ms(50);
  }
  CHECK_TEXT(stopped, state.c_str());
  child.wait_exit(30);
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
  {
    // How long the episode has recorded: at least the half second just waited.
    const std::string rec = web_test::get(port, "/api/state").body;
    const std::size_t sec = rec.find("\"seconds\":");
    CHECK_TEXT(sec != std::string::npos, rec.c_str());
    CHECK_TEXT(std::atof(rec.c_str() + sec + 10) >= 0.45, rec.c_str());
  }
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
