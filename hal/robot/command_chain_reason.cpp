#include "hal/robot/command_chain_reason.hpp"

#include <algorithm>
#include <cstring>

namespace ace::robot {

namespace {
struct ReasonInfo {
  const char* name;
  const char* message;
};
constexpr ReasonInfo kReasonInfos[] = {
#define ACE_CHAIN_REASON_INFO(id, name, message) {name, message},
    ACE_CHAIN_REASONS(ACE_CHAIN_REASON_INFO)
#undef ACE_CHAIN_REASON_INFO
};
constexpr std::size_t kCount = static_cast<std::size_t>(ChainReason::Count);
static_assert(sizeof(kReasonInfos) / sizeof(kReasonInfos[0]) == kCount);
static_assert(kCount <= 32, "reasons travel in a 32-bit word");

const ReasonInfo& info(ChainReason r) noexcept {
  static constexpr ReasonInfo kUnknown{"unknown", "unknown reason"};
  const auto i = static_cast<std::size_t>(r);
  return i < kCount ? kReasonInfos[i] : kUnknown;
}

std::size_t append(char* out, std::size_t size, std::size_t len, const char* text) noexcept {
  const std::size_t n = std::min(size - 1 - len, std::strlen(text));
  std::memcpy(out + len, text, n);
  out[len + n] = '\0';
  return len + n;
}
}  // namespace

const char* chain_reason_name(ChainReason r) noexcept {
  return info(r).name;
}
const char* chain_reason_message(ChainReason r) noexcept {
  return info(r).message;
}

std::size_t format_chain_reasons(ChainReasons bits, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  out[0] = '\0';
  if (bits == 0) return append(out, size, 0, "none");
  std::size_t len = 0;
  bool first = true;
  for (std::size_t i = 0; i < kCount; ++i) {
    if ((bits & (ChainReasons{1} << i)) == 0) continue;
    if (!first) len = append(out, size, len, ",");
    len = append(out, size, len, kReasonInfos[i].name);
    first = false;
  }
  return len;
}

}  // namespace ace::robot
