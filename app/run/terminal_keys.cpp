#include "app/run/terminal_keys.hpp"

#include "firmware_like/thread_plan.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace ace::app {

namespace {

// One terminal in raw mode per process; the signal handlers read these.
volatile std::sig_atomic_t g_raw = 0;   // the terminal is in raw mode now
volatile std::sig_atomic_t g_want = 0;  // keys are on: raw mode again after a job-control stop
int g_fd = -1;
termios g_saved{};
termios g_raw_settings{};

constexpr int kFatalSignals[] = {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGQUIT, SIGHUP};

void restore_terminal() noexcept {
  if (g_raw != 0) {
    tcsetattr(g_fd, TCSANOW, &g_saved);  // async-signal-safe
    g_raw = 0;
  }
}

extern "C" void on_fatal_signal(int sig) {
  restore_terminal();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void restore_at_exit() {
  restore_terminal();
}

extern "C" void on_continue(int);

// Ctrl-Z: the shell gets its terminal back as it was; SIGCONT puts raw mode back.
extern "C" void on_terminal_stop(int) {
  restore_terminal();
  std::signal(SIGTSTP, SIG_DFL);
  std::raise(SIGTSTP);  // delivered when this handler returns: the process stops
}

extern "C" void on_continue(int) {
  struct sigaction sa {};
  sa.sa_handler = on_terminal_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTSTP, &sa, nullptr);
  if (g_want != 0 && g_raw == 0 && tcgetpgrp(g_fd) == getpgrp()) {
    if (tcsetattr(g_fd, TCSANOW, &g_raw_settings) == 0) g_raw = 1;
  }
}

}  // namespace

bool TerminalKeys::start(int fd, std::string& notice) {
  if (thread_.joinable()) return true;
  if (isatty(fd) == 0) {
    notice = "keys disabled: stdin is not a terminal";
    return false;
  }
  // A background job changing the terminal would be stopped (SIGTTOU).
  if (tcgetpgrp(fd) != getpgrp()) {
    notice = "keys disabled: not the terminal's foreground job";
    return false;
  }
  termios saved{};
  if (tcgetattr(fd, &saved) != 0) {
    notice = "keys disabled: cannot read the terminal's settings";
    return false;
  }
  g_fd = fd;
  g_saved = saved;
  static bool hooks_installed = false;
  if (!hooks_installed) {
    std::atexit(restore_at_exit);
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    for (int sig : kFatalSignals) sigaction(sig, &sa, nullptr);
    sa.sa_handler = on_terminal_stop;
    sigaction(SIGTSTP, &sa, nullptr);
    sa.sa_handler = on_continue;
    sigaction(SIGCONT, &sa, nullptr);
    hooks_installed = true;
  }
  termios raw = saved;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  g_raw_settings = raw;
  if (tcsetattr(fd, TCSANOW, &raw) != 0) {
    notice = "keys disabled: cannot set the terminal to raw mode";
    return false;
  }
  g_raw = 1;
  g_want = 1;
  fd_ = fd;
  quit_.store(false);
  thread_ = std::thread([this] {
    (void)rt::apply_thread_class(rt::ThreadClass::kService, "keys");
    run();
  });
  return true;
}

void TerminalKeys::run() noexcept {
  while (!quit_.load(std::memory_order_relaxed)) {
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, 50);
    if (n <= 0) continue;
    if ((p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 && (p.revents & POLLIN) == 0) break;
    char buffer[32];
    const ssize_t got = ::read(fd_, buffer, sizeof buffer);
    if (got <= 0) {
      if (got == 0) break;  // the terminal went away
      continue;
    }
    for (ssize_t i = 0; i < got; ++i) ring_.try_push(buffer[i]);
  }
}

void TerminalKeys::stop() noexcept {
  if (thread_.joinable()) {
    quit_.store(true);
    thread_.join();
  }
  g_want = 0;
  restore_terminal();
}

int TerminalKeys::next() noexcept {
  char c = 0;
  return ring_.try_pop(c) ? static_cast<unsigned char>(c) : -1;
}

}  // namespace ace::app
