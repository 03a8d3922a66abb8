// MuJoCo world and offscreen renderer: every platform's model builds and loads, actuators reach
// their targets, and frames show the arm (rendered headless through EGL).

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "hal/sim/mujoco_world.hpp"
#include "hal/sim/sim_presets.hpp"
#include "hal/sim/sim_renderer.hpp"
#include "robots/kinematics/model_yaml.hpp"
#include "test/common/rgb_checks.hpp"
#include "test/common/sanitizer.hpp"
#include "test/sim/sim_test_util.hpp"

#ifdef ACE_TEST_UNDER_ASAN
#include <sanitizer/lsan_interface.h>
#define ACE_TEST_UNDER_LSAN 1
#endif

#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::sim;

#ifdef ACE_HAVE_MUJOCO

// Under the sanitizers: Mesa's GL driver and LLVM (uninstrumented) keep process-wide
// allocations and run their own rasteriser threads; neither is this code's to report.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:swrast_dri.so\nleak:libLLVM\nleak:libEGL_mesa\nleak:libglapi\n";
}
extern "C" const char* __tsan_default_suppressions() {
  return "called_from_lib:swrast_dri.so\ncalled_from_lib:libLLVM-15.so.1\n"
         "called_from_lib:libEGL_mesa.so.0\ncalled_from_lib:libglapi.so.0\n";
}

namespace {

kinematics::Chain chain_of(const std::string& relative) {
  kinematics::ModelSpec spec;
  CHECK_TRUE(kinematics::load_model_file(test::project_root() + "/" + relative, spec).is_ok());
  kinematics::Chain chain;
  CHECK_TRUE(kinematics::build_chain(spec, {}, chain).is_ok());
  return chain;
}

[[maybe_unused]] void pause_leak_checks(bool pause) {
#ifdef ACE_TEST_UNDER_LSAN
  if (pause) {
    __lsan_disable();
  } else {
    __lsan_enable();
  }
#else
  (void)pause;
#endif
}

// The helpers below are unused under TSan, which leaves the renderer tests out.
[[maybe_unused]] robot::RobotState franka_state(double j1) {
  robot::RobotState s;
  s.arm_count = 7;
  s.hand_count = 1;
  const double q[7] = {j1, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8};
  for (int i = 0; i < 7; ++i) s.arm[static_cast<std::size_t>(i)] = q[i];
  s.hand[0] = 1.0;
  return s;
}

}  // namespace

TEST_GROUP(MujocoWorld){};

TEST(MujocoWorld, EveryPresetModelLoads) {
  for (const SimPreset& p : sim_presets()) {
    MujocoWorld world;
    MjcfOptions o;
    o.hand_joints = p.hand_count;
    const Status s = world.load(chain_of(p.model_path), o);
    CHECK_TEXT(s.is_ok(), (std::string(p.name) + ": " + s.message()).c_str());
    CHECK_EQUAL(p.hand_count, world.hand_joints());
  }
}

TEST(MujocoWorld, PosingSetsExactJointValues) {
  MujocoWorld world;
  CHECK_TRUE(world.load(chain_of("robots/franka_panda/panda.yaml")).is_ok());
  const double q[7] = {0.3, -0.2, 0.1, -1.5, 0.2, 1.4, -0.4};
  world.set_pose(q, {});
  double back[7] = {};
  world.arm_values(back);
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(q[i], back[i], 1e-12);
}

TEST(MujocoWorld, StepsTowardsItsActuatorTargets) {
  MujocoWorld world;
  CHECK_TRUE(world.load(chain_of("robots/xarm7/xarm7.yaml")).is_ok());
  const double target[7] = {0.5, 0.2, -0.3, 0.8, 0.0, 0.4, 0.1};
  const double open[1] = {1.0};
  world.set_targets(target, open);
  world.step(3000);
  DOUBLES_EQUAL(3.0, world.time(), 1e-9);
  double q[7] = {};
  world.arm_values(q);
  for (int i = 0; i < 7; ++i) DOUBLES_EQUAL(target[i], q[i], 0.02);
}

TEST(MujocoWorld, AnEmptyChainIsRefused) {
  MujocoWorld world;
  const Status s = world.load(kinematics::Chain{});
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("empty", s.message().c_str());
}

// Left out under TSan: EGL loads and unloads Mesa's uninstrumented driver, and TSan stops the
// process when such a library is unloaded. The release and ASan variants run these tests.
#ifndef ACE_TEST_UNDER_TSAN
// Mesa's llvmpipe keeps process-wide LLVM state (pass registry, code caches) from its first
// context on, and a few bytes per context after that: CppUTest would report those as leaks.
// Under ASan, LeakSanitizer would report the same: llvmpipe's JIT code allocates what it keeps,
// from frames without a module to name in a suppression, so leak checking pauses per test.
TEST_GROUP(SimRenderer){void setup() override{IGNORE_ALL_LEAKS_IN_TEST();
pause_leak_checks(true);
}
void teardown() override {
  pause_leak_checks(false);
}
}
;

TEST(SimRenderer, RendersTheArmHeadless) {
  SimRenderer r;
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  const Status s = r.open(test::project_root() + "/robots/franka_panda/panda.yaml", 1, o);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  RgbImage a;
  CHECK_TRUE(r.render(franka_state(0.0), a).is_ok());
  CHECK_EQUAL(320, a.width);
  CHECK_EQUAL(240, a.height);
  CHECK_EQUAL(320u * 240u * 3u, a.rgb.size());
  const double fg = ace::test_image::foreground_fraction(a.rgb);
  CHECK_TEXT(fg > 0.02 && fg < 0.98, std::to_string(fg).c_str());
  // Turning the base joint moves the arm in the picture.
  RgbImage b;
  CHECK_TRUE(r.render(franka_state(1.2), b).is_ok());
  CHECK(ace::test_image::differing_pixels(a.rgb, b.rgb) > 500);
  // The same state renders the same picture.
  RgbImage c;
  CHECK_TRUE(r.render(franka_state(0.0), c).is_ok());
  CHECK_EQUAL(0u, ace::test_image::differing_pixels(a.rgb, c.rgb));
}

TEST(SimRenderer, WritesAPng) {
  SimRenderer r;
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  CHECK_TRUE(r.open(test::project_root() + "/robots/gr1/left_arm.yaml", 1, o).is_ok());
  robot::RobotState st;
  st.arm_count = 7;
  RgbImage im;
  CHECK_TRUE(r.render(st, im).is_ok());
  const std::string path = "/tmp/ace_sim_render_" + std::to_string(getpid()) + ".png";
  CHECK_TRUE(write_png(path, im).is_ok());
  std::ifstream f(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  CHECK(bytes.size() > 33);
  STRCMP_EQUAL("\x89PNG\r\n\x1a\n", bytes.substr(0, 8).c_str());
  // IHDR: big-endian width and height at offsets 16 and 20.
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  CHECK_EQUAL(160, be32(16));
  CHECK_EQUAL(120, be32(20));
}

TEST(SimRenderer, BadInputIsAClearError) {
  SimRenderer r;
  Status s = r.open("/nonexistent/arm.yaml", 1);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("/nonexistent/arm.yaml", s.message().c_str());
  RenderOptions o;
  o.width = 0;
  s = r.open(test::project_root() + "/robots/xarm7/xarm7.yaml", 1, o);
  CHECK_FALSE(s.is_ok());
  RgbImage im;
  CHECK_FALSE(r.render(robot::RobotState{}, im).is_ok());
  CHECK_FALSE(write_png("/nonexistent/dir/x.png", im).is_ok());
  im.width = 2;
  im.height = 2;
  im.rgb.assign(12, 0);
  s = write_png("/nonexistent/dir/x.png", im);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("cannot create", s.message().c_str());
}
#endif  // ACE_TEST_UNDER_TSAN

#else  // a build without MuJoCo (the ARM64 cross build): the API says so clearly

TEST_GROUP(SimRendererUnavailable){};

TEST(SimRendererUnavailable, OpenAndLoadFailWithAClearMessage) {
  SimRenderer r;
  const Status s = r.open(test::project_root() + "/robots/franka_panda/panda.yaml", 1);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("no MuJoCo", s.message().c_str());
  MujocoWorld world;
  CHECK_FALSE(world.load(kinematics::Chain{}).is_ok());
}

#endif
