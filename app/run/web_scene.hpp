#pragma once
// The console's 3D view of the robot: for every enabled robot arm the joint origins, by forward
// kinematics of its own copy of the arm model the IK uses at the newest measured joints, its
// mapped target and its safety sphere, all in the robot root frame, as JSON for the page.
//
// Off the loops: the measured states and the targets come through latest-value channels the
// control loop writes (wait-free, it never waits for the console), and the kinematics are this
// object's own (the loop's solvers hold per-call state). append_json() runs on the console
// server's thread only: it is those channels' one reader.

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>

#include "app/run/arm_solver.hpp"
#include "app/run/messages.hpp"
#include "app/run/robot_stage.hpp"
#include "firmware_like/status.hpp"

namespace ace::app {

class Pipeline;

class WebScene {
 public:
  // After pipeline.build(), before start(): loads each enabled arm's model and connects the
  // channels. Fails with the model file's error.
  Status attach(Pipeline& pipeline);
  bool attached() const noexcept { return targets_ != nullptr; }
  // Appends `"scene":{...}` (a key and its object) to a JSON object being written.
  void append_json(std::string& out);

 private:
  struct Arm {
    std::unique_ptr<ArmSolver> kinematics;
    RobotStateChannel* states = nullptr;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    robot::RobotState last{};
  };
  std::array<Arm, 2> arms_{};  // by robot side; no kinematics: disabled
  TargetChannel* targets_ = nullptr;
  TargetSnapshot target_{};
};

}  // namespace ace::app
