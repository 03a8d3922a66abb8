#pragma once
// Runs `ace hand ARGS…` through the command's own entry point in a forked child, with some
// environment variables set or removed there only: the command installs signal handlers and
// may start Qt (--show), neither of which should outlive it in the test process. A fork also
// costs far less than a fresh `ace` loading OpenCV's libraries (over 9p in the test VM).

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "firmware_like/commands.hpp"

namespace ace::hand::test {

struct HandRun {
  int exit_code = -1;  // the command's return value, or -1 when the child died
  std::string output;  // stdout and stderr together
  bool has(const std::string& part) const { return output.find(part) != std::string::npos; }
};

// env: name → value; an empty value removes the variable in the child.
inline HandRun run_hand(std::vector<std::string> args,
                        const std::vector<std::pair<std::string, std::string>>& env = {}) {
  args.insert(args.begin(), {"ace", "hand"});
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp != nullptr ? tmp : "/tmp") + "/ace_hand_out." +
                           std::to_string(::getpid()) + ".txt";
  std::fflush(stdout);
  std::fflush(stderr);
  HandRun run;
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& [name, value] : env) {
      if (value.empty()) {
        ::unsetenv(name.c_str());
      } else {
        ::setenv(name.c_str(), value.c_str(), 1);
      }
    }
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ace::cmd::hand(static_cast<int>(args.size()), argv.data(), 2);
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(rc);
  }
  if (pid < 0) return run;
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  std::ifstream in(path);
  run.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return run;
}

}  // namespace ace::hand::test
