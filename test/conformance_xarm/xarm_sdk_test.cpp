// Conformance of `ace emu xarm` with UFACTORY's own client library: XArmAPI of xArm-CPLUS-SDK
// (built from the vendor's unmodified sources, see module.mk) connects to the emulator on the
// real controller's ports inside a private network namespace, and every call a teleoperation
// client needs is checked against independent expectations: hand calculations from the link
// lengths, the commanded motion, and the SDK's own decoding of the reports.
//
// The SDK's XArmAPI objects are never deleted: its report and feedback threads are detached
// and keep using the object after it disconnects, so deleting it would be a use-after-free
// inside the SDK. They stay reachable (kept_alive()) until the process ends; what the SDK itself
// drops on disconnect is named in test/lsan.supp.

#if defined(ACE_HAVE_XARM_SDK)
#include "xarm/wrapper/xarm_api.h"
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "firmware_like/proc_status.hpp"
#include "test/common/skip.hpp"
#include "test/conformance_xarm/emulator_process.hpp"
#include "test/conformance_xarm/private_netns.hpp"

#include <CppUTest/TestHarness.h>

#if defined(ACE_HAVE_XARM_SDK)

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Waits until `cond` holds or `seconds` pass.
template <typename Cond>
bool eventually(Cond cond, double seconds) {
  const auto start = Clock::now();
  while (!cond()) {
    if (seconds_since(start) > seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Per-call latencies over the whole suite, printed by the last test.
struct LatencyLog {
  std::vector<std::pair<std::string, std::vector<double>>> calls;
  void add(const std::string& name, double us) {
    for (auto& c : calls) {
      if (c.first == name) {
        c.second.push_back(us);
        return;
      }
    }
    calls.push_back({name, {us}});
  }
};
LatencyLog& latencies() {
  static LatencyLog log;
  return log;
}

// The number of threads in this process (/proc/self/status), or -1.
int threads_in_this_process() {
  unsigned long long threads = 0;
  return ace::rt::read_proc_self_status("Threads", threads, 10) ? static_cast<int>(threads) : -1;
}

// Every XArmAPI made, kept reachable for the life of the process (see the note at the top).
XArmAPI* kept_alive(XArmAPI* arm) {
  static std::vector<XArmAPI*> all;
  all.push_back(arm);
  return arm;
}

template <typename Call>
int timed(const char* name, Call call) {
  const auto t = Clock::now();
  const int rc = call();
  latencies().add(name, seconds_since(t) * 1e6);
  return rc;
}

// The ARM64 suites run under qemu-user, where the SDK's report threads, which outlive their
// XArmAPI objects (an SDK bug, docs/robots.md), crashed the emulated process (exit 139) in CI.
bool under_qemu_user(std::string& why) {
#if defined(__aarch64__)
  why =
      "under qemu-user the SDK's lingering report threads crash the emulated process; the "
      "x86-64 variants run this suite";
  return true;
#else
  (void)why;
  return false;
#endif
}

struct Rig {
  ace::conformance::EmulatorProcess emulator;
  XArmAPI* arm = nullptr;

  // False (after reporting the skip) when the namespace or the emulator is unavailable.
  bool start(const std::vector<std::string>& extra = {}) {
    std::string why;
    if (under_qemu_user(why)) {
      ace::test_support::report_skip(why);
      return false;
    }
    if (!ace::conformance::enter_private_netns(why)) {
      ace::test_support::report_skip(why);
      return false;
    }
    if (!emulator.start(extra, why)) {
      FAIL(("ace emu xarm: " + why).c_str());
      return false;
    }
    started = true;
    // is_radian, connect now, check_tcp_limit, check_joint_limit, check_cmdnum_limit,
    // check_robot_sn (the SN query is part of what is checked).
    arm = kept_alive(new XArmAPI("127.0.0.1", true, false, true, true, true, true));
    return true;
  }
  void bring_up(int mode) {
    CHECK_EQUAL(0, timed("motion_enable", [&] { return arm->motion_enable(true); }));
    CHECK_EQUAL(0, timed("set_mode", [&] { return arm->set_mode(mode); }));
    CHECK_EQUAL(0, timed("set_state", [&] { return arm->set_state(0); }));
  }
  // The emulator goes first: the SDK's own threads then see the closed sockets, end, and
  // disconnect the object themselves. Calling disconnect() while they run races inside the SDK
  // (its feedback thread can read the stream pointer disconnect() just cleared).
  void stop() {
    if (!started) return;
    started = false;
    if (emulator.in_process()) {
      emulator.stop();
    } else {
      CHECK_EQUAL(0, emulator.stop());
    }
    if (arm != nullptr) {
      CHECK(eventually([&] { return !arm->is_connected(); }, 3.0));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  bool started = false;
};

std::array<fp32, 7> joints_of(XArmAPI& arm) {
  std::array<fp32, 7> q{};
  CHECK_EQUAL(0, timed("get_servo_angle", [&] { return arm.get_servo_angle(q.data()); }));
  return q;
}

}  // namespace

TEST_GROUP(XarmSdk) {
  Rig rig;
  int threads_before = -1;
  void setup() override {
    MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
    // TSan's runtime starts a thread of its own at the process's first pthread_create and keeps
    // it: one thread made and joined first puts it into every test's baseline, the first's too.
    static const bool runtime_threads_started = [] {
      std::thread([] {}).join();
      return true;
    }();
    (void)runtime_threads_started;
    threads_before = threads_in_this_process();
  }
  // A test ends only when every thread the SDK started for it has ended. A report thread that
  // lost its emulator retries for up to 2 s and then calls disconnect(), which closes its
  // sockets' descriptors a second time: by then the next test's XArmAPI may hold those numbers,
  // and its control connection would vanish under it (ERR_NOTTCP, code 8) in the middle of a
  // move. Up to 8 s are allowed for the SDK's retry and its thread pool to wind down.
  void teardown() override {
    rig.stop();
    if (threads_before > 0) {
      CHECK_TEXT(
          eventually([&] { return threads_in_this_process() <= threads_before; }, 8.0),
          ("the SDK's threads outlived the test: " + std::to_string(threads_in_this_process()) +
           " threads, " + std::to_string(threads_before) + " before it")
              .c_str());
    }
    MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  }
};

// Defined first so that it runs last (CppUTest runs a group's tests in reverse order) and
// prints the figures of every test before it.
TEST(XarmSdk, LatencyPerCallType) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(1);
  int state = 0;
  fp32 q[7] = {0};
  fp32 pose[6] = {0};
  for (int i = 0; i < 50; ++i) {
    timed("get_state", [&] { return arm.get_state(&state); });
    timed("get_position", [&] { return arm.get_position(pose); });
    timed("set_servo_angle_j", [&] { return arm.set_servo_angle_j(q); });
  }
  for (auto& [name, us] : latencies().calls) {
    std::sort(us.begin(), us.end());
    std::printf("\nxarm sdk latency %-24s n=%-4zu p50 %8.0f us  p99 %8.0f us", name.c_str(),
                us.size(), us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)]);
  }
  std::printf("\n");
}

TEST(XarmSdk, ConnectsAndReadsIdentity) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  CHECK(arm.is_connected());
  CHECK(arm.is_reported());
  // The version string is parsed as a current firmware's: axis, type and version number.
  CHECK_EQUAL(2, arm.version_number[0]);
  CHECK_EQUAL(0, arm.version_number[1]);
  CHECK_EQUAL(0, arm.version_number[2]);
  CHECK_EQUAL(7, arm.axis);
  unsigned char version[40] = {0};
  CHECK_EQUAL(0, timed("get_version", [&] { return arm.get_version(version); }));
  STRCMP_CONTAINS("v2.0.0", reinterpret_cast<const char*>(version));
  unsigned char sn[40] = {0};
  CHECK_EQUAL(0, timed("get_robot_sn", [&] { return arm.get_robot_sn(sn); }));
  STRCMP_EQUAL("XI1303A2211X01", reinterpret_cast<const char*>(sn));
  int state = 0;
  CHECK_EQUAL(0, timed("get_state", [&] { return arm.get_state(&state); }));
  CHECK_EQUAL(4, state);  // stopped until motion is enabled and started
  // The rich report reached the SDK: the firmware text, arm type and the stopped state.
  // (XArmAPI::version is 30 bytes the SDK never initialises, filled from the report.)
  CHECK(eventually([&] { return std::memcmp(arm.version, "v2.0.0", 7) == 0; }, 2.0));
  CHECK_EQUAL(7, arm.device_type);
  CHECK_EQUAL(4, arm.state);
  int err_warn[2] = {-1, -1};
  CHECK_EQUAL(0, timed("get_err_warn_code", [&] { return arm.get_err_warn_code(err_warn); }));
  CHECK_EQUAL(0, err_warn[0]);
  CHECK_EQUAL(0, err_warn[1]);
}

TEST(XarmSdk, NormalAndRealTimeReportTypesStream) {
  if (!rig.start()) return;
  // XArmAPI's other report types read 30001 (normal) or 30003 ("dev", real-time) beside the rich
  // report; the SDK closes a report port whose frames change size or length prefix.
  for (const char* type : {"normal", "dev"}) {
    XArmAPI* arm = kept_alive(new XArmAPI("127.0.0.1", true, false, true, true, true, false, true,
                                          true, -1, 512, 7, false, type));
    CHECK_TEXT(arm->is_reported(), type);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    CHECK_TEXT(arm->is_reported(), type);
    CHECK_TEXT(arm->is_connected(), type);
  }
}

TEST(XarmSdk, StartPoseFromTheCommandLine) {
  const std::array<double, 7> start{0.1, -0.2, 0.3, 0.9, -0.1, 0.8, 0.2};
  rig.emulator.set_in_process_start(start);
  if (!rig.start({"--start-joints", "0.1,-0.2,0.3,0.9,-0.1,0.8,0.2"})) return;
  const auto q = joints_of(*rig.arm);
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(start[i], q[i], 1e-6);
  // The report carries it too.
  CHECK(eventually([&] { return std::fabs(rig.arm->angles[3] - 0.9) < 1e-6; }, 2.0));
}

TEST(XarmSdk, JointMotionWaitsForCompletion) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(0);
  fp32 target[7] = {0.5, -0.3, 0.2, 0.8, 0.1, 1.0, -0.4};
  const fp32 speed = 1.0f;  // rad/s: the largest joint travel is 1.0 rad (joint 6)
  const auto t0 = Clock::now();
  CHECK_EQUAL(0, timed("set_servo_angle_wait", [&] {
                return arm.set_servo_angle(target, speed, 10.0f, 0.0f, true, 10.0f);
              }));
  const double took = seconds_since(t0);
  CHECK_TEXT(took >= 0.95, ("joint move returned after " + std::to_string(took) + " s").c_str());
  CHECK_TEXT(took < 3.0, ("joint move returned after " + std::to_string(took) + " s").c_str());
  const auto q = joints_of(arm);
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(target[i], q[i], 1e-4);
  int cmdnum = -1;
  CHECK_EQUAL(0, timed("get_cmdnum", [&] { return arm.get_cmdnum(&cmdnum); }));
  CHECK_EQUAL(0, cmdnum);
  int state = 0;
  CHECK_EQUAL(0, arm.get_state(&state));
  CHECK_EQUAL(2, state);  // ready: the queue ran empty
}

TEST(XarmSdk, QueuedMovesCountInCmdnum) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(0);
  fp32 a[7] = {0.4, 0, 0, 0.4, 0, 0.4, 0};
  fp32 b[7] = {0, 0, 0, 0.4, 0, 0.4, 0};
  CHECK_EQUAL(0, arm.set_servo_angle(a, 0.5f, 10.0f, 0.0f, false));
  CHECK_EQUAL(0, arm.set_servo_angle(b, 0.5f, 10.0f, 0.0f, false));
  int cmdnum = 0;
  CHECK_EQUAL(0, arm.get_cmdnum(&cmdnum));
  CHECK_EQUAL(2, cmdnum);
  // The moving state and cmdnum reach the SDK through the rich report.
  CHECK(eventually([&] { return arm.state == 1 && arm.cmd_num >= 1; }, 1.0));
  CHECK(eventually([&] { return arm.state == 2 && arm.cmd_num == 0; }, 5.0));
}

TEST(XarmSdk, CartesianMotionWaitsForCompletion) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(0);
  // From the zero pose (206, 0, 120.5) mm, pointing down, 100 mm forward and 150 mm up.
  fp32 pose[6] = {306.0f, 0.0f, 270.5f, static_cast<fp32>(M_PI), 0.0f, 0.0f};
  const auto t0 = Clock::now();
  CHECK_EQUAL(0, timed("set_position_wait", [&] {
                return arm.set_position(pose, -1.0f, 200.0f, 2000.0f, 0.0f, true, 10.0f);
              }));
  const double took = seconds_since(t0);  // 180.3 mm at 200 mm/s
  CHECK_TEXT(took >= 0.85, ("line move returned after " + std::to_string(took) + " s").c_str());
  fp32 now[6] = {0};
  CHECK_EQUAL(0, timed("get_position", [&] { return arm.get_position(now); }));
  DOUBLES_EQUAL(306.0, now[0], 0.2);
  DOUBLES_EQUAL(0.0, now[1], 0.2);
  DOUBLES_EQUAL(270.5, now[2], 0.2);
  DOUBLES_EQUAL(M_PI, std::fabs(now[3]), 2e-3);
  // The reported TCP pose agrees once the next rich report is in.
  CHECK(eventually([&] { return std::fabs(arm.position[2] - 270.5f) < 0.2f; }, 1.0));
}

TEST(XarmSdk, ServoJStreamingTracks) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(1);
  // 2 s of a 100 Hz stream: joint 1 ramps to 0.4 rad, joint 4 to 0.6 rad.
  fp32 q[7] = {0};
  for (int k = 1; k <= 200; ++k) {
    q[0] = 0.4f * static_cast<fp32>(k) / 200.0f;
    q[3] = 0.6f * static_cast<fp32>(k) / 200.0f;
    const int rc = timed("set_servo_angle_j", [&] { return arm.set_servo_angle_j(q); });
    // The code and the controller's error say which rule refused the command.
    CHECK_EQUAL_TEXT(0, rc,
                     ("command " + std::to_string(k) + ": code " + std::to_string(rc) +
                      ", controller error " + std::to_string(arm.error_code))
                         .c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(eventually(
      [&] {
        const auto now = joints_of(arm);
        return std::fabs(now[0] - 0.4f) < 1e-4 && std::fabs(now[3] - 0.6f) < 1e-4;
      },
      1.0));
}

TEST(XarmSdk, ServoCartesianStreamingTracks) {
  if (!rig.start({"--start-joints", "0,0,0,0.8,0,0.8,0"})) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(1);
  fp32 start[6] = {0};
  CHECK_EQUAL(0, arm.get_position(start));
  fp32 pose[6];
  std::copy(start, start + 6, pose);
  for (int k = 1; k <= 100; ++k) {  // 50 mm along y in 1 s
    pose[1] = start[1] + 0.5f * static_cast<fp32>(k);
    CHECK_EQUAL(0, timed("set_servo_cartesian", [&] { return arm.set_servo_cartesian(pose); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(eventually(
      [&] {
        fp32 now[6] = {0};
        arm.get_position(now);
        return std::fabs(now[1] - pose[1]) < 0.2f && std::fabs(now[0] - start[0]) < 0.2f &&
               std::fabs(now[2] - start[2]) < 0.2f;
      },
      1.0));
}

TEST(XarmSdk, ForwardAndInverseKinematics) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  fp32 zero[7] = {0};
  fp32 pose[6] = {0};
  CHECK_EQUAL(
      0, timed("get_forward_kinematics", [&] { return arm.get_forward_kinematics(zero, pose); }));
  // Hand calculation from the link lengths: a3 + a4 + a6 = 206, d1 + d3 - d5 - d7 = 120.5 mm.
  DOUBLES_EQUAL(206.0, pose[0], 0.1);
  DOUBLES_EQUAL(0.0, pose[1], 0.1);
  DOUBLES_EQUAL(120.5, pose[2], 0.1);
  DOUBLES_EQUAL(M_PI, std::fabs(pose[3]), 1e-3);
  fp32 q[7] = {0.3f, -0.4f, 0.2f, 0.9f, -0.1f, 1.1f, 0.5f};
  CHECK_EQUAL(0, arm.get_forward_kinematics(q, pose));
  fp32 solved[7] = {0};
  CHECK_EQUAL(
      0, timed("get_inverse_kinematics", [&] { return arm.get_inverse_kinematics(pose, solved); }));
  fp32 again[6] = {0};
  CHECK_EQUAL(0, arm.get_forward_kinematics(solved, again));
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(pose[i], again[i], 0.1);
  // Out of reach: the controller refuses the query (the SDK's INVALID), no fault is raised.
  fp32 far[6] = {2000.0f, 0, 0, static_cast<fp32>(M_PI), 0, 0};
  CHECK(arm.get_inverse_kinematics(far, solved) != 0);
  int err_warn[2] = {-1, -1};
  CHECK_EQUAL(0, arm.get_err_warn_code(err_warn));
  CHECK_EQUAL(0, err_warn[0]);
}

TEST(XarmSdk, JointStatesCarryVelocityAndEffort) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(0);
  fp32 pos[7], vel[7], eff[7];
  CHECK_EQUAL(0, timed("get_joint_states", [&] { return arm.get_joint_states(pos, vel, eff); }));
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(0.0, vel[i], 1e-6);
  // At rest the shoulder holds the arm: an effort, not zero.
  CHECK(std::fabs(eff[1]) > 1.0f);
  fp32 target[7] = {1.5f, 0, 0, 0, 0, 0, 0};
  CHECK_EQUAL(0, arm.set_servo_angle(target, 1.0f, 10.0f, 0.0f, false));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  CHECK_EQUAL(0, arm.get_joint_states(pos, vel, eff));
  // Joint 1 moves at the commanded 1 rad/s, the others stand.
  DOUBLES_EQUAL(1.0, vel[0], 0.05);
  for (int i = 1; i < 7; ++i) DOUBLES_EQUAL(0.0, vel[i], 1e-6);
}

TEST(XarmSdk, ErrorStopsMotionUntilCleared) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  rig.bring_up(1);
  // Joint 2 beyond its 2.0944 rad limit: the controller raises error 23 and stops.
  fp32 q[7] = {0, 2.2f, 0, 0, 0, 0, 0};
  arm.set_servo_angle_j(q);
  CHECK(eventually([&] { return arm.error_code == 23; }, 1.0));  // through the rich report
  CHECK(arm.has_error());
  int err_warn[2] = {0, 0};
  CHECK_EQUAL(0, arm.get_err_warn_code(err_warn));
  CHECK_EQUAL(23, err_warn[0]);
  int state = 0;
  CHECK_EQUAL(0, arm.get_state(&state));
  CHECK_EQUAL(4, state);
  // Refused while the error stands.
  fp32 small[7] = {0.01f, 0, 0, 0, 0, 0, 0};
  CHECK(arm.set_servo_angle_j(small) != 0);
  CHECK_EQUAL(0, timed("clean_error", [&] { return arm.clean_error(); }));
  CHECK_EQUAL(0, arm.get_err_warn_code(err_warn));
  CHECK_EQUAL(0, err_warn[0]);
  CHECK(eventually([&] { return arm.error_code == 0; }, 1.0));
  // Motion needs a new bring-up after an error, then works.
  rig.bring_up(1);
  CHECK_EQUAL(0, arm.set_servo_angle_j(small));
  CHECK(eventually([&] { return std::fabs(joints_of(arm)[0] - 0.01f) < 1e-5; }, 1.0));
}

TEST(XarmSdk, RefusalsOutsideTheirMode) {
  if (!rig.start()) return;
  XArmAPI& arm = *rig.arm;
  // Before motion is enabled: not ready (the SDK's STATE_NOT_READY).
  fp32 q[7] = {0.1f, 0, 0, 0, 0, 0, 0};
  CHECK_EQUAL(9, arm.set_servo_angle(q, 0.5f, 10.0f, 0.0f, false));
  rig.bring_up(0);
  // servo_j in position mode is invalid (the SDK's INVALID = 10).
  CHECK_EQUAL(10, arm.set_servo_angle_j(q));
  // A joint move beyond the limits raises error 23.
  fp32 far[7] = {0, 0, 0, 4.5f, 0, 0, 0};
  arm.set_servo_angle(far, 0.5f, 10.0f, 0.0f, false);
  int err_warn[2] = {0, 0};
  CHECK_EQUAL(0, arm.get_err_warn_code(err_warn));
  CHECK_EQUAL(23, err_warn[0]);
}

// The fault options of the emulator (MockServer's injection API, which `ace emu xarm` serves)
// as the SDK sees them: warnings, controller errors and a dropped connection.
TEST(XarmSdk, InjectedFaultsReachTheSdk) {
  std::string why;
  if (under_qemu_user(why) || !ace::conformance::enter_private_netns(why)) {
    ace::test_support::report_skip(why);
    return;
  }
  ace::xarm::MockServerOptions o;
  o.control_port = 502;
  o.report_port = 30003;
  o.normal_port = 30001;
  o.rich_port = 30002;
  ace::xarm::MockServer server;
  const ace::Status started = server.start(o);
  CHECK_TEXT(started.is_ok(), started.message().c_str());
  XArmAPI* arm = kept_alive(new XArmAPI("127.0.0.1", true));
  CHECK(arm->is_connected());
  server.inject_warning(11);
  CHECK(eventually([&] { return arm->warn_code == 11; }, 1.0));
  CHECK(arm->has_warn());
  CHECK_EQUAL(0, timed("clean_warn", [&] { return arm->clean_warn(); }));
  CHECK(eventually([&] { return arm->warn_code == 0; }, 1.0));
  server.inject_error(31);
  CHECK(eventually([&] { return arm->error_code == 31; }, 1.0));
  CHECK_EQUAL(0, arm->clean_error());
  server.drop_connections();
  CHECK(eventually([&] { return !arm->is_connected(); }, 3.0));
  server.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

#else  // no SDK

TEST_GROUP(XarmSdk){};

TEST(XarmSdk, NeedsTheVendorSdk) {
  ace::test_support::report_skip(
      "xArm-CPLUS-SDK not found: set ACE_VENDOR_SDKS to a folder holding xArm-CPLUS-SDK/ "
      "(or place it in ../shared/vendor) and rebuild");
}

#endif
