#include "app/run/rehearsal.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/run/h1_dds_parts.hpp"
#include "calib/calibration_file.hpp"
#include "hal/dynamixel/emulator_motion.hpp"

namespace ace::app {

namespace {

// Virtual CAN interfaces the H1 rehearsal serves on when this kernel has them up (one per arm:
// both arms use motor ids 1-4), as docs/bring-up.md section 4 tells how to create them.
constexpr const char* kRehearsalVcan[2] = {"vcan0", "vcan1"};

// Empty when `name` is a virtual CAN interface that is up, else why not. A real adapter is
// never taken: it could reach real motors.
std::string vcan_unusable(const std::string& name) {
  const std::filesystem::path sys = std::filesystem::path("/sys/class/net") / name;
  std::error_code ec;
  if (!std::filesystem::exists(sys, ec)) return name + " does not exist";
  if (std::filesystem::exists(sys / "device", ec)) return name + " is a real adapter, not vcan";
  int type = 0;
  std::ifstream(sys / "type") >> type;
  constexpr int kArphrdCan = 280;  // linux/if_arp.h
  if (type != kArphrdCan) return name + " is not a CAN interface";
  can::SocketCan probe;
  if (Status s = probe.open({name, false}); !s) return s.message();
  return {};
}

}  // namespace

Rehearsal::~Rehearsal() {
  stop();
}

Status Rehearsal::start_exo(RunConfig& c, const std::string& calib_dir) {
  if (c.exo_source != ExoSource::serial) return Status::ok();
  setenv("ACE_CALIB_DIR", calib_dir.c_str(), 1);
  for (int e = 0; e < 2; ++e) {
    ExoArmSettings& a = c.exo[e];
    if (!a.enabled) continue;
    const char* side = e == 0 ? "left" : "right";
    dxl::EmulatorOptions o;
    // Held at the first pose until release_exo(), then on from there (no jump): the time the
    // motion sees starts when the hold ends. Called on the emulator's thread only.
    o.motion = [held = exo_held_,
                motion = dxl::human_motion(static_cast<unsigned>(a.motion_seed + e)),
                released_at = -1.0](double t, std::span<double> angles) mutable {
      if (held->load(std::memory_order_relaxed)) {
        motion(0.0, angles);
        return;
      }
      if (released_at < 0) released_at = t;
      motion(t - released_at, angles);
    };
    auto emu = std::make_unique<dxl::Emulator>();
    if (Status s = emu->start(o); !s) return std::move(s).context(std::string("exo.") + side);
    calib::ArmCalibration cal;
    cal.arm = side;
    cal.adapter = emu->path();
    const std::string file = calib::default_calibration_path(emu->path());
    if (Status s = calib::save_calibration(file, cal); !s) return s;
    notes_.push_back(std::string("exo.") + side + ": servo-bus emulator on " + emu->path() +
                     " instead of " + a.port + " (calibration " + file + ")");
    a.port = emu->path();
    a.calibration.clear();
    a.port_where.clear();
    a.calibration_where.clear();
    exo_[static_cast<std::size_t>(e)] = std::move(emu);
  }
  return Status::ok();
}

Status Rehearsal::start_robots(RunConfig& c, const std::array<std::array<double, 7>, 2>* start) {
  switch (c.backend) {
    case BackendKind::xarm:
      return start_xarms(c, start);
    case BackendKind::b1z1_udp:
      return start_b1z1(c, start);
    case BackendKind::h1_can:
      return start_h1(c, start);
    case BackendKind::h1_dds:
      return start_h1_dds(c, start);
    default:
      return Status::error(std::string("robot.backend ") + to_string(c.backend) +
                           ": not rehearsed; start that backend's emulators by hand "
                           "(docs/bring-up.md, section 4)");
  }
}

Status Rehearsal::start_b1z1(RunConfig& c, const std::array<std::array<double, 7>, 2>* start) {
  if (unitree_) unitree_->stop();
  unitree_.reset();
  // One Z1 on the B1: the enabled arm's (the backend refuses two).
  int side = -1;
  for (int r = 0; r < 2 && side < 0; ++r) {
    if (c.arm[r].enabled) side = r;
  }
  std::array<float, unitree::z1::kJoints> z1_start{};  // the gripper (last) closed at 0
  if (start != nullptr && side >= 0) {
    // The first target's six arm joints; the gripper is no part of the safe enable.
    for (std::size_t j = 0; j + 1 < z1_start.size(); ++j) {
      z1_start[j] = static_cast<float>((*start)[static_cast<std::size_t>(side)][j]);
    }
  }
  auto sims = std::make_unique<unitree::SimServer>();
  if (Status s = sims->start(z1_start); !s) return std::move(s).context("robot.b1z1");
  B1Z1Settings& b = c.b1z1;
  if (start == nullptr) {
    notes_.push_back(
        "robot.b1z1: B1 sport-service emulator on 127.0.0.1:" + std::to_string(sims->b1_port()) +
        " instead of " + b.b1_address + ":" + std::to_string(b.b1_port) +
        ", Z1 controller emulator on 127.0.0.1:" + std::to_string(sims->z1_port()) +
        " instead of " + b.z1_address + ":" + std::to_string(b.z1_port));
  }
  b.b1_address = "127.0.0.1";
  b.b1_port = sims->b1_port();
  b.z1_address = "127.0.0.1";
  b.z1_port = sims->z1_port();
  // Free local ports: the real machine's fixed ones (8090, 8072) may be taken here.
  b.b1_local_port = 0;
  b.z1_local_port = 0;
  unitree_ = std::move(sims);
  return Status::ok();
}

Status Rehearsal::start_h1(RunConfig& c, const std::array<std::array<double, 7>, 2>* start) {
  for (auto& e : h1_) {
    if (e) e->stop();
    e.reset();
  }
  if (start == nullptr) {
    // Chosen once: vcan when this kernel has both interfaces up, else the in-process bus.
    std::string why;
    for (const char* name : kRehearsalVcan) {
      if (why.empty()) why = vcan_unusable(name);
    }
    can_on_vcan_ = why.empty();
    notes_.push_back(can_on_vcan_
                         ? std::string("CAN: the motor emulators serve on ") + kRehearsalVcan[0] +
                               " and " + kRehearsalVcan[1] + " (virtual CAN of this kernel)"
                         : "CAN: the motor emulators serve on an in-process CAN bus per arm (" +
                               why + ")");
  }
  for (int r = 0; r < 2; ++r) {
    RobotArmSettings& a = c.arm[r];
    if (!a.enabled) continue;
    const std::size_t side = static_cast<std::size_t>(r);
    const char* name = r == 0 ? "robot.left" : "robot.right";
    H1ArmSettings& h = a.h1;
    h1::ArmEmulatorOptions o;
    o.motor_ids = h.motor_ids;
    for (std::size_t j = 0; j < h.motor_ids.size(); ++j) {
      // The motors report motor = sign * joint + offset (the backend's convention).
      const double joint = start != nullptr && j < 7 ? (*start)[side][j] : 0.0;
      const double sign = h.signs.empty() ? 1.0 : h.signs[j];
      const double offset = h.offsets.empty() ? 0.0 : h.offsets[j];
      o.initial_positions.push_back(sign * joint + offset);
    }
    if (can_on_vcan_) o.interface = kRehearsalVcan[side];
    o.hand = !h.hand_device.empty();
    o.hand_config.id = static_cast<std::uint8_t>(h.hand_id);
    o.hand_config.framing =
        h.hand_modbus ? inspire::Framing::ModbusRtu : inspire::Framing::ProtocolA;
    auto emu = std::make_unique<h1::ArmEmulator>();
    if (Status s = emu->start(o); !s) return std::move(s).context(name);
    if (start == nullptr) {
      notes_.push_back(std::string(name) + ": MIT motor emulators on " +
                       (can_on_vcan_ ? std::string(kRehearsalVcan[side]) : "the in-process bus") +
                       " instead of " + h.interface);
      if (o.hand) {
        notes_.push_back(std::string(name) + ".hand: Inspire hand emulator on " + emu->hand_path() +
                         " instead of " + h.hand_device);
      }
    }
    h.bus = emu->host_bus();
    if (can_on_vcan_) h.interface = kRehearsalVcan[side];
    if (o.hand) h.hand_device = emu->hand_path();
    h1_[side] = std::move(emu);
  }
  return Status::ok();
}

Status Rehearsal::start_xarms(RunConfig& c, const std::array<std::array<double, 7>, 2>* start) {
  for (auto& m : xarm_) {
    if (m) m->stop();
    m.reset();
  }
  for (int r = 0; r < 2; ++r) {
    RobotArmSettings& a = c.arm[r];
    if (!a.enabled) continue;
    xarm::MockServerOptions o;
    if (start != nullptr) o.controller.initial_joints = (*start)[static_cast<std::size_t>(r)];
    auto mock = std::make_unique<xarm::MockServer>();
    if (Status s = mock->start(o); !s) {
      return std::move(s).context(std::string("robot.") + (r == 0 ? "left" : "right"));
    }
    if (start == nullptr) {
      notes_.push_back(
          std::string("robot.") + (r == 0 ? "left" : "right") +
          ": xArm controller emulator on 127.0.0.1:" + std::to_string(mock->control_port()) +
          " (reports " + std::to_string(mock->report_port()) + ") instead of " + a.host);
    }
    a.host = "127.0.0.1";
    a.control_port = mock->control_port();
    a.report_port = mock->report_port();
    xarm_[static_cast<std::size_t>(r)] = std::move(mock);
  }
  return Status::ok();
}

Status Rehearsal::start_h1_dds(RunConfig& c, const std::array<std::array<double, 7>, 2>* start) {
  if (h1_dds_) h1_dds_->stop();
  h1_dds_.reset();
  h1dds::H1DdsConfig robot;
  if (Status s = make_h1_dds_config(c, robot); !s) return std::move(s).context("robot.h1_dds");
  // A domain of this process's own, loopback only: a real H1 on the lab network (domain 0) can
  // neither hear the rehearsal nor answer it.
  const int domain = 100 + static_cast<int>(getpid() % 100);
  h1dds::H1SimConfig sim;
  sim.participant.domain = domain;
  sim.participant.loopback_only = true;
  sim.hands = robot.hands;
  std::vector<std::pair<int, double>> pose;
  if (start != nullptr) {
    for (std::size_t r = 0; r < 2; ++r) {
      const auto& joints = robot.arm[r];
      for (std::size_t j = 0; j < joints.size() && j < (*start)[r].size(); ++j) {
        pose.emplace_back(joints[j].slot, (*start)[r][j]);
      }
    }
  }
  auto server = std::make_unique<h1dds::H1SimServer>();
  if (Status s = server->start(sim, pose); !s) return std::move(s).context("robot.h1_dds");
  H1DdsSettings& h = c.h1_dds;
  if (start == nullptr) {
    notes_.push_back("robot.h1_dds: H1 simulator (ace emu h1) in process on DDS domain " +
                     std::to_string(domain) + ", loopback only, instead of domain " +
                     std::to_string(h.domain) +
                     (h.interface.empty() ? std::string() : " on " + h.interface));
  }
  h.domain = domain;
  h.loopback = true;
  h.interface.clear();
  h1_dds_ = std::move(server);
  return Status::ok();
}

std::vector<Rehearsal::Received> Rehearsal::received() const {
  std::vector<Received> out;
  for (int r = 0; r < 2; ++r) {
    const auto& m = xarm_[static_cast<std::size_t>(r)];
    if (m) {
      out.push_back({std::string("robot.") + (r == 0 ? "left" : "right") + ": xArm controller",
                     m->snapshot().servo_commands, "servo commands"});
    }
  }
  for (int r = 0; r < 2; ++r) {
    const auto& e = h1_[static_cast<std::size_t>(r)];
    if (!e) continue;
    const std::string side = r == 0 ? "robot.left" : "robot.right";
    out.push_back({side + ": MIT motors", e->motor_commands(), "CAN frames"});
    if (!e->hand_path().empty()) {
      out.push_back({side + ".hand: Inspire hand", e->hand_bytes(), "bytes"});
    }
  }
  if (h1_dds_) {
    out.push_back({"robot.h1_dds: H1 (rt/arm_sdk)", h1_dds_->arm_commands(), "commands"});
  }
  if (unitree_) {
    out.push_back({"robot.b1z1: B1 sport service", unitree_->b1_commands(), "commands"});
    out.push_back({"robot.b1z1: Z1 controller", unitree_->z1_commands(), "commands"});
  }
  return out;
}

void Rehearsal::stop() {
  // Their threads only: an in-process bus stays until this is destroyed, since a backend built
  // on it may still send its last damping frame when the pipeline is destroyed.
  for (auto& e : h1_) {
    if (e) e->stop();
  }
  if (unitree_) unitree_->stop();
  unitree_.reset();
  if (h1_dds_) h1_dds_->stop();
  h1_dds_.reset();
  for (auto& m : xarm_) {
    if (m) m->stop();
    m.reset();
  }
  for (auto& e : exo_) {
    if (e) e->stop();
    e.reset();
  }
}

}  // namespace ace::app
