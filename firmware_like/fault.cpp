#include "firmware_like/fault.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace ace {

namespace {
constexpr FaultInfo kInfo[] = {
#define ACE_FAULT_INFO(id, name, message) {name, message},
    ACE_FAULTS(ACE_FAULT_INFO)
#undef ACE_FAULT_INFO
};
static_assert(sizeof(kInfo) / sizeof(kInfo[0]) == static_cast<std::size_t>(Fault::Count));

// Appends text, keeping the buffer NUL-terminated; returns the new length.
std::size_t append(char* out, std::size_t size, std::size_t len, const char* text) noexcept {
  if (size == 0) return 0;
  const std::size_t room = size - 1 - len;
  const std::size_t n = std::min(room, std::strlen(text));
  std::memcpy(out + len, text, n);
  out[len + n] = '\0';
  return len + n;
}
}  // namespace

const FaultInfo& fault_info(Fault f) noexcept {
  return kInfo[static_cast<std::size_t>(f)];
}

std::size_t format_fault_names(std::uint64_t bits, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  out[0] = '\0';
  if (bits == 0) return append(out, size, 0, "none");
  std::size_t len = 0;
  bool first = true;
  for (std::size_t i = 0; i < static_cast<std::size_t>(Fault::Count); ++i) {
    if ((bits & (std::uint64_t{1} << i)) == 0) continue;
    if (!first) len = append(out, size, len, ",");
    len = append(out, size, len, kInfo[i].name);
    first = false;
  }
  return len;
}

std::size_t format_fault_messages(std::uint64_t bits, char* out, std::size_t size) noexcept {
  if (size == 0) return 0;
  out[0] = '\0';
  std::size_t len = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(Fault::Count); ++i) {
    if ((bits & (std::uint64_t{1} << i)) == 0) continue;
    len = append(out, size, len, kInfo[i].name);
    len = append(out, size, len, ": ");
    len = append(out, size, len, kInfo[i].message);
    len = append(out, size, len, "\n");
  }
  return len;
}

bool fault_from_name(const char* name, Fault& out) noexcept {
  for (std::size_t i = 0; i < static_cast<std::size_t>(Fault::Count); ++i) {
    if (std::strcmp(kInfo[i].name, name) == 0) {
      out = static_cast<Fault>(i);
      return true;
    }
  }
  return false;
}

}  // namespace ace
