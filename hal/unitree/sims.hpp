#pragma once
// Simulated far ends of the Unitree links, for tests and `ace emu b1` / `ace emu z1`: each owns
// a UDP socket where the robot (or Z1 controller) would listen, answers every command with a
// state datagram to its sender, and moves a simple model of the robot.
//
// B1: sport modes; in Walk the body moves with the commanded forward/side/yaw velocity
// (first-order lag, time constant 0.2 s); Damping and stand-down stop it.
// Z1: the controller's finite-state machine (PASSIVE, JOINTCTRL, LOWCMD; other requested states
// are refused and reported as the current one), joints tracking their targets at a bounded
// speed in JOINTCTRL and by the PD law in LOWCMD; nothing moves in PASSIVE.
//
// Fault injection (public fields, set between steps): `silent` stops answering; `truncate`
// answers with datagrams one byte short; the B1's `corrupt_crc` flips a CRC byte; the Z1's
// `refuse_joint_ctrl` keeps it out of JOINTCTRL, `motor_error` reports that error byte on the
// first motor of `motor_error_joint`, and fall_passive() drops it to PASSIVE as the controller
// does on its own faults.

#include <array>
#include <cstdint>

#include "firmware_like/status.hpp"
#include "hal/net/udp_socket.hpp"
#include "hal/unitree/b1_high.hpp"
#include "hal/unitree/z1_messages.hpp"

namespace ace::unitree {

struct SimCounters {
  std::uint64_t commands = 0;
  std::uint64_t malformed = 0;
  std::uint64_t crc_mismatches = 0;  // logged and counted, still obeyed (see b1_high.hpp)
  std::uint64_t refused_transitions = 0;
};

class B1Sim {
 public:
  Status open(const net::Endpoint& listen);
  // Handles every waiting command, then advances the model by dt seconds.
  void step(double dt) noexcept;
  const b1::HighState& state() const noexcept { return state_; }
  const b1::HighCmd& last_command() const noexcept { return cmd_; }
  const SimCounters& counters() const noexcept { return counters_; }
  const net::UdpSocket& socket() const noexcept { return socket_; }
  bool silent = false;  // fault injection: stop answering
  bool truncate = false;
  bool corrupt_crc = false;

 private:
  net::UdpSocket socket_;
  b1::HighCmd cmd_;
  b1::HighState state_;
  SimCounters counters_;
};

class Z1Sim {
 public:
  static constexpr double kJointSpeed = 1.5;  // rad/s in JOINTCTRL
  Status open(const net::Endpoint& listen);
  void step(double dt) noexcept;
  const z1::RecvState& state() const noexcept { return state_; }
  const SimCounters& counters() const noexcept { return counters_; }
  const net::UdpSocket& socket() const noexcept { return socket_; }
  const z1::SendCmd& last_command() const noexcept { return cmd_; }
  // Places the joints (at rest) where a test wants the arm to start.
  void place(const std::array<float, z1::kJoints>& positions) noexcept;
  void fall_passive() noexcept { state_.state = z1::FsmState::Passive; }
  bool silent = false;
  bool truncate = false;
  bool refuse_joint_ctrl = false;
  std::uint8_t motor_error = 0;
  std::size_t motor_error_joint = 0;

 private:
  net::UdpSocket socket_;
  z1::SendCmd cmd_;
  z1::RecvState state_;
  SimCounters counters_;
};

}  // namespace ace::unitree
