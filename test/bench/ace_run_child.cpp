#include "test/bench/ace_run_child.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ace::bench {
namespace {

// "summary control_period_error <count> <min> <mean> <p50> <p90> <p99> <p99.9> <max>" [ns].
bool period_error(const std::string& telemetry, RunFigures& f) {
  std::istringstream in(telemetry);
  std::string line;
  while (std::getline(in, line)) {
    char name[64];
    double count, mn, mean, p50, p90, p99, p999, mx;
    if (std::sscanf(line.c_str(), "summary %63s %lf %lf %lf %lf %lf %lf %lf %lf", name, &count, &mn,
                    &mean, &p50, &p90, &p99, &p999, &mx) == 9 &&
        std::string(name) == "control_period_error") {
      f.p99_us = p99 * 1e-3;
      f.p999_us = p999 * 1e-3;
      f.max_us = mx * 1e-3;
      return true;
    }
  }
  return false;
}

// "loop 'control' at 1000.0 Hz: 1524 cycles, 169 overruns, ..."
bool loop_counts(const std::string& out, RunFigures& f) {
  const std::size_t at = out.find("loop 'control' at ");
  if (at == std::string::npos) return false;
  double hz = 0;
  return std::sscanf(out.c_str() + at, "loop 'control' at %lf Hz: %lf cycles, %lf overruns", &hz,
                     &f.cycles, &f.overruns) == 3;
}

}  // namespace

std::string own_ace() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "build/bin/ace";
  std::filesystem::path p(std::string(self, static_cast<std::size_t>(n)));
  return (p.parent_path().parent_path() / "bin" / "ace").string();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunFigures run_ace(const std::string& ace, const std::vector<std::string>& words,
                   const std::string& work, const std::string& tag, double seconds) {
  RunFigures f;
  f.seconds = seconds;
  const std::string telemetry = work + "/" + tag + "-latency.txt";
  const std::string log = work + "/" + tag + ".log";
  std::string command = ace + " run --quiet --no-keys --no-gesture --duration " +
                        std::to_string(seconds) + " --telemetry " + telemetry;
  for (const std::string& w : words) command += " '" + w + "'";
  command += " >" + log + " 2>&1";
  const int rc = std::system(command.c_str());
  f.output = read_all(log);
  if (rc != 0) {
    std::fprintf(stderr, "%s run failed (exit %d):\n%s\n", tag.c_str(), rc, f.output.c_str());
    return f;
  }
  f.telemetry = read_all(telemetry);
  f.ok = period_error(f.telemetry, f) && loop_counts(f.output, f);
  if (!f.ok) std::fprintf(stderr, "%s: no figures in\n%s\n", tag.c_str(), f.output.c_str());
  return f;
}

double number_in_line(const std::string& text, const std::string& line_start,
                      const std::string& key) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(line_start, 0) != 0) continue;
    const std::size_t at = line.find(key, line_start.size());
    if (at == std::string::npos) return -1;
    return std::strtod(line.c_str() + at + key.size(), nullptr);
  }
  return -1;
}

std::vector<pid_t> start_hogs(int n) {
  std::vector<pid_t> pids;
  for (int i = 0; i < n; ++i) {
    const pid_t pid = fork();
    if (pid == 0) {
      volatile unsigned long x = 0;
      for (;;) x = x + 1;  // killed by the parent
    }
    if (pid > 0) pids.push_back(pid);
  }
  return pids;
}

void stop_hogs(const std::vector<pid_t>& pids) {
  for (pid_t p : pids) kill(p, SIGKILL);
  for (pid_t p : pids) waitpid(p, nullptr, 0);
}

}  // namespace ace::bench
