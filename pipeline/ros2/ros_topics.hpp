#pragma once
// ace-rt's state on standard ROS 2 topics, from plain DDS (hal/dds, Cyclone): what `ros2 topic
// list` / `echo` on a ROS 2 Humble or Jazzy machine of the same domain see, with ROS 2's topic
// and type names and QoS (docs/ros2.md lists every topic):
//
//   <ns>/robot/<side>/joint_states    sensor_msgs/JointState    measured arm + hand joints
//   <ns>/robot/<side>/joint_commands  sensor_msgs/JointState    commanded (after the safety chain)
//   <ns>/robot/<side>/target_pose     geometry_msgs/PoseStamped the mapping's target
//   <ns>/exo/<side>/wrist_pose        geometry_msgs/PoseStamped the exoskeleton's wrist
//   <ns>/exo/<side>/hand_keypoints    geometry_msgs/PoseArray   21 keypoints, hand wrist frame
//   /tf                               tf2_msgs/TFMessage        wrists and targets
//   /diagnostics                      diagnostic_msgs/DiagnosticArray  run state and faults
//   <ns>/estop (subscribed)           std_msgs/Bool             true: e-stop, as the key
//
// Off the control loop: its own thread (service class) reads the newest RosFrame the loop
// wrote and publishes at a fixed rate. Set-up allocates; publishing does not (the messages'
// storage is sized at start, the writers reuse preallocated serialized samples).

#include <array>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "hal/dds/dds.hpp"
#include "pipeline/ros2/ros_frame.hpp"
#include "pipeline/ros2/ros_messages.hpp"

namespace ace::ros2 {

struct RosTopicsConfig {
  std::string ros_namespace = "/ace";
  dds::ParticipantConfig participant;
  double rate_hz = 100.0;           // joint states, poses, keypoints, tf
  double diagnostics_hz = 2.0;      // /diagnostics
  std::array<bool, 2> robot_arm{};  // robot arms published (left, right)
  std::array<bool, 2> exo_arm{};    // exoskeleton arms published
  // Per robot arm: the joint names of RosArm::measured and RosArm::commanded (arm joints, then
  // the hand joints; the measured list has the hand's only when the robot reports them).
  std::array<std::vector<std::string>, 2> measured_names;
  std::array<std::vector<std::string>, 2> commanded_names;
  std::string hardware_id = "ace";  // DiagnosticStatus.hardware_id: the robot platform
  bool estop_topic = true;          // subscribe to <ns>/estop
};

// What the topics need from the run, called on the topics' thread.
class RosRunSource {
 public:
  virtual ~RosRunSource() = default;
  // Adds the run's statuses (must not block).
  virtual void describe(DiagnosticsMessage& out) noexcept = 0;
  // A true arrived on <ns>/estop.
  virtual void external_estop() noexcept = 0;
};

class RosTopics {
 public:
  RosTopics() = default;
  RosTopics(const RosTopics&) = delete;
  RosTopics& operator=(const RosTopics&) = delete;
  ~RosTopics() { stop(); }

  // Opens the participant, writers and the e-stop reader (allocates, may fail).
  Status open(const RosTopicsConfig& config, RosFrameChannel& frames, RosRunSource& source);
  // Starts the publishing thread after open().
  Status start();
  void stop() noexcept;
  // One publishing cycle on the calling thread (the thread's body; tests and the bench).
  void publish_cycle(Nanos now) noexcept;

  const RosTopicsConfig& config() const noexcept { return config_; }
  // Any thread.
  std::uint64_t cycles() const noexcept { return cycles_.load(std::memory_order_relaxed); }
  std::uint64_t writes() const noexcept { return writes_.load(std::memory_order_relaxed); }
  std::uint64_t refused() const noexcept { return refused_.load(std::memory_order_relaxed); }
  std::uint64_t estops() const noexcept { return estops_.load(std::memory_order_relaxed); }
  // Heap allocations of publishing cycles after the first kWarmupCycles (Cyclone fills its free
  // lists in those): 0 is the design.
  std::uint64_t allocations() const noexcept {
    return allocations_.load(std::memory_order_relaxed);
  }
  static constexpr std::uint64_t kWarmupCycles = 50;
  // Writes that missed the preallocated samples (Cyclone still held every one).
  std::uint64_t pool_misses() const noexcept;
  // Readers matched on every writer, summed (set-up and tests).
  std::uint32_t matched_readers() const noexcept;

 private:
  struct ArmTopics {
    dds::Writer joint_states, joint_commands, target_pose;
    JointStateMessage measured, commanded;
    PoseStampedMessage target;
    std::size_t tf_slot = 0;
  };
  struct ExoTopics {
    dds::Writer wrist_pose, hand_keypoints;
    PoseStampedMessage wrist;
    KeypointsMessage keypoints;
    Nanos last_hand = 0;
    std::size_t tf_slot = 0;
  };
  Status open_writer(dds::Writer& w, const std::string& ros_name, dds::TypeId type, int depth,
                     const void* largest);
  void write(dds::Writer& w, const void* sample) noexcept;
  void publish_state(Nanos realtime_offset) noexcept;
  void publish_diagnostics(Nanos now, Nanos realtime_offset) noexcept;
  void take_estop() noexcept;
  void run() noexcept;

  RosTopicsConfig config_;
  RosFrameChannel* frames_ = nullptr;
  RosRunSource* source_ = nullptr;
  dds::Participant participant_;
  std::array<ArmTopics, 2> arms_;
  std::array<ExoTopics, 2> exos_;
  dds::Writer tf_writer_, diagnostics_writer_;
  TransformsMessage tf_;
  DiagnosticsMessage diagnostics_;
  dds::Reader estop_reader_;
  RosFrame frame_{};
  bool have_frame_ = false;
  Nanos period_ = 0;
  Nanos diagnostics_period_ = 0;
  Nanos next_diagnostics_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> cycles_{0}, writes_{0}, refused_{0}, estops_{0}, allocations_{0};
};

}  // namespace ace::ros2
