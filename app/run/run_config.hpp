#pragma once
// What `ace run` builds: the exoskeleton source, the hand source, the mapping, the robot arms
// with their hands or grippers, the robot backend and the loop rates. Loaded from
// configs/<platform>.yaml (docs/run.md lists every key) or the built-in simulated rig.
// Errors name the file, the line, the key and the accepted values.

#include <Eigen/Dense>
#include <optional>

#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "hal/camera/frame.hpp"
#include "hal/can/can_transport.hpp"
#include "pipeline/hand/precision.hpp"
#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/mapping/mode_mapper.hpp"
#include "pipeline/mapping/workspace_calibration.hpp"

namespace ace::app {

enum class ExoSource { emulator, serial };
enum class HandSource { scripted, video, camera, none };
// A video or a camera: frames on the source's own clock, through a feeder and the tracker.
constexpr bool tracks_frames(HandSource s) noexcept {
  return s == HandSource::video || s == HandSource::camera;
}
// The hand tracker's model pair (pipeline/hand/hand_tracker.hpp): full, or lite for slow CPUs.
enum class HandModel { full, lite };
// What a robot arm carries at its wrist.
enum class EndEffector { none, gripper, ability_hand, inspire_hand };
// sim: hal/sim kinematic robot; xarm_mock: xArm mock controllers in-process; the others speak
// the robot's wire protocol: xarm (TCP), h1_can (MIT motors on SocketCAN + Inspire on serial),
// b1z1_udp (B1 sport service + Z1 controller over UDP), h1_dds (a stock Unitree H1 or H1-2 and
// its Inspire hand service over DDS).
enum class BackendKind { xarm_mock, xarm, sim, h1_can, b1z1_udp, h1_dds };
// B1 + Z1: the left hand's gestures walk the base (paper Fig. 4).
enum class BaseControl { none, hand_gestures };

struct ExoArmSettings {
  bool enabled = true;
  std::string model;  // exoskeleton arm model file (robots/exo/*.yaml)
  std::string port;   // serial: the U2D2 (by-id path)
  // The calibration file (ace calib exo). With exo.source serial and none named, `ace run`
  // takes the one `ace calib exo` wrote for the port's adapter (app/run/exo_calibration.hpp).
  std::string calibration;
  // serial: drive from raw servo angles (sign +1, offset 0) when no calibration is found; an
  // explicit choice, warned about at start.
  bool uncalibrated = false;
  // Where the port and calibration keys are ("file:line: key 'exo.left.port'"), for messages.
  std::string port_where;
  std::string calibration_where;
  int motion_seed = 1;     // emulator: operator motion generator seed
  std::string motion_csv;  // emulator: play t,q1..q6 rows instead
};

// robot.<side>.can and robot.<side>.hand: an H1-class arm on SocketCAN (backend h1_can).
struct H1ArmSettings {
  std::string interface = "can0";
  std::vector<int> motor_ids;   // one per arm joint, in the model's joint order
  std::vector<double> signs;    // motor = sign * joint + offset; empty: all +1
  std::vector<double> offsets;  // [rad]; empty: all 0
  double kp = 20.0;             // tracking gains
  double kd = 1.0;
  double damping_kd = 1.0;       // the safe stop's damping gain (kp = 0)
  double stale_after_ms = 20.0;  // a motor silent this long is a lost link
  std::string hand_device;       // Inspire hand's serial port; empty: no hand
  int hand_baud = 115200;
  int hand_id = 1;
  bool hand_modbus = false;  // Modbus RTU instead of protocol A
  double hand_reply_timeout_ms = 20.0;
  double hand_stale_after_ms = 200.0;  // a hand silent this long is a lost link
  // Not from the file: a CAN transport the caller owns, used instead of opening `interface`
  // (`ace rehearse`'s in-process bus); it must outlive the pipeline.
  can::Transport* bus = nullptr;
};

// robot.b1z1: the B1's sport service and the Z1 controller (backend b1z1_udp).
struct B1Z1Settings {
  std::string b1_address = "192.168.123.220";
  int b1_port = 8082;
  int b1_local_port = 8090;  // 0: any
  std::string z1_address = "127.0.0.1";
  int z1_port = 8071;
  int z1_local_port = 8072;      // z1_ctrl answers the SDK's port
  double stale_after_ms = 50.0;  // a link silent this long is lost
  // The Z1 gripper joint (index 6) for a closed and a fully open gripper [rad].
  double gripper_closed = 0.0;
  double gripper_open = -1.5708;
};

// robot.h1_dds: a Unitree H1 over DDS (backend h1_dds; docs/unitree-h1.md). Empty gain lists
// take Unitree's values (hal/h1_dds/h1_dds_config.hpp).
struct H1DdsArmGains {
  std::vector<double> kp, kd;  // one per arm joint
  std::vector<int> mode;
};
struct H1DdsSettings {
  std::string family = "go";  // go: stock H1 (unitree_go); hg: H1-2 (unitree_hg)
  int domain = 0;
  std::string interface;  // the NIC on the robot's LAN; "": Cyclone's choice or CYCLONEDDS_URI
  bool loopback = false;  // rehearsal against `ace emu h1`
  std::string command = "arm_sdk";  // or lowcmd_debug_mode: DANGEROUS, robot hanging only
  double publish_rate_hz = 500.0;
  double ramp_up_s = 1.0;
  double ramp_down_s = 1.0;
  double state_timeout_ms = 100.0;
  std::string state_crc = "reject";  // or count
  double hand_timeout_ms = 500.0;
  bool hold_waist = true;
  H1DdsArmGains gains[2];  // indexed by robot side
};

struct RobotArmSettings {
  bool enabled = true;
  std::string model;  // arm model file
  std::string tip;    // tip name (empty: the model's first)
  // The arm's base in the robot root frame (the frame the mapping's targets are given in).
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d base_rpy = Eigen::Vector3d::Zero();       // [rad]
  EndEffector end_effector = EndEffector::none;
  std::string host = "127.0.0.1";  // xarm: the control box
  int control_port = 502;
  int report_port = 30003;
  H1ArmSettings h1;  // h1_can
};

// hand.<side>: the wrist camera on that exoskeleton arm. hand.source video reads `video`,
// hand.source camera opens `device` (V4L2) in the requested mode (the HAL reports what it applied).
struct HandInputSettings {
  std::string video;   // a video file or an image folder
  std::string device;  // /dev/videoN
  int width = 640;
  int height = 480;
  int fps = 30;
  camera::PixelFormat format = camera::PixelFormat::Yuyv;  // Yuyv or Mjpeg
};

// record: what `ace run --record` keeps of the camera (docs/recording.md). The frames the hand
// tracker saw are scaled to this fixed size, so that every episode of a dataset has one shape
// and the recorder's preallocated image slots (at most 640x480) hold them.
struct RecordSettings {
  int image_width = 640;  // ACT/ALOHA's 480x640 frames
  int image_height = 480;
  int jpeg_quality = 90;  // 1..100: one JPEG per frame on the writer thread; 0: raw frames
};

// ros2: the run's state on standard ROS 2 topics over DDS (pipeline/ros2, docs/ros2.md).
struct Ros2Settings {
  bool enabled = false;
  std::string ros_namespace = "/ace";  // key "namespace"
  int domain = 0;                      // ROS_DOMAIN_ID of the graph that should see it
  std::string interface;               // network interface name or address ("": Cyclone's choice)
  bool loopback = false;               // this machine only
  double rate_hz = 100.0;              // joint states, poses, keypoints, tf
  double diagnostics_hz = 2.0;
  bool estop = true;  // subscribe to <namespace>/estop (std_msgs/Bool true: e-stop)
};

struct RunConfig {
  std::string source = "built-in simulated rig";
  std::string platform = "xarm7_ability";

  // Loops.
  double rate_hz = 1000.0;       // control loop
  double vision_rate_hz = 30.0;  // hand stage (camera rate)
  // Vision wake-ups per camera period (firmware_like/loop.hpp): a camera runs on its own clock,
  // and a loop waking once a period supersedes every frame that comes just after a wake-up.
  int vision_polls = 2;
  double command_rate_hz = 250.0;  // robot commands (<= rate_hz; a divisor of it is best)
  int control_fifo_priority = 0;   // 1..99 SCHED_FIFO; 0 the best permitted; -1 normal policy
  int control_cpu = -1;
  // CPU lists ("1-2", "0,3") for the vision threads and for the recorder, service and render
  // threads; "": the default for the machine's core count (firmware_like/thread_plan.hpp).
  std::string vision_cpus;
  std::string other_cpus;
  // loops.thread_plan: "planned" (firmware_like/thread_plan.hpp) or "flat" (every thread at
  // normal priority, no CPU sets: for comparison only, docs/executive.md).
  bool flat_thread_plan = false;
  // loops.quiet_cpu: below 4 cores, the control loop on the CPU the devices interrupt clearly
  // least (firmware_like/interrupt_load.hpp); false (the default, docs/executive.md says why)
  // leaves it on any CPU.
  bool quiet_cpu = false;
  // loops.lock_memory (or --lock-memory): mlockall once the stages are configured, where the
  // memlock limit makes it safe (firmware_like/rt_setup.hpp); the summary says which.
  bool lock_memory = false;
  // The control loop busy-waits this last stretch before each deadline (docs/executive.md):
  // waking a sleeping core costs more than that on most boards and every virtual machine.
  double control_spin_us = 100.0;

  // Exoskeleton.
  ExoSource exo_source = ExoSource::emulator;
  double exo_stale_after_ms = 20.0;  // older wrist data holds the arm
  ExoArmSettings exo[2];             // indexed by mapping::Side of the exoskeleton arm

  // Hands (one camera per exoskeleton arm).
  HandSource hand_source = HandSource::scripted;
  HandInputSettings hand_input[2];  // indexed by mapping::Side of the exoskeleton arm
  std::string model_dir;            // "": the models installed with ace (resolve_model_dir)
  HandModel hand_model = HandModel::full;
  // The palm detector's model (hand.detector: full | lite); unset: hand.model's. Lite by
  // default, and split_detection on: together they bound the frame that runs detection by one
  // model's inference, 10 ms under a busy process per core instead of 24 ms, at the same
  // accuracy (docs/hand-tracking.md, "Detection frames"). MediaPipe's own pipeline: full, false.
  std::optional<HandModel> hand_detector = HandModel::lite;
  // hand.split_detection: a frame that finds a palm leaves the landmarks to the next frame.
  bool hand_split_detection = true;
  int hand_threads = 1;  // inference threads per tracker
  // The landmark model's arithmetic (hand.precision: fp32 | fp16 | int8; docs/hand-tracking.md).
  hand::Precision hand_precision = hand::Precision::kFp32;
  bool hand_custom_models = false;     // admit model files other than the verified ones
  double hand_stale_after_ms = 250.0;  // older keypoints count as "hand lost"
  double script_phase_s = 2.0;         // scripted: seconds per pose (open, pinch, fist)

  // Mapping (preset + mode + overrides).
  mapping::MappingConfig mapping;
  // mapping.<side>.workspace_calibration: the file `ace calib workspace` wrote for that
  // exoskeleton arm (empty: none); loaded with the configuration, Eq. 1 is then anchored at it.
  std::string workspace_file[2];
  bool has_workspace[2] = {false, false};
  mapping::WorkspaceMapping workspace[2];

  // Robot.
  BackendKind backend = BackendKind::xarm_mock;
  RobotArmSettings arm[2];         // indexed by mapping::Side of the robot arm
  double velocity_scale = 0.5;     // of each joint's model velocity limit
  double max_acceleration = 20.0;  // [rad/s^2] per joint
  double enable_threshold = 4.0;   // [rad] safe enable: first target vs measured
  double watchdog_ms = 50.0;       // commands older than this hold the arm
  BaseControl base = BaseControl::none;
  double base_speed = 0.3;  // [m/s] fixed walking speed of the gesture command
  B1Z1Settings b1z1;        // b1z1_udp
  H1DdsSettings h1_dds;     // h1_dds

  RecordSettings record;
  Ros2Settings ros2;

  std::string telemetry_file = "build/ace-run-latency.txt";
};

const char* to_string(ExoSource s);
const char* to_string(HandSource s);
const char* to_string(EndEffector e);
const char* to_string(HandModel m);
const char* to_string(BackendKind b);

// The simulated rig: xArm7 + Ability hands, normal mode, emulated exoskeleton, scripted hands,
// xArm mock controllers in-process.
RunConfig default_run_config();

// Reads a run configuration file over the defaults. Every key is checked.
Status load_run_config(const std::string& file, RunConfig& out);
Status parse_run_config(const std::string& text, const std::string& name, RunConfig& out);

// Cross-key checks (also run by the loaders).
Status validate(const RunConfig& config);

// The input of exoskeleton arm `exo_side`'s hand stage under hand.source video or camera, or
// null when that arm has no camera: hand.video / --video is the right arm's, or the left arm's
// when the right exoskeleton arm is off and the left has none of its own.
const HandInputSettings* hand_input_of(const RunConfig& config, int exo_side);
// Describes one hand input for messages: the video path or "DEVICE WxH@FPS FORMAT".
std::string describe_hand_input(const RunConfig& config, const HandInputSettings& input);

// Hands each loaded workspace calibration to the mapper (after its configure()).
void apply_workspace_calibrations(const RunConfig& config, mapping::ModeMapper& mapper);

}  // namespace ace::app
