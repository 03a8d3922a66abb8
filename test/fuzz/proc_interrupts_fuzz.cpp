// libFuzzer target: the /proc/interrupts reader behind the plan's quiet CPU. Any text gives a
// list of CPUs (or none) and a choice among them or -1, never a crash or a CPU it did not list.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "firmware_like/interrupt_load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto per_cpu = ace::rt::device_interrupts_per_cpu(
      std::string_view(reinterpret_cast<const char*>(data), size));
  const int chosen = ace::rt::quietest_cpu(per_cpu);
  if (chosen < -1) std::abort();
  if (chosen >= 0) {
    bool listed = false;
    for (const auto& c : per_cpu) listed = listed || c.cpu == chosen;
    if (!listed) std::abort();
  }
  return 0;
}
