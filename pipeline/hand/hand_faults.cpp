#include "pipeline/hand/hand_faults.hpp"

#include <cstring>

namespace ace::hand {
namespace {

constexpr HandFaultInfo kInfo[] = {
    {"hand_lost", "no hand is tracked; keypoints are held and palm detection runs every frame"},
    {"hand_wrong_side", "the hand seen is labelled as the other side; its keypoints are ignored"},
    {"hand_no_frame", "the camera frame could not be used or inference failed; keypoints held"},
};
static_assert(sizeof kInfo / sizeof kInfo[0] == static_cast<std::size_t>(HandFault::Count));

}  // namespace

const HandFaultInfo& hand_fault_info(HandFault f) noexcept {
  return kInfo[static_cast<std::size_t>(f) % static_cast<std::size_t>(HandFault::Count)];
}

std::size_t format_hand_faults(std::uint32_t bits, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  std::size_t n = 0;
  auto put = [&](const char* s) {
    for (; *s != '\0' && n + 1 < size; ++s) out[n++] = *s;
  };
  bool any = false;
  for (std::size_t i = 0; i < static_cast<std::size_t>(HandFault::Count); ++i) {
    if ((bits & (std::uint32_t{1} << i)) == 0) continue;
    if (any) put(",");
    put(kInfo[i].name);
    any = true;
  }
  if (!any) put("none");
  out[n] = '\0';
  return n;
}

}  // namespace ace::hand
