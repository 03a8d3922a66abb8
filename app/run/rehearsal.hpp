#pragma once
// `ace rehearse`: a hardware configuration run against emulators of its devices, with the real
// wire backends, so that everything but the hardware itself is exercised before a robot is
// connected. prepare() starts what the configuration needs and points it there:
//   - each serial exoskeleton arm: the servo-bus emulator on a pty, playing an operator's motion,
//     and a calibration file for that pty (sign +1, offset 0: the emulator's convention) in a
//     scratch calibration folder, so `ace run`'s own lookup finds it;
//   - each xArm (robot.backend xarm): an xArm controller emulator on loopback TCP, starting at
//     `start` when given (the rehearsal finds the mapping's first target in a first pass and
//     starts the emulators there, as an operator matches the exoskeleton to the robot);
//   - a B1 + Z1 (robot.backend b1z1_udp): the B1 and Z1 simulators of `ace emu b1` and
//     `ace emu z1` on loopback UDP, the Z1 at `start` likewise;
//   - each H1-class arm (robot.backend h1_can): the MIT motors of `ace emu can-arm` at `start`
//     on vcan0 / vcan1 when this kernel has both up (one per arm: both use motor ids 1-4),
//     otherwise on an in-process CAN bus per arm (notes() says which and why), and its Inspire
//     hand of `ace emu inspire` on a pty;
//   - a Unitree H1 over DDS (robot.backend h1_dds): the H1 simulator of `ace emu h1` in process,
//     loopback only, on a DDS domain of its own, the arms at `start`.
// Other backends are refused with a message saying so. Set-up only.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/run/run_config.hpp"
#include "firmware_like/status.hpp"
#include "hal/dynamixel/emulator.hpp"
#include "hal/h1/arm_emulator.hpp"
#include "hal/h1_dds/h1_sim_server.hpp"
#include "hal/unitree/sim_server.hpp"
#include "hal/xarm/mock_server.hpp"

namespace ace::app {

class Rehearsal {
 public:
  Rehearsal() = default;
  ~Rehearsal();
  Rehearsal(const Rehearsal&) = delete;
  Rehearsal& operator=(const Rehearsal&) = delete;

  // Starts the exoskeleton emulators and writes their calibrations into `calib_dir` (set as
  // ACE_CALIB_DIR); `config` then names their ptys.
  // The emulated operator holds the exoskeleton still (at its motion's first pose) until
  // release_exo(), as an operator holds the pose matched to the robot until it enables: both
  // passes then see the same first target, however long the second pass takes to start.
  Status start_exo(RunConfig& config, const std::string& calib_dir);
  // Any thread: the operator starts to move (the motion runs on from its first pose).
  void release_exo() noexcept { exo_held_->store(false, std::memory_order_relaxed); }
  // (Re)starts the robot emulators, each robot arm at start[side] (null: all zero).
  Status start_robots(RunConfig& config, const std::array<std::array<double, 7>, 2>* start);
  void stop();
  const std::vector<std::string>& notes() const { return notes_; }
  // What each robot emulator received since it (re)started; before stop().
  struct Received {
    std::string device;  // "robot.right: xArm controller", "robot.b1z1: Z1 controller", ...
    std::uint64_t count = 0;
    const char* unit = "commands";  // "servo commands", "CAN frames", "bytes"
  };
  std::vector<Received> received() const;

 private:
  Status start_xarms(RunConfig& config, const std::array<std::array<double, 7>, 2>* start);
  Status start_b1z1(RunConfig& config, const std::array<std::array<double, 7>, 2>* start);
  Status start_h1(RunConfig& config, const std::array<std::array<double, 7>, 2>* start);
  Status start_h1_dds(RunConfig& config, const std::array<std::array<double, 7>, 2>* start);

  std::array<std::unique_ptr<dxl::Emulator>, 2> exo_;
  std::shared_ptr<std::atomic<bool>> exo_held_ = std::make_shared<std::atomic<bool>>(true);
  std::array<std::unique_ptr<xarm::MockServer>, 2> xarm_;
  std::unique_ptr<unitree::SimServer> unitree_;
  std::unique_ptr<h1dds::H1SimServer> h1_dds_;
  // Their buses outlive stop(): a pipeline built on them (after this Rehearsal, so destroyed
  // before it) may still send on them when it is destroyed.
  std::array<std::unique_ptr<h1::ArmEmulator>, 2> h1_;
  bool can_on_vcan_ = false;
  std::vector<std::string> notes_;
};

}  // namespace ace::app
