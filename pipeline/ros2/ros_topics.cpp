#include "pipeline/ros2/ros_topics.hpp"

#include <time.h>

#include "firmware_like/alloc_guard.hpp"
#include "firmware_like/thread_plan.hpp"
#include "pipeline/ros2/ros_names.hpp"

namespace ace::ros2 {
namespace {

const char* const kSide[2] = {"left", "right"};

Nanos realtime_minus_monotonic() noexcept {
  timespec real{}, mono{};
  clock_gettime(CLOCK_REALTIME, &real);
  clock_gettime(CLOCK_MONOTONIC, &mono);
  return (static_cast<Nanos>(real.tv_sec) - static_cast<Nanos>(mono.tv_sec)) * kNanosPerSecond +
         (static_cast<Nanos>(real.tv_nsec) - static_cast<Nanos>(mono.tv_nsec));
}

// RELIABLE and VOLATILE, as rclcpp's default profile: it matches every default ROS subscriber
// (RELIABLE readers, and best-effort ones too), and durability VOLATILE is what they request.
// History is not matched between endpoints, and the writers keep only the newest sample: a
// reliable writer holds every unacknowledged sample of its history, so a deeper one (rclcpp's 10,
// tf2's 100) holds a backlog of stale states at 100 Hz, more than the writer's preallocated
// samples, and then allocates; a subscriber wants the newest state, not a queue of old ones. A
// reader that stops acknowledging can hold a write up to max_blocking: on this thread that costs
// a late sample, never the control loop.
constexpr int kDepth = 1;

dds::Qos ros_writer_qos(int depth) noexcept {
  return {dds::Reliability::Reliable, dds::Durability::Volatile, depth, 5 * kNanosPerMilli};
}

}  // namespace

Status RosTopics::open_writer(dds::Writer& w, const std::string& ros_name, dds::TypeId type,
                              int depth, const void* largest) {
  const std::string topic = dds_topic(ros_name);
  return w.open(participant_, topic.c_str(), type, ros_writer_qos(depth), largest);
}

Status RosTopics::open(const RosTopicsConfig& config, RosFrameChannel& frames,
                       RosRunSource& source) {
  stop();
  config_ = config;
  frames_ = &frames;
  source_ = &source;
  if (Status s = check_namespace(config_.ros_namespace); !s) return s;
  if (!(config_.rate_hz >= 1.0 && config_.rate_hz <= 1000.0)) {
    return Status::error("ros2: rate_hz must be in [1, 1000]");
  }
  if (!(config_.diagnostics_hz >= 0.1 && config_.diagnostics_hz <= config_.rate_hz)) {
    return Status::error("ros2: diagnostics_hz must be in [0.1, rate_hz]");
  }
  if (!dds::available()) return Status::error("ros2: this build has no DDS (Cyclone DDS)");
  // ROS 2 adds a remote participant to its graph only when its USER_DATA names an enclave, as
  // rmw_cyclonedds and rmw_fastrtps write it.
  dds::ParticipantConfig pc = config_.participant;
  if (pc.user_data.empty()) pc.user_data = "enclave=/;";
  if (Status s = participant_.open(pc); !s) return std::move(s).context("ros2");
  const std::string& ns = config_.ros_namespace;
  const dds::ros::Time zero{0, 0};
  for (int r = 0; r < 2; ++r) {
    if (!config_.robot_arm[static_cast<std::size_t>(r)]) continue;
    ArmTopics& a = arms_[static_cast<std::size_t>(r)];
    const std::string base = frame_id(ns, std::string("robot_") + kSide[r] + "_base");
    for (const auto* names : {&config_.measured_names[static_cast<std::size_t>(r)],
                              &config_.commanded_names[static_cast<std::size_t>(r)]}) {
      if (names->empty() || names->size() > robot::kMaxArmJoints + robot::kMaxHandJoints) {
        return Status::error(std::string("ros2: robot ") + kSide[r] + " arm has " +
                             std::to_string(names->size()) + " joint names");
      }
    }
    a.measured.configure(base, config_.measured_names[static_cast<std::size_t>(r)]);
    a.commanded.configure(base, config_.commanded_names[static_cast<std::size_t>(r)]);
    a.target.configure(base);
    const std::string prefix = std::string("robot/") + kSide[r] + "/";
    for (Status s :
         {open_writer(a.joint_states, ros_topic(ns, prefix + "joint_states"),
                      dds::TypeId::RosJointState, kDepth, &a.measured.message()),
          open_writer(a.joint_commands, ros_topic(ns, prefix + "joint_commands"),
                      dds::TypeId::RosJointState, kDepth, &a.commanded.message()),
          open_writer(a.target_pose, ros_topic(ns, prefix + "target_pose"),
                      dds::TypeId::RosPoseStamped, kDepth, &a.target.fill(zero, RosPose{}))}) {
      if (!s) return std::move(s).context("ros2");
    }
    a.tf_slot = tf_.add(base, frame_id(ns, std::string("robot_") + kSide[r] + "_target"));
  }
  for (int e = 0; e < 2; ++e) {
    if (!config_.exo_arm[static_cast<std::size_t>(e)]) continue;
    ExoTopics& x = exos_[static_cast<std::size_t>(e)];
    x.wrist.configure(frame_id(ns, "operator"));
    x.keypoints.configure(frame_id(ns, std::string("exo_") + kSide[e] + "_hand"));
    const std::string prefix = std::string("exo/") + kSide[e] + "/";
    const std::array<std::array<float, 3>, 21> none{};
    for (Status s :
         {open_writer(x.wrist_pose, ros_topic(ns, prefix + "wrist_pose"),
                      dds::TypeId::RosPoseStamped, kDepth, &x.wrist.fill(zero, RosPose{})),
          open_writer(x.hand_keypoints, ros_topic(ns, prefix + "hand_keypoints"),
                      dds::TypeId::RosPoseArray, kDepth, &x.keypoints.fill(zero, none))}) {
      if (!s) return std::move(s).context("ros2");
    }
    x.tf_slot =
        tf_.add(frame_id(ns, "operator"), frame_id(ns, std::string("exo_") + kSide[e] + "_wrist"));
  }
  // /tf and /diagnostics are global names by ROS convention (tf2_ros, the diagnostic
  // aggregator); tf2_ros's own QoS keeps 100.
  tf_.begin();
  for (std::size_t s = 0; s < tf_.slots(); ++s) tf_.put(s, zero, RosPose{});
  diagnostics_.fill_largest();
  for (Status s :
       {open_writer(tf_writer_, "/tf", dds::TypeId::RosTFMessage, kDepth, &tf_.message()),
        open_writer(diagnostics_writer_, "/diagnostics", dds::TypeId::RosDiagnosticArray, kDepth,
                    &diagnostics_.message())}) {
    if (!s) return std::move(s).context("ros2");
  }
  diagnostics_.begin(zero);
  if (config_.estop_topic) {
    // RELIABLE, as a ROS publisher's default: an e-stop must not be lost to a dropped packet.
    // It matches reliable publishers only (ros2 topic pub and rclcpp's default are reliable).
    const dds::Qos q{dds::Reliability::Reliable, dds::Durability::Volatile, 10, 0};
    const std::string topic = dds_topic(ros_topic(ns, "estop"));
    if (Status s = estop_reader_.open(participant_, topic.c_str(), dds::TypeId::RosBool, q, 8); !s)
      return std::move(s).context("ros2");
  }
  period_ = static_cast<Nanos>(1e9 / config_.rate_hz);
  diagnostics_period_ = static_cast<Nanos>(1e9 / config_.diagnostics_hz);
  next_diagnostics_ = 0;
  have_frame_ = false;
  return Status::ok();
}

Status RosTopics::start() {
  if (!participant_.is_open()) return Status::error("ros2: start before open");
  if (thread_.joinable()) return Status::ok();
  stop_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
  return Status::ok();
}

void RosTopics::stop() noexcept {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

void RosTopics::run() noexcept {
  (void)rt::apply_thread_class(rt::ThreadClass::kService, "ros2");
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  while (!stop_.load(std::memory_order_relaxed)) {
    const Nanos now = static_cast<Nanos>(next.tv_sec) * kNanosPerSecond + next.tv_nsec;
    publish_cycle(now);
    const Nanos due = now + period_;
    next.tv_sec = static_cast<time_t>(due / kNanosPerSecond);
    next.tv_nsec = static_cast<long>(due % kNanosPerSecond);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
    }
  }
}

void RosTopics::write(dds::Writer& w, const void* sample) noexcept {
  if (!w.is_open()) return;
  if (w.write(sample)) {
    writes_.fetch_add(1, std::memory_order_relaxed);
  } else {
    refused_.fetch_add(1, std::memory_order_relaxed);
  }
}

void RosTopics::publish_cycle(Nanos now) noexcept {
  const alloc::Scope scope;
  const Nanos offset = realtime_minus_monotonic();
  take_estop();
  if (frames_->read_new(frame_)) have_frame_ = true;
  if (have_frame_) publish_state(offset);
  if (now >= next_diagnostics_) {
    publish_diagnostics(now, offset);
    next_diagnostics_ = now + diagnostics_period_;
  }
  const std::uint64_t n = cycles_.fetch_add(1, std::memory_order_relaxed) + 1;
  if (n > kWarmupCycles) allocations_.fetch_add(scope.allocations(), std::memory_order_relaxed);
}

void RosTopics::publish_state(Nanos offset) noexcept {
  tf_.begin();
  for (std::size_t r = 0; r < 2; ++r) {
    if (!config_.robot_arm[r]) continue;
    ArmTopics& a = arms_[r];
    const RosArm& in = frame_.arm[r];
    if (in.measured_stamp > 0) {
      write(a.joint_states,
            &a.measured.fill(ros_time(in.measured_stamp, offset), in.measured.data()));
    }
    if (in.commanded_stamp > 0) {
      write(a.joint_commands,
            &a.commanded.fill(ros_time(in.commanded_stamp, offset), in.commanded.data()));
    }
    if (in.target.valid) {
      const dds::ros::Time t = ros_time(in.target.stamp, offset);
      write(a.target_pose, &a.target.fill(t, in.target));
      tf_.put(a.tf_slot, t, in.target);
    }
  }
  for (std::size_t e = 0; e < 2; ++e) {
    if (!config_.exo_arm[e]) continue;
    ExoTopics& x = exos_[e];
    const RosExo& in = frame_.exo[e];
    if (in.wrist.valid) {
      const dds::ros::Time t = ros_time(in.wrist.stamp, offset);
      write(x.wrist_pose, &x.wrist.fill(t, in.wrist));
      tf_.put(x.tf_slot, t, in.wrist);
    }
    // A camera frame is published once, when it is new, not at every cycle.
    if (in.hand_present && in.hand_stamp != x.last_hand) {
      write(x.hand_keypoints, &x.keypoints.fill(ros_time(in.hand_stamp, offset), in.keypoints));
      x.last_hand = in.hand_stamp;
    }
  }
  if (tf_.message().transforms.length > 0) write(tf_writer_, &tf_.message());
}

void RosTopics::publish_diagnostics(Nanos now, Nanos offset) noexcept {
  diagnostics_.begin(ros_time(now, offset));
  source_->describe(diagnostics_);
  write(diagnostics_writer_, &diagnostics_.message());
}

void RosTopics::take_estop() noexcept {
  if (!estop_reader_.is_open()) return;
  std::array<dds::ros::Bool, 8> samples{};
  const int n = estop_reader_.take(samples.data(), sizeof(dds::ros::Bool), monotonic_now());
  for (int i = 0; i < n; ++i) {
    if (!samples[static_cast<std::size_t>(i)].data) continue;
    estops_.fetch_add(1, std::memory_order_relaxed);
    source_->external_estop();
  }
}

std::uint64_t RosTopics::pool_misses() const noexcept {
  std::uint64_t n = tf_writer_.pool_misses() + diagnostics_writer_.pool_misses();
  for (const ArmTopics& a : arms_) {
    n +=
        a.joint_states.pool_misses() + a.joint_commands.pool_misses() + a.target_pose.pool_misses();
  }
  for (const ExoTopics& x : exos_) n += x.wrist_pose.pool_misses() + x.hand_keypoints.pool_misses();
  return n;
}

std::uint32_t RosTopics::matched_readers() const noexcept {
  std::uint32_t n = tf_writer_.matched() + diagnostics_writer_.matched();
  for (const ArmTopics& a : arms_) {
    n += a.joint_states.matched() + a.joint_commands.matched() + a.target_pose.matched();
  }
  for (const ExoTopics& x : exos_) n += x.wrist_pose.matched() + x.hand_keypoints.matched();
  return n;
}

}  // namespace ace::ros2
