// Workspace calibration end to end: an emulated exoskeleton arm steps through known poses on a
// pty; the recorder (and `ace calib workspace` itself) reads them through the real bus driver
// and the arm's FK, and must find exactly those poses' wrist extremes and Algorithm 1's scale
// and offset. Also the file: round trip, hand-worked Algorithm 1 numbers, and clear errors.

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "calib/calibration_file.hpp"
#include "calib/workspace_file.hpp"
#include "calib/workspace_recorder.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "hal/dynamixel/emulator.hpp"
#include "robots/kinematics/model_yaml.hpp"
#include "test/dynamixel/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::calib;

namespace {

constexpr double kWorkspaceTick = 2 * std::numbers::pi / 4096;

std::string source_path(const std::string& relative) {
  const char* root = std::getenv("ACE_SOURCE_ROOT");
  return (root != nullptr ? std::string(root) + "/" : std::string()) + relative;
}

[[maybe_unused]] const bool kWorkspaceYamlWarmedUp = [] {
  WorkspaceCalibration c;
  c.arm = "left";
  (void)parse_workspace_calibration(format_workspace_calibration(c), "warm-up", c);
  (void)parse_workspace_calibration("a: [unclosed\n", "warm-up", c);
  (void)parse_workspace_calibration("{a: [1, {b: c}]}\n", "warm-up", c);
  kinematics::ModelSpec spec;
  (void)kinematics::load_model_file(source_path("robots/exo/right_arm.yaml"), spec);
  return true;
}();

// Four poses of the right arm, every angle a whole number of encoder ticks so the bus reads
// them exactly; each is held for 0.4 s, then the arm jumps to the next.
constexpr int kPoseTicks[4][6] = {{0, 0, 0, 0, 0, 0},
                                  {300, -200, 100, 400, -150, 50},
                                  {-350, 250, -120, 600, 200, -80},
                                  {150, 300, 250, 150, -300, 120}};
constexpr double kHold = 0.4;

dxl::AngleSource stepping_poses() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 4; ++k) {
    for (double t : {k * kHold, (k + 1) * kHold}) {
      std::vector<double> row = {k == 3 && t > 3 * kHold ? 100.0 : t};
      for (int j = 0; j < 6; ++j) row.push_back(kPoseTicks[k][j] * kWorkspaceTick);
      rows.push_back(row);
    }
  }
  return dxl::table_motion(rows);
}

// The wrist extremes of the four poses, through the arm model directly.
void expected_extents(Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  kinematics::ModelSpec spec;
  CHECK_TRUE(kinematics::load_model_file(source_path("robots/exo/right_arm.yaml"), spec).is_ok());
  kinematics::Model<8> model;
  CHECK_TRUE(model.build(spec).is_ok());
  kinematics::Data<8> data;
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix<double, 6, 1> q;
    for (int j = 0; j < 6; ++j) q[j] = kPoseTicks[k][j] * kWorkspaceTick;
    CHECK_TRUE(kinematics::forward_kinematics(model, data, q));
    lo = k == 0 ? data.tip_position : lo.cwiseMin(data.tip_position);
    hi = k == 0 ? data.tip_position : hi.cwiseMax(data.tip_position);
  }
}

void check_algorithm_one(const WorkspaceCalibration& c, const Eigen::Vector3d& lo,
                         const Eigen::Vector3d& hi) {
  CHECK_TRUE((c.position_min - lo).norm() < 1e-9);
  CHECK_TRUE((c.position_max - hi).norm() < 1e-9);
  const Eigen::Vector3d center = 0.5 * (lo + hi);
  const double radius = (hi - center).minCoeff();
  const double scale = c.robot_radius / radius;
  CHECK_TRUE((c.mapping.human_center - center).norm() < 1e-9);
  DOUBLES_EQUAL(radius, c.mapping.human_radius, 1e-9);
  DOUBLES_EQUAL(scale, c.mapping.control_scale, 1e-9 * scale);
  CHECK_TRUE((c.mapping.offset - (c.robot_center - scale * center)).norm() < 1e-9 * scale);
}

}  // namespace

TEST_GROUP(WorkspaceCalibration) {
  dxl::test::TempDir dir;
};

TEST(WorkspaceCalibration, RecorderFindsTheExtremesOfTheVisitedPoses) {
  dxl::EmulatorOptions o;
  o.motion = stepping_poses();
  dxl::Emulator emu;
  Status s = emu.start(o);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  dxl::ExoBus bus;
  dxl::ExoBusConfig cfg;
  cfg.port = emu.path();
  cfg.cycle_timeout_ns = 100'000'000;
  s = bus.configure(cfg);
  CHECK_TEXT(s.is_ok(), s.message().c_str());

  kinematics::ModelSpec spec;
  CHECK_TRUE(kinematics::load_model_file(source_path("robots/exo/right_arm.yaml"), spec).is_ok());
  WorkspaceRecorder rec;
  WorkspacePlan plan;
  plan.seconds = 4 * kHold + 0.1;
  plan.min_half_extent = 0.005;
  plan.robot_center = Eigen::Vector3d(0.25, 0.35, 0.5);
  plan.robot_radius = 0.5;
  CHECK_TRUE(rec.configure(spec, "right", plan).is_ok());
  double last_fraction = 0.0;
  for (int i = 0; i < 20000 && !rec.done(); ++i) {
    if (!bus.cycle().fresh) continue;
    const WorkspaceProgress p = rec.feed(bus.last_good());
    CHECK_TRUE(p.fraction >= last_fraction);  // progress only grows
    last_fraction = p.fraction;
    usleep(500);
  }
  emu.stop();
  CHECK_TRUE(rec.done());
  WorkspaceCalibration c;
  s = rec.result(c);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  Eigen::Vector3d lo, hi;
  expected_extents(lo, hi);
  check_algorithm_one(c, lo, hi);
  STRCMP_EQUAL("right", c.arm.c_str());
}

TEST(WorkspaceCalibration, CommandRecordsAndWritesTheFile) {
  dxl::EmulatorOptions o;
  o.motion = stepping_poses();
  dxl::Emulator emu;
  Status s = emu.start(o);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  ArmCalibration cal;  // servos mounted straight, zero at zero
  cal.arm = "right";
  cal.adapter = emu.path();
  const std::string cal_path = dir.path + "/right.yaml";
  CHECK_TRUE(save_calibration(cal_path, cal).is_ok());
  const std::string out = dir.path + "/ws/workspace_right.yaml";
  const std::string model = source_path("robots/exo/right_arm.yaml");
  std::vector<std::string> words = {
      "ace",     "calib", "workspace", "--port",    emu.path(), "--calibration", cal_path,
      "--model", model,   "--seconds", "1.7",       "--robot",  "xarm_ability",  "--min-extent",
      "0.005",   "--out", out,         "--timeout", "15"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  const int rc = cmd::calib(static_cast<int>(argv.size()), argv.data(), 2);
  emu.stop();
  CHECK_EQUAL(0, rc);
  WorkspaceCalibration c;
  s = load_workspace_calibration(out, c);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  // xarm_ability's right arm in normal mode: centre (0.25, 0.35, 0.5), radius 0.5.
  CHECK_TRUE((c.robot_center - Eigen::Vector3d(0.25, 0.35, 0.5)).norm() < 1e-12);
  DOUBLES_EQUAL(0.5, c.robot_radius, 1e-12);
  Eigen::Vector3d lo, hi;
  expected_extents(lo, hi);
  check_algorithm_one(c, lo, hi);
  CHECK_TRUE(c.samples > 100);
}

TEST(WorkspaceCalibration, CommandRefusesACalibrationOfTheOtherArm) {
  ArmCalibration cal;
  cal.arm = "left";
  const std::string cal_path = dir.path + "/left.yaml";
  CHECK_TRUE(save_calibration(cal_path, cal).is_ok());
  std::vector<std::string> words = {"ace",       "calib",         "workspace", "--port",
                                    "/dev/null", "--calibration", cal_path};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  CHECK_EQUAL(2, cmd::calib(static_cast<int>(argv.size()), argv.data(), 2));
}

TEST(WorkspaceCalibration, FileRoundTripAndHandWorkedAlgorithmOne) {
  // The mapping note's worked example: min (0.1, 0.2, 0.3), max (0.5, 0.6, 0.9), robot centre
  // (0.25, 0.35, 0.5), radius 0.5 -> centre (0.3, 0.4, 0.6), radius 0.2, scale 2.5, offset
  // (0.25 - 0.75, 0.35 - 1.0, 0.5 - 1.5).
  WorkspaceCalibration c;
  c.arm = "left";
  c.robot = "franka_gripper (normal)";
  c.samples = 1234;
  c.position_min = Eigen::Vector3d(0.1, 0.2, 0.3);
  c.position_max = Eigen::Vector3d(0.5, 0.6, 0.9);
  c.rotation_min = Eigen::Vector3d(-0.5, -0.4, -0.3);
  c.rotation_max = Eigen::Vector3d(0.6, 0.7, 0.8);
  c.robot_center = Eigen::Vector3d(0.25, 0.35, 0.5);
  c.robot_radius = 0.5;
  CHECK_TRUE(compute_mapping(c).is_ok());
  DOUBLES_EQUAL(0.2, c.mapping.human_radius, 1e-12);
  DOUBLES_EQUAL(2.5, c.mapping.control_scale, 1e-12);
  CHECK_TRUE((c.mapping.offset - Eigen::Vector3d(-0.5, -0.65, -1.0)).norm() < 1e-12);
  CHECK_TRUE((c.mapping.map(Eigen::Vector3d(0.3, 0.4, 0.6)) - c.robot_center).norm() < 1e-12);

  const std::string path = dir.path + "/ws.yaml";
  CHECK_TRUE(save_workspace_calibration(path, c).is_ok());
  CHECK_TRUE(save_workspace_calibration(path, c).is_ok());  // the second keeps a .bak
  CHECK_TRUE(std::filesystem::exists(path + ".bak"));
  WorkspaceCalibration back;
  const Status s = load_workspace_calibration(path, back);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  STRCMP_EQUAL("left", back.arm.c_str());
  STRCMP_EQUAL("franka_gripper (normal)", back.robot.c_str());
  CHECK_EQUAL(1234u, back.samples);
  CHECK_TRUE((back.rotation_max - c.rotation_max).norm() < 1e-12);
  DOUBLES_EQUAL(2.5, back.mapping.control_scale, 1e-12);
  CHECK_TRUE((back.mapping.offset - c.mapping.offset).norm() < 1e-12);
  CHECK_TRUE((back.mapping.target_center - c.robot_center).norm() < 1e-12);
}

TEST(WorkspaceCalibration, AnOffsetBeyondTenMetresStillRoundTrips) {
  // Found by workspace_file_fuzz: the derived offset was held to the 10 m bound of measured
  // positions, so a file the writer made was refused on reading. A z range of [-5.1, 0.4] with
  // y the narrowest axis (half-extent 0.14) and robot radius 0.751 gives scale 0.751 / 0.14 and
  // offset z = 0.3 + (0.751 / 0.14) * 2.35 = 12.906...: beyond 10 m, and correct.
  WorkspaceCalibration c;
  c.arm = "right";
  c.position_min = Eigen::Vector3d(-0.2, -0.03, -5.1);
  c.position_max = Eigen::Vector3d(0.3, 0.25, 0.4);
  c.robot_center = Eigen::Vector3d(0.4, 0.0, 0.3);
  c.robot_radius = 0.751;
  CHECK_TRUE(compute_mapping(c).is_ok());
  DOUBLES_EQUAL(0.3 + 0.751 / 0.14 * 2.35, c.mapping.offset.z(), 1e-9);
  WorkspaceCalibration back;
  const Status s = parse_workspace_calibration(format_workspace_calibration(c), "ws.yaml", back);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  CHECK_TRUE((back.mapping.offset - c.mapping.offset).norm() < 1e-9);
}

TEST(WorkspaceCalibration, FileErrorsNameTheLineAndKey) {
  WorkspaceCalibration c;
  c.arm = "right";
  c.position_min = Eigen::Vector3d(0.1, 0.2, 0.3);
  c.position_max = Eigen::Vector3d(0.5, 0.6, 0.9);
  c.robot_center = Eigen::Vector3d(0.25, 0.35, 0.5);
  c.robot_radius = 0.5;
  CHECK_TRUE(compute_mapping(c).is_ok());
  const std::string good = format_workspace_calibration(c);
  auto replaced = [&good](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  WorkspaceCalibration out;
  Status s = parse_workspace_calibration(replaced("control_scale: 2.5", "control_scale: 3"),
                                         "ws.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("ws.yaml:17: 'control_scale'") != std::string::npos);
  s = parse_workspace_calibration(replaced("arm: right", "arm: middle"), "ws.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("ws.yaml:5: 'arm'") != std::string::npos);
  s = parse_workspace_calibration(replaced("robot_radius: 0.5", "robot_radius: -1"), "ws.yaml",
                                  out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("radius") != std::string::npos);
  s = parse_workspace_calibration(replaced("position_max: [0.5,", "position_max: [0.05,"),
                                  "ws.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("position_max") != std::string::npos);
  s = parse_workspace_calibration(replaced("robot_center: [0.25, 0.35", "robot_center: [0.25"),
                                  "ws.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("'robot_center' must be a list of 3") != std::string::npos);
  // Found by workspace_file_fuzz: a robot radius of 1e125 m was accepted (and its mapping could
  // not be read back); positions and radii are bounded to 10 m, angles to 4 pi.
  s = parse_workspace_calibration(replaced("robot_radius: 0.5", "robot_radius: 1.1e125"), "ws.yaml",
                                  out);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("'robot_radius' must be in (0, 10] m") != std::string::npos,
             s.message().c_str());
  s = parse_workspace_calibration(replaced("robot_center: [0.25", "robot_center: [250"), "ws.yaml",
                                  out);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(
      s.message().find("'robot_center' must lie within [-10.0000, 10.0000] m") != std::string::npos,
      s.message().c_str());
  // Found by workspace_file_fuzz: a quote in the free-text robot name did not survive the writer.
  s = parse_workspace_calibration(replaced("robot: \"\"", "robot: x\"y"), "ws.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("'robot' must be plain text") != std::string::npos,
             s.message().c_str());
  s = load_workspace_calibration(dir.path + "/missing.yaml", out);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("ace calib workspace") != std::string::npos);
}

TEST(WorkspaceCalibration, TooSmallARangeIsRefusedNamingTheAxis) {
  kinematics::ModelSpec spec;
  CHECK_TRUE(kinematics::load_model_file(source_path("robots/exo/right_arm.yaml"), spec).is_ok());
  WorkspaceRecorder rec;
  WorkspacePlan plan;
  plan.seconds = 0.5;
  CHECK_TRUE(rec.configure(spec, "right", plan).is_ok());
  dxl::ExoSample s;
  for (int i = 1; i <= 100; ++i) {
    s.sequence = static_cast<std::uint64_t>(i);
    s.stamp_ns = i * 10'000'000LL;
    s.q_rad[0] = 0.3 * std::sin(i * 0.2);  // only the base joint turns: a horizontal arc
    rec.feed(s);
  }
  CHECK_TRUE(rec.done());
  WorkspaceCalibration c;
  const Status r = rec.result(c);
  CHECK_FALSE(r.is_ok());
  CHECK_TRUE(r.message().find("along") != std::string::npos);
  CHECK_TRUE(r.message().find("sweep") != std::string::npos);
}

TEST(WorkspaceCalibration, FeedDoesNotAllocateAndSkipsRepeatedSamples) {
  kinematics::ModelSpec spec;
  CHECK_TRUE(kinematics::load_model_file(source_path("robots/exo/right_arm.yaml"), spec).is_ok());
  WorkspaceRecorder rec;
  WorkspacePlan plan;
  plan.seconds = 100.0;
  CHECK_TRUE(rec.configure(spec, "right", plan).is_ok());
  dxl::ExoSample s;
  alloc::Scope scope;
  for (int i = 1; i <= 50; ++i) {
    s.sequence = static_cast<std::uint64_t>(i);
    s.stamp_ns = i * 1'000'000LL;
    s.q_rad[1] = 0.01 * i;
    rec.feed(s);
    rec.feed(s);  // same sequence: not a new sample
  }
  CHECK_EQUAL(0u, scope.allocations());
  CHECK_EQUAL(50u, rec.progress().samples);
}
