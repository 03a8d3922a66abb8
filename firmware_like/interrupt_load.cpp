#include "firmware_like/interrupt_load.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

namespace ace::rt {

namespace {

std::string_view next_token(std::string_view& line) {
  std::size_t b = 0;
  while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
  std::size_t e = b;
  while (e < line.size() && !std::isspace(static_cast<unsigned char>(line[e]))) ++e;
  const std::string_view token = line.substr(b, e - b);
  line.remove_prefix(e);
  return token;
}

bool parse_number(std::string_view token, std::uint64_t& out) {
  const char* end = token.data() + token.size();
  const auto [p, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && p == end && !token.empty();
}

}  // namespace

std::vector<CpuInterrupts> device_interrupts_per_cpu(std::string_view text) {
  std::vector<CpuInterrupts> per_cpu;  // one per count column
  bool header = true;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
    if (header) {
      for (std::string_view t = next_token(line); !t.empty(); t = next_token(line)) {
        std::uint64_t cpu = 0;
        if (t.substr(0, 3) != "CPU" || !parse_number(t.substr(3), cpu) || cpu > 4095) return {};
        per_cpu.push_back({static_cast<int>(cpu), 0});
      }
      if (per_cpu.empty()) return {};
      header = false;
      continue;
    }
    const std::string_view label = next_token(line);
    std::uint64_t irq = 0;
    if (label.size() < 2 || label.back() != ':' ||
        !parse_number(label.substr(0, label.size() - 1), irq))
      continue;
    for (CpuInterrupts& column : per_cpu) {
      std::uint64_t count = 0;
      if (!parse_number(next_token(line), count)) break;
      column.count += count;
    }
  }
  return per_cpu;
}

int quietest_cpu(const std::vector<CpuInterrupts>& per_cpu) {
  if (per_cpu.size() < 2) return -1;
  const auto by_count = [](const CpuInterrupts& a, const CpuInterrupts& b) {
    return a.count < b.count;
  };
  const auto [low, high] = std::minmax_element(per_cpu.begin(), per_cpu.end(), by_count);
  // Compared as doubles: counts since boot can be large enough to overflow times four.
  if (high->count == 0 ||
      static_cast<double>(low->count) > 0.75 * static_cast<double>(high->count)) {
    return -1;
  }
  return low->cpu;
}

std::string read_proc_interrupts() {
  std::ifstream in("/proc/interrupts");
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ace::rt
