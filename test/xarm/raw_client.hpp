#pragma once
// A bare port-502 client for tests: sends one frame, waits for one reply. Loopback only.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "hal/xarm/control_frame.hpp"
#include "hal/xarm/frame_assembler.hpp"
#include "hal/xarm/tcp.hpp"

namespace ace::xarm::test {

class RawClient {
 public:
  ~RawClient() { tcp::close_fd(fd_); }
  bool open(std::uint16_t port) {
    robot::RobotError e;
    std::string message;
    fd_ = tcp::connect_to("127.0.0.1", port, kNanosPerSecond, e, message);
    return fd_ >= 0;
  }
  // Returns the reply's state byte, or -1 when no reply came within a second.
  template <typename Encode>
  int call(Encode&& encode) {
    tid_ = next_transaction_id(tid_);
    std::array<std::uint8_t, kMaxControlFrame> frame{};
    const std::size_t n = encode(tid_, std::span(frame));
    std::size_t sent = 0;
    if (tcp::send_some(fd_, std::span(frame).first(n), sent) != tcp::Io::Ok) return -1;
    const Nanos deadline = monotonic_now() + kNanosPerSecond;
    while (monotonic_now() < deadline) {
      std::span<const std::uint8_t> f;
      if (assembler_.next(f) == AssembleEvent::Frame) {
        if (decode_reply(f, reply_) != FrameError::None) return -1;
        data_.fill(0);
        std::copy_n(reply_.data.begin(), std::min(reply_.data.size(), data_.size()), data_.begin());
        return reply_.tid == tid_ ? reply_.state : -1;
      }
      tcp::wait_readable(fd_, 10 * kNanosPerMilli);
      std::array<std::uint8_t, 256> chunk{};
      std::size_t got = 0;
      if (tcp::receive(fd_, chunk, got) == tcp::Io::Ok)
        assembler_.feed(std::span(chunk).first(got));
    }
    return -1;
  }
  const std::array<std::uint8_t, 64>& data() const { return data_; }

 private:
  int fd_ = -1;
  std::uint16_t tid_ = 0;
  FrameAssembler assembler_{Framing::ControlReply};
  Reply reply_;
  std::array<std::uint8_t, 64> data_{};
};

}  // namespace ace::xarm::test
