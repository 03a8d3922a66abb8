// libFuzzer target: every Inspire serial decoder on arbitrary bytes, from both ends of the line:
// the host's reply parsers (protocol A, Modbus RTU responses) and the simulated hand's request
// handling (which parses, writes its register file and answers).

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/inspire/hand_sim.hpp"

using namespace ace::inspire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);

  proto_a::Parser replies(true);
  std::span<const std::uint8_t> rest = in;
  while (!rest.empty()) {
    std::size_t used = 0;
    proto_a::Frame f;
    (void)replies.feed(rest, used, f);
    if (used == 0) break;
    rest = rest.subspan(used);
  }
  modbus::Pdu p;
  (void)modbus::decode_response(in, p);
  (void)modbus::decode_request(in, p);

  for (Framing framing : {Framing::ProtocolA, Framing::ModbusRtu}) {
    HandSimConfig cfg;
    cfg.framing = framing;
    HandSim hand(cfg);
    hand.receive(in);
    hand.step(0.01);
    std::uint8_t out[256];
    while (hand.take_output(out) > 0) {
    }
  }
  return 0;
}
