#include "app/run/run_config.hpp"

#include <unistd.h>

#include <cstdint>
#include <utility>

#include "firmware_like/loop.hpp"
#include "firmware_like/thread_plan.hpp"

#include <cmath>
#include <cstdlib>

#include "app/run/yaml_map.hpp"
#include "calib/workspace_file.hpp"
#include "hal/net/udp_socket.hpp"
#include "pipeline/mapping/mode_mapper.hpp"
#include "pipeline/recorder/records.hpp"
#include "pipeline/ros2/ros_names.hpp"

namespace ace::app {

const char* to_string(ExoSource s) {
  return s == ExoSource::emulator ? "emulator" : "serial";
}
const char* to_string(HandSource s) {
  switch (s) {
    case HandSource::scripted:
      return "scripted";
    case HandSource::video:
      return "video";
    case HandSource::camera:
      return "camera";
    case HandSource::none:
      return "none";
  }
  return "?";
}
const char* to_string(EndEffector e) {
  switch (e) {
    case EndEffector::none:
      return "none";
    case EndEffector::gripper:
      return "gripper";
    case EndEffector::ability_hand:
      return "ability_hand";
    case EndEffector::inspire_hand:
      return "inspire_hand";
  }
  return "?";
}
const char* to_string(HandModel m) {
  return m == HandModel::lite ? "lite" : "full";
}
const char* to_string(BackendKind b) {
  switch (b) {
    case BackendKind::xarm_mock:
      return "xarm_mock";
    case BackendKind::xarm:
      return "xarm";
    case BackendKind::sim:
      return "sim";
    case BackendKind::h1_can:
      return "h1_can";
    case BackendKind::b1z1_udp:
      return "b1z1_udp";
    case BackendKind::h1_dds:
      return "h1_dds";
  }
  return "?";
}

RunConfig default_run_config() {
  RunConfig c;
  c.exo[0].model = "robots/exo/left_arm.yaml";
  c.exo[1].model = "robots/exo/right_arm.yaml";
  c.exo[0].motion_seed = 11;
  c.exo[1].motion_seed = 12;
  c.mapping =
      mapping::reference_config(mapping::ReferenceRobot::xarm_ability, mapping::Mode::normal);
  // The mapping counts cycles of the control loop: hold 1 s, ramp 0.5 s at 1 kHz.
  c.mapping.hold_cycles = 1000;
  c.mapping.ramp_cycles = 500;
  for (int s = 0; s < 2; ++s) {
    RobotArmSettings& a = c.arm[s];
    a.model = "robots/xarm7/xarm7.yaml";
    a.end_effector = EndEffector::ability_hand;
    // Two xArm7s side by side, 0.8 m apart, facing +x of the robot root frame.
    a.base_position = Eigen::Vector3d(0.0, s == 0 ? 0.4 : -0.4, 0.0);
  }
  return c;
}

namespace {

// Plausibility bounds of the positions and angles a run config holds (robot bases, workspace
// centres, wrist and contact points): far beyond any lab bench, so a number past them is a typo
// or millimetres written as metres.
constexpr double kMaxPositionM = 10.0;
constexpr double kMaxAngleRad = 12.5664;  // 4 pi

Status read_exo_arm(const YamlMap& parent, const char* key, ExoArmSettings& a) {
  YamlMap m;
  if (Status s = parent.map(key, m); !s) return s;
  if (Status s = m.check_keys(
          {"enabled", "model", "port", "calibration", "uncalibrated", "motion_seed", "motion_csv"});
      !s)
    return s;
  for (Status s :
       {m.read("enabled", a.enabled), m.read("model", a.model), m.read("port", a.port),
        m.read("calibration", a.calibration), m.read("uncalibrated", a.uncalibrated),
        m.read("motion_seed", a.motion_seed, 0, 1 << 30), m.read("motion_csv", a.motion_csv)}) {
    if (!s) return s;
  }
  if (m.has("calibration") && a.calibration.empty()) return m.error("calibration", "empty path");
  if (a.uncalibrated && m.has("calibration")) {
    return m.error("uncalibrated", "contradicts " + m.key_path("calibration") + "; keep one");
  }
  a.port_where = m.where("port");
  a.calibration_where = m.where("calibration");
  return Status::ok();
}

// hand.<side>.size: "WIDTHxHEIGHT".
Status read_camera_size(const YamlMap& m, HandInputSettings& in) {
  std::string text;
  if (!m.has("size")) return Status::ok();
  if (Status s = m.read("size", text); !s) return s;
  const std::size_t x = text.find_first_of("xX");
  if (x != std::string::npos && x > 0 && x + 1 < text.size()) {
    char* end = nullptr;
    const long w = std::strtol(text.c_str(), &end, 10);
    const char* h_text = text.c_str() + x + 1;
    if (end == text.c_str() + x) {
      const long h = std::strtol(h_text, &end, 10);
      if (*end == '\0' && w >= 16 && w <= 4096 && h >= 16 && h <= 4096) {
        in.width = static_cast<int>(w);
        in.height = static_cast<int>(h);
        return Status::ok();
      }
    }
  }
  return m.error("size", "'" + text + "': expected WIDTHxHEIGHT, each 16..4096 (e.g. 640x480)");
}

Status read_hand_input(const YamlMap& hand, const char* key, HandInputSettings& in) {
  YamlMap m;
  if (Status s = hand.map(key, m); !s) return s;
  if (Status s = m.check_keys({"video", "device", "size", "fps", "format"}); !s) return s;
  std::string format = in.format == camera::PixelFormat::Mjpeg ? "mjpeg" : "yuyv";
  for (Status s :
       {m.read("video", in.video), m.read("device", in.device), read_camera_size(m, in),
        m.read("fps", in.fps, 1, 240), m.read_choice("format", format, {"yuyv", "mjpeg"})}) {
    if (!s) return s;
  }
  if (m.has("video") && in.video.empty()) return m.error("video", "empty path");
  if (m.has("device") && in.device.empty()) return m.error("device", "empty path");
  in.format = format == "mjpeg" ? camera::PixelFormat::Mjpeg : camera::PixelFormat::Yuyv;
  return Status::ok();
}

Status read_h1_arm(const YamlMap& arm, H1ArmSettings& h) {
  YamlMap can, hand;
  if (Status s = arm.map("can", can); !s) return s;
  if (Status s = arm.map("hand", hand); !s) return s;
  if (Status s = can.check_keys({"interface", "motor_ids", "signs", "offsets", "kp", "kd",
                                 "damping_kd", "stale_after_ms"});
      !s)
    return s;
  if (Status s = hand.check_keys(
          {"device", "baud", "id", "framing", "reply_timeout_ms", "stale_after_ms"});
      !s)
    return s;
  constexpr std::size_t kJoints = 8;  // robot::kMaxArmJoints
  std::string framing = h.hand_modbus ? "modbus_rtu" : "protocol_a";
  for (Status s :
       {can.read("interface", h.interface), can.read("motor_ids", h.motor_ids, 1, 255, kJoints),
        can.read("signs", h.signs, -1.0, 1.0, kJoints),
        can.read("offsets", h.offsets, -12.5, 12.5, kJoints), can.read("kp", h.kp, 0.0, 500.0),
        can.read("kd", h.kd, 0.0, 5.0), can.read("damping_kd", h.damping_kd, 0.0, 5.0),
        can.read("stale_after_ms", h.stale_after_ms, 1.0, 1000.0),
        hand.read("device", h.hand_device), hand.read("baud", h.hand_baud, 9600, 4000000),
        hand.read("id", h.hand_id, 1, 254),
        hand.read_choice("framing", framing, {"protocol_a", "modbus_rtu"}),
        hand.read("reply_timeout_ms", h.hand_reply_timeout_ms, 1.0, 1000.0),
        hand.read("stale_after_ms", h.hand_stale_after_ms, 1.0, 10000.0)}) {
    if (!s) return s;
  }
  for (double sign : h.signs) {
    if (sign != 1.0 && sign != -1.0) return can.error("signs", "each sign must be 1 or -1");
  }
  h.hand_modbus = framing == "modbus_rtu";
  return Status::ok();
}

Status read_h1_dds_gains(const YamlMap& parent, const char* key, H1DdsArmGains& g) {
  YamlMap m;
  if (Status s = parent.map(key, m); !s) return s;
  if (Status s = m.check_keys({"kp", "kd", "mode"}); !s) return s;
  for (Status s : {m.read("kp", g.kp, 0.0, 1000.0, 8), m.read("kd", g.kd, 0.0, 100.0, 8),
                   m.read("mode", g.mode, 0, 255, 8)}) {
    if (!s) return s;
  }
  return Status::ok();
}

Status read_h1_dds(const YamlMap& robot, H1DdsSettings& h) {
  YamlMap m;
  if (Status s = robot.map("h1_dds", m); !s) return s;
  if (Status s = m.check_keys({"family", "domain", "interface", "loopback", "command",
                               "publish_rate_hz", "ramp_up_s", "ramp_down_s", "state_timeout_ms",
                               "state_crc", "hand_timeout_ms", "hold_waist", "left", "right"});
      !s)
    return s;
  for (Status s :
       {m.read_choice("family", h.family, {"go", "hg"}), m.read("domain", h.domain, 0, 232),
        m.read("interface", h.interface), m.read("loopback", h.loopback),
        m.read_choice("command", h.command, {"arm_sdk", "lowcmd_debug_mode"}),
        m.read("publish_rate_hz", h.publish_rate_hz, 50.0, 2000.0),
        m.read("ramp_up_s", h.ramp_up_s, 0.05, 30.0),
        m.read("ramp_down_s", h.ramp_down_s, 0.05, 30.0),
        m.read("state_timeout_ms", h.state_timeout_ms, 5.0, 5000.0),
        m.read_choice("state_crc", h.state_crc, {"reject", "count"}),
        m.read("hand_timeout_ms", h.hand_timeout_ms, 20.0, 5000.0),
        m.read("hold_waist", h.hold_waist), read_h1_dds_gains(m, "left", h.gains[0]),
        read_h1_dds_gains(m, "right", h.gains[1])}) {
    if (!s) return s;
  }
  return Status::ok();
}

Status read_ros2(const YamlMap& root, Ros2Settings& r) {
  YamlMap m;
  if (Status s = root.map("ros2", m); !s) return s;
  if (Status s = m.check_keys({"enabled", "namespace", "domain", "interface", "loopback", "rate_hz",
                               "diagnostics_hz", "estop"});
      !s)
    return s;
  for (Status s :
       {m.read("enabled", r.enabled), m.read("namespace", r.ros_namespace),
        m.read("domain", r.domain, 0, 232), m.read("interface", r.interface),
        m.read("loopback", r.loopback), m.read("rate_hz", r.rate_hz, 1.0, 1000.0),
        m.read("diagnostics_hz", r.diagnostics_hz, 0.1, 100.0), m.read("estop", r.estop)}) {
    if (!s) return s;
  }
  if (Status s = ros2::check_namespace(r.ros_namespace); !s) {
    return m.error("namespace", s.message());
  }
  if (r.diagnostics_hz > r.rate_hz) return m.error("diagnostics_hz", "must not exceed rate_hz");
  return Status::ok();
}

Status read_b1z1(const YamlMap& robot, B1Z1Settings& b) {
  YamlMap m;
  if (Status s = robot.map("b1z1", m); !s) return s;
  if (Status s =
          m.check_keys({"b1_address", "b1_port", "b1_local_port", "z1_address", "z1_port",
                        "z1_local_port", "stale_after_ms", "gripper_closed", "gripper_open"});
      !s)
    return s;
  for (Status s :
       {m.read("b1_address", b.b1_address), m.read("b1_port", b.b1_port, 1, 65535),
        m.read("b1_local_port", b.b1_local_port, 0, 65535), m.read("z1_address", b.z1_address),
        m.read("z1_port", b.z1_port, 1, 65535), m.read("z1_local_port", b.z1_local_port, 0, 65535),
        m.read("stale_after_ms", b.stale_after_ms, 1.0, 1000.0),
        m.read("gripper_closed", b.gripper_closed, -3.2, 3.2),
        m.read("gripper_open", b.gripper_open, -3.2, 3.2)}) {
    if (!s) return s;
  }
  for (const char* key : {"b1_address", "z1_address"}) {
    net::Endpoint e;
    const std::string& address = key[0] == 'b' ? b.b1_address : b.z1_address;
    if (Status s = net::parse_endpoint(address, 1, e); !s) return m.error(key, s.message());
  }
  if (b.gripper_open == b.gripper_closed) {
    return m.error("gripper_open", "must differ from gripper_closed");
  }
  return Status::ok();
}

Status read_robot_arm(const YamlMap& parent, const char* key, RobotArmSettings& a) {
  YamlMap m;
  if (Status s = parent.map(key, m); !s) return s;
  if (Status s =
          m.check_keys({"enabled", "model", "tip", "base_position", "base_rpy", "end_effector",
                        "host", "control_port", "report_port", "can", "hand"});
      !s)
    return s;
  if (Status s = read_h1_arm(m, a.h1); !s) return s;
  std::string ee = to_string(a.end_effector);
  for (Status s :
       {m.read("enabled", a.enabled), m.read("model", a.model), m.read("tip", a.tip),
        m.read("base_position", a.base_position, kMaxPositionM),
        m.read("base_rpy", a.base_rpy, kMaxAngleRad),
        m.read_choice("end_effector", ee, {"none", "gripper", "ability_hand", "inspire_hand"}),
        m.read("host", a.host), m.read("control_port", a.control_port, 1, 65535),
        m.read("report_port", a.report_port, 1, 65535)}) {
    if (!s) return s;
  }
  a.end_effector = ee == "gripper"        ? EndEffector::gripper
                   : ee == "ability_hand" ? EndEffector::ability_hand
                   : ee == "inspire_hand" ? EndEffector::inspire_hand
                                          : EndEffector::none;
  return Status::ok();
}

// mapping.<side>.workspace_calibration: the file is read now, so that a missing or corrupt one
// stops the run before anything starts, with the command that makes it.
Status read_workspace_file(const YamlMap& m, const char* side, RunConfig& c, int e) {
  if (!m.has("workspace_calibration")) return Status::ok();
  std::string path;
  if (Status s = m.read("workspace_calibration", path); !s) return s;
  const std::string make =
      std::string(" (ace calib workspace --arm ") + side + " --out " + path + ")";
  if (path.empty()) return m.error("workspace_calibration", "empty path" + make);
  calib::WorkspaceCalibration w;
  if (Status s = calib::load_workspace_calibration(path, w); !s) {
    return m.error("workspace_calibration", s.message() + make);
  }
  if (w.arm != side) {
    return m.error("workspace_calibration", path + " was recorded for the " + w.arm +
                                                " exoskeleton arm, not the " + side + make);
  }
  c.workspace_file[e] = path;
  c.workspace[e] = w.mapping;
  c.has_workspace[e] = true;
  return Status::ok();
}

Status read_mapping_arm(const YamlMap& parent, const char* key, mapping::ArmMappingConfig& a,
                        RunConfig& c, int e) {
  YamlMap m;
  if (Status s = parent.map(key, m); !s) return s;
  if (Status s = m.check_keys({"enabled", "pos_scale", "center", "radius", "wrist_init_pos",
                               "position_min", "position_max", "contact_operator_point",
                               "contact_target_point", "filter_alpha", "workspace_calibration"});
      !s)
    return s;
  if (Status s = read_workspace_file(m, key, c, e); !s) return s;
  double scale = a.position_scale.x();
  const bool has_scale = m.has("pos_scale");
  for (Status s : {m.read("enabled", a.enabled), m.read("pos_scale", scale, 1e-3, 100.0),
                   m.read("center", a.workspace_center, kMaxPositionM),
                   m.read("radius", a.workspace_radius, 1e-3, 10.0),
                   m.read("wrist_init_pos", a.initial_position, kMaxPositionM),
                   m.read("position_min", a.position_min, kMaxPositionM),
                   m.read("position_max", a.position_max, kMaxPositionM),
                   m.read("contact_operator_point", a.contact_operator_point, kMaxPositionM),
                   m.read("contact_target_point", a.contact_target_point, kMaxPositionM),
                   m.read("filter_alpha", a.filter.alpha, 1e-6, 1.0)}) {
    if (!s) return s;
  }
  if (has_scale) a.position_scale.setConstant(scale);
  return Status::ok();
}

Status read_mapping(const YamlMap& root, RunConfig& c) {
  YamlMap m;
  if (Status s = root.map("mapping", m); !s) return s;
  if (Status s =
          m.check_keys({"preset", "mode", "hold_cycles", "ramp_cycles", "start", "left", "right"});
      !s)
    return s;
  std::string preset = "xarm_ability", mode = "normal";
  if (Status s = m.read_choice("preset", preset,
                               {"xarm_ability", "franka_gripper", "h1_inspire", "gr1_gripper"});
      !s)
    return s;
  if (Status s = m.read_choice("mode", mode, {"normal", "mirror", "bimanual"}); !s) return s;
  const mapping::ReferenceRobot robot =
      preset == "franka_gripper" ? mapping::ReferenceRobot::franka_gripper
      : preset == "h1_inspire"   ? mapping::ReferenceRobot::h1_inspire
      : preset == "gr1_gripper"  ? mapping::ReferenceRobot::gr1_gripper
                                 : mapping::ReferenceRobot::xarm_ability;
  const mapping::Mode md = mode == "mirror"     ? mapping::Mode::mirror
                           : mode == "bimanual" ? mapping::Mode::bimanual
                                                : mapping::Mode::normal;
  const int hold = c.mapping.hold_cycles, ramp = c.mapping.ramp_cycles;
  if (m.has("preset") || m.has("mode")) {
    c.mapping = mapping::reference_config(robot, md);
    c.mapping.hold_cycles = hold;
    c.mapping.ramp_cycles = ramp;
  }
  YamlMap start;
  if (Status s = m.map("start", start); !s) return s;
  if (Status s = start.check_keys({"required", "frames"}); !s) return s;
  for (Status s : {m.read("hold_cycles", c.mapping.hold_cycles, 0, 1000000),
                   m.read("ramp_cycles", c.mapping.ramp_cycles, 1, 1000000),
                   start.read("required", c.mapping.start.required),
                   start.read("frames", c.mapping.start.frames, 1, 1000000),
                   read_mapping_arm(m, "left", c.mapping.left, c, 0),
                   read_mapping_arm(m, "right", c.mapping.right, c, 1)}) {
    if (!s) return s;
  }
  if (Status s = mapping::validate(c.mapping); !s) {
    return Status::error(m.file() + ": mapping: " + s.message());
  }
  return Status::ok();
}

// What each wire backend needs, named by key and file line.
Status check_backend_keys(const YamlMap& robot, const RunConfig& c) {
  const int arms = (c.arm[0].enabled ? 1 : 0) + (c.arm[1].enabled ? 1 : 0);
  if (c.backend == BackendKind::b1z1_udp && arms != 1) {
    return robot.error("backend", "b1z1_udp drives one Z1 arm: enable exactly one robot arm");
  }
  for (int r = 0; r < 2; ++r) {
    if (!c.arm[r].enabled) continue;
    const char* side = r == 0 ? "left" : "right";
    YamlMap arm;
    if (Status s = robot.map(side, arm); !s) return s;
    const H1ArmSettings& h = c.arm[r].h1;
    if (c.backend == BackendKind::h1_can) {
      YamlMap can, hand;
      (void)arm.map("can", can);
      (void)arm.map("hand", hand);
      if (h.motor_ids.empty()) {
        return can.error("motor_ids", "required with robot.backend h1_can (one id per joint)");
      }
      if (!h.signs.empty() && h.signs.size() != h.motor_ids.size()) {
        return can.error("signs", "one per motor id");
      }
      if (!h.offsets.empty() && h.offsets.size() != h.motor_ids.size()) {
        return can.error("offsets", "one per motor id");
      }
      const bool inspire = c.arm[r].end_effector == EndEffector::inspire_hand;
      if (inspire && h.hand_device.empty()) {
        return hand.error("device", "required with end_effector inspire_hand on backend h1_can");
      }
      if (!inspire && c.arm[r].end_effector != EndEffector::none) {
        return arm.error("end_effector", "backend h1_can drives none or inspire_hand");
      }
      if (!inspire && !h.hand_device.empty()) {
        return hand.error("device", "set end_effector: inspire_hand to drive this hand");
      }
    }
    if (c.backend == BackendKind::h1_dds) {
      const EndEffector e = c.arm[r].end_effector;
      if (e != EndEffector::none && e != EndEffector::inspire_hand) {
        return arm.error("end_effector", "backend h1_dds drives none or inspire_hand");
      }
      const int other = 1 - r;
      if (c.arm[other].enabled && c.arm[other].end_effector != e) {
        return arm.error("end_effector",
                         "backend h1_dds: both arms carry inspire_hand or neither (one hand "
                         "service drives both hands)");
      }
    }
    if (c.backend == BackendKind::b1z1_udp && c.arm[r].end_effector != EndEffector::none &&
        c.arm[r].end_effector != EndEffector::gripper) {
      return arm.error("end_effector", "the Z1 carries none or gripper");
    }
  }
  return Status::ok();
}

Status read_all(const YamlMap& root, RunConfig& c) {
  if (Status s = root.check_keys(
          {"platform", "loops", "exo", "hand", "mapping", "robot", "record", "ros2", "telemetry"});
      !s)
    return s;
  if (Status s = root.read("platform", c.platform); !s) return s;

  YamlMap loops;
  if (Status s = root.map("loops", loops); !s) return s;
  if (Status s = loops.check_keys({"rate_hz", "vision_rate_hz", "vision_polls", "command_rate_hz",
                                   "fifo_priority", "cpu", "spin_us", "vision_cpus", "other_cpus",
                                   "thread_plan", "quiet_cpu", "lock_memory"});
      !s)
    return s;
  for (Status s :
       {loops.read("rate_hz", c.rate_hz, 1.0, 20000.0),
        loops.read("vision_rate_hz", c.vision_rate_hz, 1.0, 1000.0),
        loops.read("vision_polls", c.vision_polls, 1, Loop::kMaxPolls),
        // A robot takes each command as its next set point: below 30 Hz one step of the chain's
        // velocity limit spans more motion than a servo-mode controller accepts in one jump.
        loops.read("command_rate_hz", c.command_rate_hz, 30.0, 20000.0),
        loops.read("fifo_priority", c.control_fifo_priority, -1, 99),
        loops.read("cpu", c.control_cpu, -1, 1023),
        loops.read("spin_us", c.control_spin_us, 0.0, 1000.0),
        loops.read("vision_cpus", c.vision_cpus), loops.read("other_cpus", c.other_cpus),
        loops.read("quiet_cpu", c.quiet_cpu), loops.read("lock_memory", c.lock_memory)}) {
    if (!s) return s;
  }
  for (const auto& [key, list] :
       {std::pair<const char*, const std::string*>{"vision_cpus", &c.vision_cpus},
        {"other_cpus", &c.other_cpus}}) {
    std::uint64_t mask = 0;
    std::string why;
    if (!rt::parse_cpu_list(*list, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)), mask, why)) {
      return loops.error(key, why);
    }
  }
  if (c.command_rate_hz > c.rate_hz) {
    return loops.error("command_rate_hz", "must not exceed rate_hz");
  }
  std::string plan = c.flat_thread_plan ? "flat" : "planned";
  if (Status s = loops.read_choice("thread_plan", plan, {"planned", "flat"}); !s) return s;
  c.flat_thread_plan = plan == "flat";

  YamlMap exo;
  if (Status s = root.map("exo", exo); !s) return s;
  if (Status s = exo.check_keys({"source", "stale_after_ms", "left", "right"}); !s) return s;
  std::string exo_source = to_string(c.exo_source);
  for (Status s : {exo.read_choice("source", exo_source, {"emulator", "serial"}),
                   exo.read("stale_after_ms", c.exo_stale_after_ms, 0.1, 10000.0),
                   read_exo_arm(exo, "left", c.exo[0]), read_exo_arm(exo, "right", c.exo[1])}) {
    if (!s) return s;
  }
  c.exo_source = exo_source == "serial" ? ExoSource::serial : ExoSource::emulator;

  YamlMap hand;
  if (Status s = root.map("hand", hand); !s) return s;
  if (Status s = hand.check_keys({"source", "video", "model_dir", "model", "detector",
                                  "split_detection", "threads", "precision", "custom_models",
                                  "stale_after_ms", "script_phase_s", "left", "right"});
      !s)
    return s;
  std::string hand_source = to_string(c.hand_source), hand_model = to_string(c.hand_model);
  std::string hand_precision = hand::precision_name(c.hand_precision);
  std::string hand_detector = c.hand_detector ? to_string(*c.hand_detector) : std::string();
  for (Status s : {hand.read_choice("source", hand_source, {"scripted", "video", "camera", "none"}),
                   hand.read("video", c.hand_input[1].video), hand.read("model_dir", c.model_dir),
                   hand.read_choice("model", hand_model, {"full", "lite"}),
                   hand.read_choice("detector", hand_detector, {"full", "lite"}),
                   hand.read("threads", c.hand_threads, 1, 16),
                   hand.read_choice("precision", hand_precision, {"fp32", "fp16", "int8"}),
                   hand.read("custom_models", c.hand_custom_models),
                   hand.read("split_detection", c.hand_split_detection),
                   hand.read("stale_after_ms", c.hand_stale_after_ms, 1.0, 10000.0),
                   hand.read("script_phase_s", c.script_phase_s, 0.1, 3600.0),
                   read_hand_input(hand, "left", c.hand_input[0]),
                   read_hand_input(hand, "right", c.hand_input[1])}) {
    if (!s) return s;
  }
  if (hand.has("video")) {
    YamlMap right;
    (void)hand.map("right", right);
    if (right.has("video"))
      return hand.error("video", "give hand.video or hand.right.video, not both");
  }
  c.hand_source = hand_source == "video"    ? HandSource::video
                  : hand_source == "camera" ? HandSource::camera
                  : hand_source == "none"   ? HandSource::none
                                            : HandSource::scripted;
  c.hand_model = hand_model == "lite" ? HandModel::lite : HandModel::full;
  if (!hand_detector.empty())
    c.hand_detector = hand_detector == "lite" ? HandModel::lite : HandModel::full;
  c.hand_precision = hand::parse_precision(hand_precision).value_or(hand::Precision::kFp32);
  if (tracks_frames(c.hand_source)) {
    const bool video = c.hand_source == HandSource::video;
    if (hand_input_of(c, 0) == nullptr && hand_input_of(c, 1) == nullptr) {
      return hand.error("source", video ? "video needs a video: hand.video (the right arm's), "
                                          "hand.right.video or hand.left.video"
                                        : "camera needs a device: hand.right.device or "
                                          "hand.left.device (e.g. /dev/video0)");
    }
  }

  if (Status s = read_mapping(root, c); !s) return s;

  YamlMap robot;
  if (Status s = root.map("robot", robot); !s) return s;
  if (Status s =
          robot.check_keys({"backend", "velocity_scale", "max_acceleration", "enable_threshold",
                            "watchdog_ms", "base", "left", "right", "b1z1", "h1_dds"});
      !s)
    return s;
  std::string backend = to_string(c.backend);
  YamlMap base;
  if (Status s = robot.map("base", base); !s) return s;
  if (Status s = base.check_keys({"control", "speed"}); !s) return s;
  std::string base_control = c.base == BaseControl::hand_gestures ? "hand_gestures" : "none";
  for (Status s :
       {robot.read_choice("backend", backend,
                          {"xarm_mock", "xarm", "sim", "h1_can", "b1z1_udp", "h1_dds"}),
        robot.read("velocity_scale", c.velocity_scale, 0.01, 1.0),
        robot.read("max_acceleration", c.max_acceleration, 0.1, 1000.0),
        robot.read("enable_threshold", c.enable_threshold, 0.0, 10.0),
        robot.read("watchdog_ms", c.watchdog_ms, 1.0, 10000.0),
        base.read_choice("control", base_control, {"none", "hand_gestures"}),
        base.read("speed", c.base_speed, 0.0, 2.0), read_robot_arm(robot, "left", c.arm[0]),
        read_robot_arm(robot, "right", c.arm[1]), read_b1z1(robot, c.b1z1),
        read_h1_dds(robot, c.h1_dds)}) {
    if (!s) return s;
  }
  c.backend = backend == "xarm"       ? BackendKind::xarm
              : backend == "sim"      ? BackendKind::sim
              : backend == "h1_can"   ? BackendKind::h1_can
              : backend == "b1z1_udp" ? BackendKind::b1z1_udp
              : backend == "h1_dds"   ? BackendKind::h1_dds
                                      : BackendKind::xarm_mock;
  if (Status s = check_backend_keys(robot, c); !s) return s;
  c.base = base_control == "hand_gestures" ? BaseControl::hand_gestures : BaseControl::none;

  YamlMap record;
  if (Status s = root.map("record", record); !s) return s;
  if (Status s = record.check_keys({"image_width", "image_height", "jpeg_quality"}); !s) return s;
  constexpr int kMaxWidth = static_cast<int>(recorder::kMaxImageWidth);
  constexpr int kMaxHeight = static_cast<int>(recorder::kMaxImageHeight);
  for (Status s : {record.read("image_width", c.record.image_width, 8, kMaxWidth),
                   record.read("image_height", c.record.image_height, 8, kMaxHeight),
                   record.read("jpeg_quality", c.record.jpeg_quality, 0, 100)}) {
    if (!s) return s;
  }

  if (Status s = read_ros2(root, c.ros2); !s) return s;

  YamlMap telemetry;
  if (Status s = root.map("telemetry", telemetry); !s) return s;
  if (Status s = telemetry.check_keys({"file"}); !s) return s;
  return telemetry.read("file", c.telemetry_file);
}

}  // namespace

Status parse_run_config(const std::string& text, const std::string& name, RunConfig& out) {
  YamlMap root;
  if (Status s = parse_yaml_map(text, name, root); !s) return s;
  RunConfig c = out;
  c.source = name;
  if (Status s = read_all(root, c); !s) return s;
  if (Status s = validate(c); !s) return Status::error(name + ": " + s.message());
  out = c;
  return Status::ok();
}

Status load_run_config(const std::string& file, RunConfig& out) {
  YamlMap root;
  if (Status s = load_yaml_map(file, root); !s) return s;
  RunConfig c = out;
  c.source = file;
  if (Status s = read_all(root, c); !s) return s;
  if (Status s = validate(c); !s) return Status::error(file + ": " + s.message());
  out = c;
  return Status::ok();
}

const HandInputSettings* hand_input_of(const RunConfig& c, int e) {
  const auto has = [&c](const HandInputSettings& in) {
    return c.hand_source == HandSource::video    ? !in.video.empty()
           : c.hand_source == HandSource::camera ? !in.device.empty()
                                                 : false;
  };
  if (e < 0 || e > 1 || !c.exo[e].enabled) return nullptr;
  if (has(c.hand_input[e])) return &c.hand_input[e];
  if (e == 0 && !c.exo[1].enabled && has(c.hand_input[1])) return &c.hand_input[1];
  return nullptr;
}

std::string describe_hand_input(const RunConfig& c, const HandInputSettings& in) {
  if (c.hand_source != HandSource::camera) return in.video;
  return in.device + " " + std::to_string(in.width) + "x" + std::to_string(in.height) + "@" +
         std::to_string(in.fps) + " " +
         (in.format == camera::PixelFormat::Mjpeg ? "MJPEG" : "YUYV");
}

void apply_workspace_calibrations(const RunConfig& c, mapping::ModeMapper& mapper) {
  for (int e = 0; e < 2; ++e) {
    if (c.has_workspace[e]) mapper.use_workspace(static_cast<mapping::Side>(e), c.workspace[e]);
  }
}

Status validate(const RunConfig& c) {
  if (Status s = mapping::validate(c.mapping); !s) return s;
  // One process holds one configuration per DDS domain: the ROS 2 topics on the robot's domain
  // share its network settings.
  if (c.ros2.enabled && c.backend == BackendKind::h1_dds && c.ros2.domain == c.h1_dds.domain &&
      (c.ros2.interface != c.h1_dds.interface || c.ros2.loopback != c.h1_dds.loopback)) {
    return Status::error(
        "ros2.domain is robot.h1_dds.domain (" + std::to_string(c.ros2.domain) +
        ") but ros2.interface/loopback differ from robot.h1_dds's: one domain has one network "
        "set-up per process; give ros2 the same ones, or (better, docs/ros2.md) another domain");
  }
  int robot_arms = 0;
  for (int s = 0; s < 2; ++s) {
    const char* side = s == 0 ? "left" : "right";
    const bool driven = s == 0 ? c.mapping.left.enabled : c.mapping.right.enabled;
    if (driven && !c.exo[s].enabled) {
      return Status::error(std::string("mapping.") + side + " is enabled but exo." + side +
                           ".enabled is false");
    }
    if (c.exo[s].enabled && c.exo[s].model.empty()) {
      return Status::error(std::string("exo.") + side + ".model: required for an enabled arm");
    }
    if (c.exo_source == ExoSource::serial && c.exo[s].enabled && c.exo[s].port.empty()) {
      return Status::error(std::string("exo.") + side + ".port: required with exo.source serial");
    }
    if (c.arm[s].enabled) {
      ++robot_arms;
      if (c.arm[s].model.empty()) {
        return Status::error(std::string("robot.") + side + ".model: required for an enabled arm");
      }
    }
  }
  if (robot_arms == 0) return Status::error("robot: at least one arm must be enabled");
  // Every robot arm a mapping drives must exist.
  for (int e = 0; e < 2; ++e) {
    const bool driven = e == 0 ? c.mapping.left.enabled : c.mapping.right.enabled;
    if (!driven) continue;
    const int r =
        static_cast<int>(mapping::robot_side(c.mapping.mode, static_cast<mapping::Side>(e)));
    if (!c.arm[r].enabled) {
      return Status::error(std::string("mapping.") + (e == 0 ? "left" : "right") +
                           " drives robot." + (r == 0 ? "left" : "right") + " in mode " +
                           mapping::to_string(c.mapping.mode) + ", which is not enabled");
    }
  }
  if (c.hand_source == HandSource::video && hand_input_of(c, 0) == nullptr &&
      hand_input_of(c, 1) == nullptr) {
    return Status::error(
        "hand.video (or hand.right.video, hand.left.video): required with hand.source video");
  }
  if (c.hand_source == HandSource::camera && hand_input_of(c, 0) == nullptr &&
      hand_input_of(c, 1) == nullptr) {
    return Status::error("hand.right.device or hand.left.device: required with hand.source camera");
  }
  if (c.hand_threads < 1 || c.hand_threads > 16) {
    return Status::error("hand.threads must be 1..16");
  }
  if (c.record.image_width < 8 ||
      c.record.image_width > static_cast<int>(recorder::kMaxImageWidth) ||
      c.record.image_height < 8 ||
      c.record.image_height > static_cast<int>(recorder::kMaxImageHeight)) {
    return Status::error("record.image_width x record.image_height must be 8x8 .. " +
                         std::to_string(recorder::kMaxImageWidth) + "x" +
                         std::to_string(recorder::kMaxImageHeight));
  }
  if (c.record.jpeg_quality < 0 || c.record.jpeg_quality > 100) {
    return Status::error("record.jpeg_quality must be 0 (raw frames) or 1..100");
  }
  if (c.base == BaseControl::hand_gestures && !c.exo[0].enabled) {
    return Status::error(
        "robot.base.control hand_gestures needs exo.left (the left hand's camera)");
  }
  return Status::ok();
}

}  // namespace ace::app
