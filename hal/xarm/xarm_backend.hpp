#pragma once
// xArm7 robot backend over TCP: commands on the control port (502) as servo_j in servo mode,
// measured joints and controller state from the real-time report port (30003).
//
// configure: connects both ports (each within connect_timeout), reads the error codes and
//   waits for the first report.
// activate: MOTION_EN(8,1) -> SET_MODE(1) -> SET_STATE(0), each answered within setup_timeout;
//   refused while the controller holds an error (clear_errors() first, an operator decision).
// send: one servo_j per call, never waits for its answer; answers are collected by later calls
//   and checked for the error / not-ready / invalid bits. An answer later than reply_timeout is
//   an error (a half-received one is reported as a malformed reply).
// poll: drains the report stream; no report for report_timeout is an error.
// safe_stop: SET_STATE(4) without waiting.
// When nothing was sent for heartbeat_period, poll sends the SDK's keep-alive frame.
// Per-cycle calls are non-blocking and allocation-free.

#include <array>
#include <cstdint>
#include <string>

#include "firmware_like/clock.hpp"
#include "hal/robot/robot_backend.hpp"
#include "hal/xarm/control_frame.hpp"
#include "hal/xarm/frame_assembler.hpp"
#include "hal/xarm/registers.hpp"
#include "hal/xarm/report.hpp"

namespace ace::xarm {

struct XarmConfig {
  std::string host = "127.0.0.1";  // the control box's IPv4 address
  std::uint16_t control_port = kDefaultControlPort;
  std::uint16_t report_port = kDefaultReportPort;
  Nanos connect_timeout = 1 * kNanosPerSecond;
  Nanos setup_timeout = 2 * kNanosPerSecond;   // per set-up request (the SDK's default)
  Nanos reply_timeout = 250 * kNanosPerMilli;  // per-cycle answers; the arm stalls ~190 ms at times
  Nanos report_timeout = 200 * kNanosPerMilli;  // 20 missed reports at 100 Hz
  // Idle keep-alive on the control port, as the SDK sends (0: never).
  Nanos heartbeat_period = 1 * kNanosPerSecond;
};

class XarmBackend final : public robot::RobotBackend {
 public:
  explicit XarmBackend(XarmConfig config) : config_(std::move(config)) {}
  ~XarmBackend() override { finalize(); }

  // Inactive only: CLEAN_ERR and CLEAN_WAR. Clearing a fault is an operator's decision, so
  // activate() never does it by itself.
  Status clear_errors();

  // The controller's codes as last read (GET_ERROR at configure, on a warning, in clear_errors).
  std::uint8_t controller_error() const noexcept { return error_code_; }
  std::uint8_t controller_warning() const noexcept { return warning_code_; }
  std::uint64_t servo_commands_sent() const noexcept { return servo_sent_; }
  std::uint64_t replies_ignored() const noexcept { return replies_ignored_; }
  std::uint64_t reports_received() const noexcept { return reports_; }
  std::uint64_t heartbeats_sent() const noexcept { return heartbeats_; }
  const XarmConfig& config() const noexcept { return config_; }

 protected:
  Status on_configure() override;
  Status on_activate() override;
  Status on_deactivate() override;
  void on_cleanup() noexcept override;
  robot::RobotError on_send(const robot::RobotCommand& command) noexcept override;
  robot::RobotError on_poll(robot::RobotState& out) noexcept override;
  robot::RobotError on_safe_stop() noexcept override;

 private:
  struct Pending {
    std::uint16_t tid = 0;
    std::uint8_t reg = 0;
    bool answered = false;
    Nanos sent_at = 0;
  };
  static constexpr std::size_t kMaxPending = 128;  // 250 Hz for 0.5 s

  // Encodes a request into the outgoing buffer, records it as pending and tries to send.
  template <typename Encode>
  robot::RobotError queue(Register reg, Encode&& encode, std::uint16_t& tid) noexcept;
  robot::RobotError flush() noexcept;
  robot::RobotError heartbeat_if_idle(Nanos now) noexcept;
  // Reads and handles every available answer, then checks the oldest pending deadline.
  robot::RobotError service_control(Nanos now) noexcept;
  robot::RobotError handle_reply(const Reply& r) noexcept;
  robot::RobotError drain_reports(Nanos now) noexcept;
  // Set-up: sends one request and waits for its answer (other answers are handled meanwhile).
  Status transact(Register reg, std::span<const std::uint8_t> params, std::uint8_t& status,
                  std::array<std::uint8_t, 64>& data, std::size_t& data_size);
  Status read_codes();
  Status fail(robot::RobotError e, std::string message);

  XarmConfig config_;
  int control_fd_ = -1;
  int report_fd_ = -1;
  std::uint16_t tid_ = 0;
  FrameAssembler replies_{Framing::ControlReply};
  FrameAssembler reports_in_{Framing::Report};
  std::array<std::uint8_t, 1024> out_{};
  std::size_t out_size_ = 0;
  Nanos last_sent_at_ = 0;
  std::array<Pending, kMaxPending> pending_{};
  std::size_t pending_head_ = 0;
  std::size_t pending_count_ = 0;
  // Where transact() watches for its own answer.
  std::uint16_t awaited_tid_ = 0;
  bool awaited_done_ = false;
  std::uint8_t awaited_status_ = 0;
  std::array<std::uint8_t, 64> awaited_data_{};
  std::size_t awaited_size_ = 0;

  Report latest_{};
  bool have_report_ = false;
  Nanos last_report_at_ = 0;
  std::uint64_t sequence_ = 0;
  std::uint8_t error_code_ = 0;
  std::uint8_t warning_code_ = 0;
  bool warning_flag_ = false;
  std::uint64_t servo_sent_ = 0;
  std::uint64_t replies_ignored_ = 0;
  std::uint64_t reports_ = 0;
  std::uint64_t heartbeats_ = 0;
};

}  // namespace ace::xarm
