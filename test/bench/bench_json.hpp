#pragma once
// Shared output of the benchmarks: one JSON line per metric,
//   {"bench":…,"metric":…,"value":…,"unit":…[,"baseline":…,"ratio":…]}
// appended to the file named by $ACE_BENCH_RESULTS (default build/bench/results.jsonl, its
// folder created on demand) and printed to stdout.
//
// Header-only: the build treats every test/bench/bench_*.cpp as a benchmark main.

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace ace::bench {

namespace detail {

inline std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// JSON has no NaN or infinity.
inline std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

inline void write_line(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  const char* env = std::getenv("ACE_BENCH_RESULTS");
  const std::filesystem::path path =
      (env != nullptr && *env != '\0') ? std::filesystem::path(env) : "build/bench/results.jsonl";
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (f == nullptr) {
    std::fprintf(stderr, "bench: cannot append to %s\n", path.c_str());
    return;
  }
  std::fprintf(f, "%s\n", line.c_str());
  std::fclose(f);
}

inline std::string head(const std::string& bench, const std::string& metric, double value,
                        const std::string& unit) {
  return "{\"bench\":" + quoted(bench) + ",\"metric\":" + quoted(metric) +
         ",\"value\":" + number(value) + ",\"unit\":" + quoted(unit);
}

}  // namespace detail

inline void emit(const std::string& bench, const std::string& metric, double value,
                 const std::string& unit) {
  detail::write_line(detail::head(bench, metric, value, unit) + "}");
}

inline void emit(const std::string& bench, const std::string& metric, double value,
                 const std::string& unit, double baseline, double ratio) {
  detail::write_line(detail::head(bench, metric, value, unit) + ",\"baseline\":" +
                     detail::number(baseline) + ",\"ratio\":" + detail::number(ratio) + "}");
}

inline double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

// The value at fraction p (0..1) of the sorted values, lower index (NaN when there are none).
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * static_cast<double>(values.size() - 1))];
}

// The calling thread's CPU time [ns].
inline long long thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

}  // namespace ace::bench
