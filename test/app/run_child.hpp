#pragma once
// `ace run` as an operator starts it: in a child process, optionally on a pseudo-terminal (the
// child's stdin and stdout), so that tests can type keys, send signals and read the output.
// The child runs the pipeline's threads: call it with CppUTest's leak-counting new/delete
// turned off (MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads in the group's setup).
// The child executes the build's own `ace` binary (`<variant>/bin/ace`, beside the suite's
// `<variant>/test/`; `make test` builds it first), so it starts as a clean process: a fork that
// went on running in the test process would inherit whatever threads earlier tests left (thread
// pools of OpenCV, gRPC), which TSan refuses and which no real run has. Without the binary, and
// under qemu-user (whose exec would lose the emulator's sysroot), the command runs in the fork.

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/commands.hpp"
#include "firmware_like/clock.hpp"
#include "test/common/own_ace.hpp"

namespace ace::app_test {

class RunChild {
 public:
  // words: the arguments after "ace run" (or after "ace <command>": run or rehearse).
  // False when the child could not be created.
  bool start(std::vector<std::string> words, bool pty, const std::string& command = "run") {
    const std::string binary = own_ace_binary();
    std::fflush(stdout);
    std::fflush(stderr);
    if (pty) {
      pid_ = forkpty(&fd_, nullptr, nullptr, nullptr);
    } else {
      int p[2];
      if (pipe(p) != 0) return false;
      pid_ = fork();
      if (pid_ == 0) {
        dup2(p[1], STDOUT_FILENO);
        dup2(p[1], STDERR_FILENO);
        int null = open("/dev/null", O_RDONLY);
        dup2(null, STDIN_FILENO);
      }
      close(p[1]);
      fd_ = p[0];
      if (pid_ == 0) close(p[0]);
    }
    if (pid_ < 0) return false;
    if (pid_ == 0) {
      std::vector<std::string> all{"ace", command};
      all.insert(all.end(), words.begin(), words.end());
      std::vector<char*> argv;
      for (auto& w : all) argv.push_back(w.data());
      argv.push_back(nullptr);
      if (!binary.empty()) {
        // As before the exec, the child's leaks are not judged: the command ends with the
        // process, and the renderer's JIT keeps allocations no suppression can name.
        setenv("ASAN_OPTIONS", "detect_leaks=0", 0);
        execv(binary.c_str(), argv.data());  // returns only on failure
      }
      const int rc = command == "rehearse"
                         ? ace::cmd::rehearse(static_cast<int>(all.size()), argv.data(), 2)
                         : ace::cmd::run(static_cast<int>(all.size()), argv.data(), 2);
      std::fflush(stdout);
      std::fflush(stderr);
      _exit(rc);
    }
    fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
    return true;
  }

  // The `ace` binary of the variant this suite belongs to, or "" (see the note at the top).
  static std::string own_ace_binary() { return ace::test_support::own_ace_binary(); }

  ~RunChild() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }

  // Reads output until `text` appears or `seconds` pass.
  bool wait_for(const std::string& text, double seconds) {
    const Nanos end = monotonic_now() + static_cast<Nanos>(seconds * 1e9);
    while (output_.find(text) == std::string::npos) {
      if (monotonic_now() > end) return false;
      pump(20);
    }
    return true;
  }
  void type(char c) { (void)!::write(fd_, &c, 1); }
  void signal(int sig) { kill(pid_, sig); }

  // Waits for the exit (reading output meanwhile); the exit code, or 128 + signal, or -1.
  int wait_exit(double seconds) {
    const Nanos end = monotonic_now() + static_cast<Nanos>(seconds * 1e9);
    while (monotonic_now() < end) {
      pump(20);
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        for (int i = 0; i < 5; ++i) pump(10);
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
        return -1;
      }
    }
    return -1;
  }

  // The terminal's settings as the child left them (pty only).
  bool terminal(termios& t) const { return tcgetattr(fd_, &t) == 0; }
  const std::string& output() const { return output_; }

 private:
  void pump(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return;
    char buf[4096];
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      output_.append(buf, static_cast<std::size_t>(n));
    }
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  std::string output_;
};

inline void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

}  // namespace ace::app_test
