#pragma once
// `ace run`'s ROS 2 topics (ros2.enabled, or --ros2): the topics' configuration from the run's
// (joint names per arm, which arms and exoskeleton sides exist), the RosTapStage on the control
// loop, and what /diagnostics says (the run's state, its faults, each robot arm's link) and what
// an external e-stop on <ns>/estop does (the same as the e key: every arm stops, commands are
// blocked). Set-up allocates; describe() and external_estop() do not and never block.

#include <cstdio>

#include "app/run/pipeline.hpp"
#include "pipeline/ros2/ros_topics.hpp"

namespace ace::app {

// The topics' configuration of a run (exposed for tests).
ros2::RosTopicsConfig ros_topics_config(Pipeline& pipeline);

class RosBridge final : public ros2::RosRunSource {
 public:
  explicit RosBridge(Pipeline& pipeline) : pipeline_(pipeline) {}
  RosBridge(const RosBridge&) = delete;
  RosBridge& operator=(const RosBridge&) = delete;
  ~RosBridge() override { stop(); }

  // After build(), before the pipeline starts: opens the topics and adds the tap stage.
  Status open();
  // After the pipeline started: starts publishing.
  Status start();
  void stop() noexcept { topics_.stop(); }
  bool active() const noexcept { return opened_; }
  const ros2::RosTopics& topics() const noexcept { return topics_; }
  // One summary line: cycles, samples written and refused, allocations, external e-stops.
  void print_summary(std::FILE* out) const;

  void describe(ros2::DiagnosticsMessage& out) noexcept override;
  void external_estop() noexcept override;

 private:
  Pipeline& pipeline_;
  ros2::RosFrameChannel frames_;
  ros2::RosTopics topics_;
  bool opened_ = false;
};

}  // namespace ace::app
