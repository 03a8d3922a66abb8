// libFuzzer target: the report path of the xArm client (frame assembler + report decoder) on
// arbitrary bytes in arbitrary chunk sizes. A crash, an out-of-bounds read or a frame that
// breaks the framing rules is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "hal/xarm/frame_assembler.hpp"
#include "hal/xarm/report.hpp"
#include "hal/xarm/wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ace::xarm;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 128;  // the first byte picks the read size
  std::span<const std::uint8_t> rest(data + 1, size - 1);
  static FrameAssembler assembler(Framing::Report);
  assembler.reset();
  while (!rest.empty()) {
    rest = rest.subspan(assembler.feed(rest.first(std::min(chunk, rest.size()))));
    std::span<const std::uint8_t> frame;
    for (AssembleEvent e; (e = assembler.next(frame)) != AssembleEvent::NeedMore;) {
      if (e != AssembleEvent::Frame) continue;
      if (frame.size() < kMinReportFrame || frame.size() > kMaxReportFrame) std::abort();
      if (read_u32_be(frame.data()) != frame.size()) std::abort();
      for (ReportKind kind : {ReportKind::RealTime, ReportKind::Normal}) {
        Report r;
        if (decode_report(frame, kind, r) == ReportError::None) {
          if (r.state > 15 || r.mode > 15) std::abort();
          volatile double sink = r.joints[6] + r.torques[6] + r.tcp_pose[5];
          (void)sink;
        }
      }
    }
  }
  // The decoder alone on the raw bytes too (it must never trust the prefix).
  Report r;
  (void)decode_report(std::span(data, size), ReportKind::Normal, r);
  return 0;
}
