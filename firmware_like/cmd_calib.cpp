// `ace calib exo`: guided zero-offset calibration of one exoskeleton arm, and `--verify`, which
// shows live joint angles and the wrist pose through the arm's kinematic model.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>

#include "calib/calibration_file.hpp"
#include "calib/exo_calibrator.hpp"
#include "firmware_like/cli.hpp"
#include "firmware_like/clock.hpp"
#include "firmware_like/commands.hpp"
#include "firmware_like/stop_signal.hpp"
#include "hal/dynamixel/exo_bus.hpp"
#include "pipeline/kinematics/forward_kinematics.hpp"
#include "pipeline/kinematics/model.hpp"
#include "pipeline/kinematics/model_yaml.hpp"

namespace ace::cmd {

namespace {

constexpr cli::Option kOptions[] = {
    {"port", "PATH", "the arm's U2D2, best by /dev/serial/by-id/… path (required)"},
    {"arm", "SIDE", "left | right", "right"},
    {"baud", "BPS", "bus rate", "1000000"},
    {"out", "FILE", "calibration file to write (default: per adapter, see docs/exoskeleton.md)"},
    {"snap-quarter-turn", nullptr, "round offsets to multiples of 90° (horns on quarter turns)"},
    {"timeout", "SECONDS", "give up when the procedure has not finished by then", "180"},
    {"verify", nullptr, "show live joint angles and the wrist pose with a calibration"},
    {"calibration", "FILE", "with --verify: the calibration to use (default: per adapter)"},
    {"model", "FILE", "with --verify: the arm model (default: robots/exo/<arm>_arm.yaml)"},
    {"seconds", "N", "with --verify: stop after N seconds (0: until Ctrl-C)", "0"},
};

constexpr const char* kJointNames[dxl::kExoJoints] = {"1 (shoulder, at the base)",
                                                      "2 (shoulder, upper arm)",
                                                      "3 (upper-arm roll)",
                                                      "4 (elbow)",
                                                      "5 (forearm)",
                                                      "6 (wrist)"};

int fail(const Status& s) {
  std::fprintf(stderr, "ace calib exo: %s\n", s.message().c_str());
  return 2;
}

// Redraws only when the bar would change, so a log file gets a few lines, not thousands.
void bar(const char* label, double fraction) {
  static int last = -1;
  const int step = static_cast<int>(fraction * 20);
  if (step == last) return;
  last = step;
  const int width = 30;
  const int filled =
      static_cast<int>(std::lround(std::fmin(1.0, std::fmax(0.0, fraction)) * width));
  std::printf("\r  %-46s [%.*s%*s] %3.0f%%", label, filled, "##############################",
              width - filled, "", fraction * 100);
  std::fflush(stdout);
}

Status open_bus(const cli::Args& args, dxl::ExoBus& bus, const calib::ArmCalibration* cal) {
  long baud = 0;
  if (Status s = args.get_int("baud", baud); !s) return s;
  dxl::ExoBusConfig cfg;
  cfg.port = args.get("port");
  cfg.baud = static_cast<std::uint32_t>(baud);
  if (cal != nullptr) {
    cfg.ids = cal->ids;
    cfg.joints = cal->joints;
    cfg.calibrated_pose = cal->pose_rad;
  }
  Status s = bus.configure(cfg);
  for (const std::string& w : bus.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return s;
}

int calibrate(const cli::Args& args) {
  const std::string arm = args.get("arm");
  double timeout = 0;
  if (Status s = args.get_double("timeout", timeout); !s) return fail(s);
  dxl::ExoBus bus;
  if (Status s = open_bus(args, bus, nullptr); !s) return fail(s);
  calib::CalibrationPlan plan;  // the zero pose: the arm laid flat on the table
  plan.snap_quarter_turn = args.has("snap-quarter-turn");
  calib::ExoCalibrator cal;
  if (Status s = cal.start(plan); !s) return fail(s);

  std::printf("Calibrating the %s exoskeleton arm on %s.\n\n", arm.c_str(),
              args.get("port").c_str());
  std::printf(
      "Step 1: lay the arm flat on the table in its zero pose (docs/exoskeleton.md) and "
      "hold it still.\n");
  install_stop_signal_handlers();
  const Nanos t0 = monotonic_now();
  calib::CalibrationProgress shown{calib::CalibrationStep::HoldStill, -1, 0};
  while (!cal.done()) {
    if (stop_requested()) return fail(Status::error("stopped; nothing was written"));
    if (static_cast<double>(monotonic_now() - t0) * 1e-9 > timeout) {
      return fail(Status::error("not finished after " + std::to_string(static_cast<int>(timeout)) +
                                " s; nothing was written (--timeout sets the limit)"));
    }
    const dxl::CycleResult r = bus.cycle();
    if (!r.fresh) {
      usleep(2000);
      continue;
    }
    const calib::CalibrationProgress p = cal.feed(bus.last_good());
    if (p.step != shown.step || p.joint != shown.joint) {
      std::printf("\n");
      if (p.step == calib::CalibrationStep::MoveJoint) {
        std::printf("Step 2.%d: turn joint %s in its positive direction by about 20°.\n",
                    p.joint + 1, kJointNames[p.joint]);
      } else if (p.step == calib::CalibrationStep::ReturnToRest) {
        std::printf("          now put it back where it was.\n");
      }
      shown = p;
    }
    const char* label = p.step == calib::CalibrationStep::HoldStill   ? "holding still"
                        : p.step == calib::CalibrationStep::MoveJoint ? "turning"
                                                                      : "returning";
    if (!cal.done()) bar(label, p.fraction);
    usleep(5000);
  }
  calib::ArmCalibration result;
  result.adapter = bus.port().requested_path();
  result.arm = arm;
  result.pose_rad = plan.pose_rad;
  result.joints = cal.result();
  const std::string out =
      args.has("out") ? args.get("out") : calib::default_calibration_path(result.adapter);
  if (std::string dir = out.substr(0, out.find_last_of('/')); !dir.empty() && dir != out) {
    const std::string cmd = "mkdir -p '" + dir + "'";
    if (std::system(cmd.c_str()) != 0) return fail(Status::error("cannot create " + dir));
  }
  if (Status s = calib::save_calibration(out, result); !s) return fail(s);
  std::printf("\n\nDone. Joint signs and offsets:\n");
  for (std::size_t j = 0; j < dxl::kExoJoints; ++j) {
    std::printf("  joint %zu: sign %+d, offset %+.4f rad (%+.1f°)\n", j + 1, result.joints[j].sign,
                result.joints[j].offset_rad, result.joints[j].offset_rad * 180 / std::numbers::pi);
  }
  std::printf("Written to %s. Check it with: ace calib exo --verify --port %s\n", out.c_str(),
              result.adapter.c_str());
  return 0;
}

int verify(const cli::Args& args) {
  const std::string arm = args.get("arm");
  calib::ArmCalibration cal;
  const std::string path = args.has("calibration")
                               ? args.get("calibration")
                               : calib::default_calibration_path(args.get("port"));
  if (Status s = calib::load_calibration(path, cal); !s) return fail(s);
  const std::string model_path =
      args.has("model") ? args.get("model") : "robots/exo/" + cal.arm + "_arm.yaml";
  kinematics::ModelSpec spec;
  kinematics::Model<8> model;
  if (Status s = kinematics::load_model_file(model_path, spec); !s) return fail(s);
  if (Status s = model.build(spec); !s) return fail(s);
  kinematics::Data<8> data;
  double seconds = 0;
  if (Status s = args.get_double("seconds", seconds); !s) return fail(s);
  dxl::ExoBus bus;
  if (Status s = open_bus(args, bus, &cal); !s) return fail(s);
  std::printf("Live %s arm on %s with %s (Ctrl-C stops):\n", cal.arm.c_str(),
              args.get("port").c_str(), path.c_str());
  install_stop_signal_handlers();
  const Nanos t0 = monotonic_now();
  while (!stop_requested()) {
    if (seconds > 0 && static_cast<double>(monotonic_now() - t0) * 1e-9 > seconds) break;
    const dxl::CycleResult r = bus.cycle();
    const dxl::ExoSample& s = bus.last_good();
    Eigen::Matrix<double, 6, 1> q;
    for (std::size_t j = 0; j < dxl::kExoJoints; ++j) q[static_cast<int>(j)] = s.q_rad[j];
    if (!kinematics::forward_kinematics(model, data, q)) continue;
    std::printf("\r  q [deg]");
    for (std::size_t j = 0; j < dxl::kExoJoints; ++j) {
      std::printf(" %7.1f", s.q_rad[j] * 180 / std::numbers::pi);
    }
    const Eigen::Vector3d& p = data.tip_position;
    std::printf("   wrist [m] %+.3f %+.3f %+.3f   %s   ", p.x(), p.y(), p.z(),
                r.fresh ? "ok   " : dxl::exo_fault_name(r.fault));
    std::fflush(stdout);
    usleep(50'000);
  }
  std::printf("\n");
  return 0;
}

}  // namespace

int calib(int argc, char** argv, int first) {
  const bool help_only = first < argc && (std::strcmp(argv[first], "--help") == 0 ||
                                          std::strcmp(argv[first], "-h") == 0);
  if (first >= argc || help_only) {
    std::printf(
        "usage: ace calib exo [options]\n\n"
        "  exo        zero-offset calibration of an exoskeleton arm (and --verify)\n\n"
        "'ace calib exo --help' lists its options.\n");
    return help_only ? 0 : 2;
  }
  if (std::strcmp(argv[first], "exo") != 0) {
    std::fprintf(stderr, "ace calib: unknown target '%s' (known: exo)\n", argv[first]);
    return 2;
  }
  cli::Args args;
  if (Status s = args.parse(argc, argv, first + 1, kOptions); !s) return fail(s);
  if (args.help_requested()) {
    cli::print_help("ace calib exo --port PATH [options]",
                    "Guided calibration of one exoskeleton arm: hold it in the zero pose, then\n"
                    "turn each joint a little in its positive direction; writes the arm's\n"
                    "calibration file. --verify shows live angles and the wrist pose instead.",
                    kOptions);
    return 0;
  }
  if (!args.has("port")) return fail(Status::error("--port is required (see --help)"));
  const std::string arm = args.get("arm");
  if (arm != "left" && arm != "right") return fail(Status::error("--arm must be left or right"));
  return args.has("verify") ? verify(args) : calibrate(args);
}

}  // namespace ace::cmd
