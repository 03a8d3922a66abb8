#include "firmware_like/proc_status.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ace::rt {

bool read_proc_self_status(const char* field, unsigned long long& value, int base) noexcept {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return false;
  const std::size_t n = std::strlen(field);
  char line[256];
  bool found = false;
  while (!found && std::fgets(line, sizeof line, f) != nullptr) {
    if (std::strncmp(line, field, n) != 0 || line[n] != ':') continue;
    char* end = nullptr;
    value = std::strtoull(line + n + 1, &end, base);
    found = end != line + n + 1;
  }
  std::fclose(f);
  return found;
}

}  // namespace ace::rt
