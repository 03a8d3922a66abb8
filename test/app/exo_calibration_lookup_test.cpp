// Which calibration `ace run` gives each exoskeleton arm (app/run/exo_calibration.hpp): the
// adapter's own file from `ace calib exo` without naming it, never the other arm's or another
// adapter's, and raw angles only when the configuration says so. Messages name the config file,
// the line and the key. Also the run-configuration reading of issue 22: repeated keys, the size
// cap while reading, and non-finite command-line numbers.

#include <stdlib.h>

#include <fstream>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/commands.hpp"
#include "app/run/exo_calibration.hpp"
#include "app/run/pipeline.hpp"
#include "app/run/run_config.hpp"
#include "calib/calibration_file.hpp"
#include "hal/dynamixel/emulator.hpp"
#include "test/app/run_child.hpp"
#include "test/dynamixel/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;

namespace {

constexpr const char* kLookupAdapter = "/dev/serial/by-id/usb-FTDI_lookup_left-if00-port0";

std::string serial_left_config(const std::string& extra) {
  return std::string(
             "platform: xarm7_ability\n"
             "exo:\n"
             "  source: serial\n"
             "  left: {port: ") +
         kLookupAdapter + extra +
         "}\n"
         "  right: {enabled: false}\n"
         "mapping: {right: {enabled: false}}\n";
}

Status resolve_text(const std::string& text, app::RunConfig& c, std::vector<std::string>& notes) {
  c = app::default_run_config();
  if (Status s = app::parse_run_config(text, "hw.yaml", c); !s) return s;
  return app::resolve_exo_calibrations(c, notes);
}

int run_words(std::vector<std::string> words) {
  words.insert(words.begin(), {"ace", "run"});
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return cmd::run(static_cast<int>(argv.size()), argv.data(), 2);
}

}  // namespace

TEST_GROUP(ExoCalibrationLookup) {
  dxl::test::TempDir dir;
  void setup() override {
    setenv("ACE_CALIB_DIR", dir.path.c_str(), 1);
  }
  void teardown() override {
    unsetenv("ACE_CALIB_DIR");
  }
};

TEST(ExoCalibrationLookup, AMissingCalibrationIsRefusedNamingTheFileLineAndKey) {
  app::RunConfig c;
  std::vector<std::string> notes;
  const Status s = resolve_text(serial_left_config(""), c, notes);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS(
      "hw.yaml:4: key 'exo.left.port': no calibration for the adapter "
      "/dev/serial/by-id/usb-FTDI_lookup_left-if00-port0",
      s.message().c_str());
  STRCMP_CONTAINS((dir.path + "/usb-FTDI_lookup_left-if00-port0.yaml").c_str(),
                  s.message().c_str());
  STRCMP_CONTAINS("ace calib exo --arm left --port", s.message().c_str());
  STRCMP_CONTAINS("exo.left.uncalibrated: true", s.message().c_str());
}

TEST(ExoCalibrationLookup, UncalibratedOnlyWhenSaidAndThenWarned) {
  app::RunConfig c;
  std::vector<std::string> notes;
  const Status s = resolve_text(serial_left_config(", uncalibrated: true"), c, notes);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  LONGS_EQUAL(1, notes.size());
  STRCMP_CONTAINS("WARNING: exo.left is UNCALIBRATED", notes[0].c_str());
  CHECK_TRUE(c.exo[0].calibration.empty());
  // Both at once is a contradiction.
  c = app::default_run_config();
  const Status both = app::parse_run_config(
      serial_left_config(", uncalibrated: true, calibration: x.yaml"), "hw.yaml", c);
  STRCMP_CONTAINS("hw.yaml:4: key 'exo.left.uncalibrated': contradicts exo.left.calibration",
                  both.message().c_str());
}

TEST(ExoCalibrationLookup, TheAdaptersOwnFileIsFoundAndTheOtherArmsRefused) {
  calib::ArmCalibration cal;
  cal.arm = "right";  // wrong: the left arm's adapter
  cal.adapter = kLookupAdapter;
  const std::string found = calib::default_calibration_path(kLookupAdapter);
  CHECK_TRUE(calib::save_calibration(found, cal).is_ok());
  app::RunConfig c;
  std::vector<std::string> notes;
  Status s = resolve_text(serial_left_config(""), c, notes);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("hw.yaml:4: key 'exo.left.port': the adapter's calibration:",
                  s.message().c_str());
  STRCMP_CONTAINS("made for the right exoskeleton arm, not the left arm", s.message().c_str());

  cal.arm = "left";
  cal.adapter = "/dev/serial/by-id/usb-FTDI_other-if00-port0";
  const std::string named = dir.path + "/named.yaml";
  CHECK_TRUE(calib::save_calibration(named, cal).is_ok());
  s = resolve_text(serial_left_config(", calibration: " + named), c, notes);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("hw.yaml:4: key 'exo.left.calibration':", s.message().c_str());
  STRCMP_CONTAINS("made for the adapter /dev/serial/by-id/usb-FTDI_other-if00-port0",
                  s.message().c_str());

  cal.adapter = kLookupAdapter;
  CHECK_TRUE(calib::save_calibration(found, cal).is_ok());
  notes.clear();
  s = resolve_text(serial_left_config(""), c, notes);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  STRCMP_EQUAL(found.c_str(), c.exo[0].calibration.c_str());
  LONGS_EQUAL(1, notes.size());
  STRCMP_CONTAINS("(found for the adapter)", notes[0].c_str());
}

TEST(ExoCalibrationLookup, TheEmulatedRigRefusesTheOtherArmsNamedCalibration) {
  calib::ArmCalibration cal;
  cal.arm = "right";
  const std::string path = dir.path + "/right.yaml";
  CHECK_TRUE(calib::save_calibration(path, cal).is_ok());
  app::RunConfig c = app::default_run_config();
  const Status p =
      app::parse_run_config("exo:\n  left: {calibration: " + path + "}\n", "sim.yaml", c);
  CHECK_TEXT(p.is_ok(), p.message().c_str());
  std::vector<std::string> notes;
  const Status s = app::resolve_exo_calibrations(c, notes);
  STRCMP_CONTAINS("sim.yaml:2: key 'exo.left.calibration'", s.message().c_str());
  STRCMP_CONTAINS("not the left arm", s.message().c_str());
}

TEST(ExoCalibrationLookup, RepeatedKeysAndEndlessFilesAreRefused) {
  app::RunConfig c = app::default_run_config();
  Status s = app::parse_run_config("robot: {velocity_scale: 0.2}\nplatform: x\nrobot: {}\n",
                                   "dup.yaml", c);
  STRCMP_CONTAINS("dup.yaml:3: key 'robot' appears twice (first on line 1)", s.message().c_str());
  s = app::parse_run_config("loops: {rate_hz: 500, rate_hz: 1000}\n", "dup.yaml", c);
  STRCMP_CONTAINS("dup.yaml:1: key 'loops.rate_hz' appears twice", s.message().c_str());
  s = app::load_run_config("/dev/zero", c);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("larger than 1024 KiB", s.message().c_str());
}

TEST(ExoCalibrationLookup, NonFiniteCommandLineNumbersNameTheOptionAndBound) {
  cli::Args args;
  constexpr cli::Option options[] = {{"rate", "HZ", "rate"}};
  char a0[] = "x", a1[] = "--rate", a2[] = "nan";
  char* argv[] = {a0, a1, a2};
  CHECK_TRUE(args.parse(3, argv, 1, options).is_ok());
  double v = 0;
  Status s = args.get_double("rate", v);
  STRCMP_CONTAINS("option --rate: 'nan' is not a finite number", s.message().c_str());
  char a3[] = "1e9";
  argv[2] = a3;
  cli::Args big;
  CHECK_TRUE(big.parse(3, argv, 1, options).is_ok());
  s = big.get_double("rate", v, 1.0, 20000.0);
  STRCMP_CONTAINS("option --rate: 1e9 is out of range (accepted: 1 to 20000)", s.message().c_str());
  for (const char* bad : {"nan", "inf", "-1", "1e300"}) {
    CHECK_EQUAL(2, run_words({"--rate", bad}));
    CHECK_EQUAL(2, run_words({"--vision-rate", bad}));
    CHECK_EQUAL(2, run_words({"--duration", bad}));
  }
}

TEST_GROUP(ExoCalibrationRun) {
  dxl::test::TempDir dir;
  void setup() override {
    MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
    setenv("ACE_CALIB_DIR", dir.path.c_str(), 1);
  }
  void teardown() override {
    unsetenv("ACE_CALIB_DIR");
    MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  }
};

TEST(ExoCalibrationRun, ThePipelineUsesTheAdaptersCalibrationOverTheWire) {
  dxl::EmulatorOptions o;
  o.zero_ticks = {100, 200, 300, 400, 500, 600};
  dxl::Emulator emu;
  Status s = emu.start(o);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  calib::ArmCalibration cal;
  cal.arm = "right";
  cal.adapter = emu.path();
  for (std::size_t j = 0; j < 6; ++j) cal.joints[j] = {j % 2 == 0 ? 1 : -1, 0.01 * (j + 1)};
  CHECK_TRUE(calib::save_calibration(calib::default_calibration_path(emu.path()), cal).is_ok());
  app::RunConfig c = app::default_run_config();
  s = app::parse_run_config("exo:\n  source: serial\n  left: {enabled: false}\n  right: {port: " +
                                emu.path() + "}\nmapping: {left: {enabled: false}}\n",
                            "wire.yaml", c);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  c.telemetry_file.clear();
  app::Pipeline p;
  s = p.build(c);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  STRCMP_EQUAL(calib::default_calibration_path(emu.path()).c_str(),
               p.config().exo[1].calibration.c_str());
  s = p.start();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  app_test::sleep_ms(200);
  p.stop();
  emu.stop();
  for (std::size_t j = 0; j < 6; ++j) {
    CHECK_EQUAL(cal.joints[j].sign, p.exo_stage(1)->bus().joint_calibration(j).sign);
    DOUBLES_EQUAL(cal.joints[j].offset_rad, p.exo_stage(1)->bus().joint_calibration(j).offset_rad,
                  1e-9);
  }
}

TEST(ExoCalibrationRun, AFailedTelemetryWriteExitsNonZero) {
  const std::string blocker = dir.path + "/a-file";
  { std::ofstream(blocker) << "not a folder\n"; }
  app_test::RunChild child;
  CHECK_TRUE(child.start(
      {"--duration", "0.5", "--no-keys", "--quiet", "--telemetry", blocker + "/latency.txt"},
      false));
  const int rc = child.wait_exit(60);
  if (rc != 1) FAIL(child.output().c_str());
  STRCMP_CONTAINS("ace run:", child.output().c_str());
}
