// libFuzzer target: every Unitree message decoder on arbitrary datagrams (any length), and
// re-encoding whatever decoded, which must give a message of the fixed length again.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/unitree/b1_high.hpp"
#include "hal/unitree/z1_messages.hpp"

using namespace ace::unitree;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  b1::HighCmd cmd;
  if (b1::decode_high_cmd(in, cmd) != b1::DecodeResult::WrongLength) {
    std::array<std::uint8_t, b1::kHighCmdLength> out;
    b1::encode_high_cmd(cmd, out);  // clamps whatever came in
  }
  b1::HighState state;
  (void)b1::decode_high_state(in, state);
  z1::SendCmd send;
  if (z1::decode_send_cmd(in, send)) {
    std::array<std::uint8_t, z1::kSendCmdLength> out;
    z1::encode_send_cmd(send, out);
  }
  z1::RecvState recv;
  (void)z1::decode_recv_state(in, recv);
  (void)z1::to_string(recv.state);
  return 0;
}
