#pragma once
// Benches that measure `ace run` as a user starts it: this build's binary in a child process,
// its summary and latency telemetry read back, and busy processes competing for the cores.

#include <sys/types.h>

#include <string>
#include <vector>

namespace ace::bench {

struct RunFigures {
  bool ok = false;
  double p99_us = 0, p999_us = 0, max_us = 0;  // the control loop's period error
  double cycles = 0, overruns = 0, seconds = 0;
  std::string output;     // what the run printed (its summary)
  std::string telemetry;  // its latency telemetry file
};

// build/<variant>/bin/ace next to this bench (build/<variant>/bench/<name>).
std::string own_ace();
std::string read_all(const std::string& path);

// `ace run --quiet --no-keys --no-gesture --duration <seconds> --telemetry <work>/<tag>-latency.txt
// <words>`; ok when it exited 0 and its figures were found (else the output goes to stderr).
RunFigures run_ace(const std::string& ace, const std::vector<std::string>& words,
                   const std::string& work, const std::string& tag, double seconds);

// The number after `key` in the first line of `text` that contains `line_start`, or -1:
// number_in_line(out, "  hand_left video:", "") reads "  hand_left video: 248 frames ...".
double number_in_line(const std::string& text, const std::string& line_start,
                      const std::string& key);

// One busy process per core at normal priority, until stop_hogs.
std::vector<pid_t> start_hogs(int n);
void stop_hogs(const std::vector<pid_t>& pids);

}  // namespace ace::bench
