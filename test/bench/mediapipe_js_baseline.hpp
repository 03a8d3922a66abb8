#pragma once
// The peer of bench `hand_pipeline`: the real MediaPipe Hands JS solution, timed by
// `scripts/mediapipe-oracle --timing` in headless Chromium on the first frames of a video.
// It runs in a child process after our own runs, never beside them: both want the same cores.
//
// Header-only so that only the benchmark that runs the peer links it.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace ace::bench {

inline constexpr const char* kChromium = "/usr/bin/chromium";
inline constexpr const char* kOracleScript = "scripts/mediapipe-oracle";

struct JsBaseline {
  bool ok = false;
  std::string why_not;           // when !ok: why there is no baseline, for the reader
  std::vector<double> frame_ms;  // per-frame send() time, frame order
};

namespace detail {

// Runs argv[0] with the given arguments, stdout/stderr inherited; the exit status, or -1.
inline int run_child(const std::vector<std::string>& args, std::string& error) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ); e != 0) {
    error = "cannot start " + args[0] + ": " + std::strerror(e);
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      error = std::string("waitpid: ") + std::strerror(errno);
      return -1;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  error = args[0] + " was killed by signal " + std::to_string(WTERMSIG(status));
  return -1;
}

// One time in ms per line, exactly `frames` lines, each finite and positive.
inline bool read_times(const std::filesystem::path& path, int frames, std::vector<double>& out,
                       std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "the oracle wrote no timing file";
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    char* end = nullptr;
    const double ms = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || *end != '\0' || !std::isfinite(ms) || ms <= 0) {
      error = "timing file line " + std::to_string(number) + " is not a time in ms: '" + line + "'";
      return false;
    }
    out.push_back(ms);
  }
  if (static_cast<int>(out.size()) != frames) {
    error = "timing file has " + std::to_string(out.size()) + " times, expected " +
            std::to_string(frames);
    return false;
  }
  return true;
}

}  // namespace detail

// Empty when the peer can run here, else why not (for the reader).
inline std::string why_no_mediapipe_js() {
  if (access(kChromium, X_OK) != 0) {
    return std::string(kChromium) +
           " is not installed (scripts/setup --oracle installs it; the peer runs the MediaPipe JS "
           "solution in Chromium)";
  }
  if (access(kOracleScript, X_OK) != 0) {
    return std::string(kOracleScript) +
           " not found: run the benchmark from the top of the checkout";
  }
  return "";
}

// Times the JS solution (model_complexity 1, ACE's detector settings) on the first `frames`
// frames of `video`. Needs the checkout as the working directory (the script's path).
inline JsBaseline run_mediapipe_js(const std::string& video, int frames) {
  JsBaseline result;
  result.why_not = why_no_mediapipe_js();
  if (!result.why_not.empty()) return result;
  std::string tmpl = (std::filesystem::temp_directory_path() / "ace_mediapipe_js_XXXXXX").string();
  const int fd = mkstemp(tmpl.data());
  if (fd < 0) {
    result.why_not = std::string("cannot create a temporary file: ") + std::strerror(errno);
    return result;
  }
  close(fd);
  const std::filesystem::path times = tmpl;
  std::string error;
  const int status = detail::run_child(
      {kOracleScript, "--timing", times.string(), "--frames", std::to_string(frames), video, "1"},
      error);
  if (status != 0) {
    result.why_not = status > 0 ? std::string(kOracleScript) + " failed with exit status " +
                                      std::to_string(status) + " (its messages are above)"
                                : error;
  } else if (!detail::read_times(times, frames, result.frame_ms, error)) {
    result.why_not = error;
  } else {
    result.ok = true;
  }
  std::error_code ec;
  std::filesystem::remove(times, ec);
  return result;
}

}  // namespace ace::bench
