#include "app/run/ros_bridge.hpp"

#include <cmath>
#include <cstdio>

#include "app/run/joint_names.hpp"
#include "hal/robot/robot_error.hpp"

namespace ace::app {
namespace {

const char* const kSideName[2] = {"left", "right"};

}  // namespace

ros2::RosTopicsConfig ros_topics_config(Pipeline& pipeline) {
  const RunConfig& c = pipeline.config();
  ros2::RosTopicsConfig t;
  t.ros_namespace = c.ros2.ros_namespace;
  t.participant.domain = c.ros2.domain;
  t.participant.interface = c.ros2.interface;
  t.participant.loopback_only = c.ros2.loopback;
  t.rate_hz = c.ros2.rate_hz;
  t.diagnostics_hz = c.ros2.diagnostics_hz;
  t.estop_topic = c.ros2.estop;
  t.hardware_id = c.platform;
  for (int r = 0; r < 2; ++r) {
    const RobotStage* stage = pipeline.robot_stage(r);
    if (stage == nullptr) continue;
    const robot::ChainConfig& chain = stage->chain_config();
    std::vector<std::string> names = arm_joint_names(c.arm[r], chain.arm_count);
    std::vector<std::string> hand = hand_joint_names(c.arm[r], r, chain.hand_count);
    // The commanded message carries every joint; the measured one the hand's only when the
    // robot reports it (the xArm reports none for its Ability hands).
    std::vector<std::string> commanded = names;
    commanded.insert(commanded.end(), hand.begin(), hand.end());
    if (hand_measured(c, r)) names.insert(names.end(), hand.begin(), hand.end());
    t.robot_arm[static_cast<std::size_t>(r)] = true;
    t.measured_names[static_cast<std::size_t>(r)] = names;
    t.commanded_names[static_cast<std::size_t>(r)] = commanded;
  }
  for (int e = 0; e < 2; ++e) t.exo_arm[static_cast<std::size_t>(e)] = c.exo[e].enabled;
  return t;
}

Status RosBridge::open() {
  const RunConfig& c = pipeline_.config();
  if (Status s = topics_.open(ros_topics_config(pipeline_), frames_, *this); !s) return s;
  // The tap writes at the publishing rate (at least once per control cycle).
  const double every = std::floor(c.rate_hz / c.ros2.rate_hz);
  if (Status s =
          pipeline_.enable_ros_tap(frames_, every < 1.0 ? 1 : static_cast<std::uint64_t>(every));
      !s)
    return s;
  opened_ = true;
  return Status::ok();
}

Status RosBridge::start() {
  if (!opened_) return Status::error("ros2: start before open");
  return topics_.start();
}

void RosBridge::describe(ros2::DiagnosticsMessage& out) noexcept {
  using dds::ros::DiagnosticLevel;
  const RunConfig& c = pipeline_.config();
  const std::uint32_t active = pipeline_.faults().active_bits();
  const std::uint32_t latched = pipeline_.faults().latched_bits();
  const bool estopped = pipeline_.faults().active(AppFault::EStop);
  const bool failed = pipeline_.failed();
  const bool started = pipeline_.motion().started();
  const char* state = failed     ? "failed: the robot link is lost, the robot was stopped"
                      : estopped ? "e-stopped: the robot was stopped and commands are blocked"
                      : started  ? "tracking the operator"
                                 : "waiting for the start";
  const std::uint8_t level = failed || estopped ? DiagnosticLevel::kError
                             : active != 0      ? DiagnosticLevel::kWarn
                                                : DiagnosticLevel::kOk;
  char text[128];
  out.status(level, "ace: run", state, c.platform.c_str());
  out.value("state", failed ? "failed" : estopped ? "estopped" : started ? "tracking" : "waiting");
  (void)format_app_faults(active, text, sizeof text);
  out.value("active_faults", text);
  (void)format_app_faults(latched, text, sizeof text);
  out.value("faults_seen", text);
  out.value("config", c.source.c_str());
  for (int r = 0; r < 2; ++r) {
    const RobotStage* stage = pipeline_.robot_stage(r);
    if (stage == nullptr) continue;
    char name[48];
    std::snprintf(name, sizeof name, "ace: robot %s arm", kSideName[r]);
    const bool lost = stage->link_lost();
    char message[160];
    if (lost) {
      std::snprintf(message, sizeof message, "link lost (%s): the arm was stopped",
                    robot::robot_error_name(stage->link_error()));
    } else {
      std::snprintf(message, sizeof message, "%s", stage->stopped() ? "stopped" : "link up");
    }
    out.status(lost ? DiagnosticLevel::kError : DiagnosticLevel::kOk, name, message,
               to_string(c.backend));
    std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(stage->sent()));
    out.value("commands_sent", text);
    std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(stage->holds()));
    out.value("watchdog_hold_cycles", text);
    std::snprintf(text, sizeof text, "%llu",
                  static_cast<unsigned long long>(stage->enable_refusal().count));
    out.value("enable_refusals", text);
  }
}

void RosBridge::print_summary(std::FILE* out) const {
  std::fprintf(out,
               "  ros2: %llu publishing cycles, %llu samples written, %llu refused, %llu without "
               "a free preallocated sample, %llu heap allocations after warm-up, %llu external "
               "e-stops\n",
               static_cast<unsigned long long>(topics_.cycles()),
               static_cast<unsigned long long>(topics_.writes()),
               static_cast<unsigned long long>(topics_.refused()),
               static_cast<unsigned long long>(topics_.pool_misses()),
               static_cast<unsigned long long>(topics_.allocations()),
               static_cast<unsigned long long>(topics_.estops()));
}

void RosBridge::external_estop() noexcept {
  pipeline_.trigger_estop();
}

}  // namespace ace::app
