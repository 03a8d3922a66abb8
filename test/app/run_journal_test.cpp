// What the service's journal gets: without a terminal (systemd's journal, a pipe) `ace run`
// prints its status line as a plain line once a second while it runs, flushed each time, so
// `journalctl -f` shows it live; `--quiet` prints none, only the start line and the summary.

#include <csignal>
#include <string>

#include "test/app/run_child.hpp"

#include <CppUTest/TestHarness.h>

using ace::app_test::RunChild;

TEST_GROUP(RunJournal){};

TEST(RunJournal, ThePlainStatusLineArrivesWhileTheRunGoesOn) {
  RunChild child;
  CHECK_TRUE(child.start({"--duration", "30", "--no-keys", "--no-gesture"}, false));
  // The second status line arrives on its own, about a second after the first: a block-buffered
  // pipe would deliver a dozen lines at once (4 KiB), or all of them with the summary at exit.
  CHECK_TEXT(child.wait_for(" 2.0 s | control", 25.0), child.output().c_str());
  CHECK_TEXT(child.output().find(" 5.0 s | control") == std::string::npos, child.output().c_str());
  CHECK_TEXT(child.output().find("summary (") == std::string::npos, child.output().c_str());
  child.signal(SIGINT);
  const int rc = child.wait_exit(60);
  if (rc != 0) FAIL(("exit " + std::to_string(rc) + ": " + child.output()).c_str());
  CHECK(child.output().find(" 1.0 s | control") != std::string::npos);
}

TEST(RunJournal, QuietPrintsNoStatusLine) {
  RunChild child;
  CHECK_TRUE(child.start({"--duration", "2.5", "--no-keys", "--no-gesture", "--quiet"}, false));
  const int rc = child.wait_exit(60);
  const std::string& out = child.output();
  if (rc != 0) FAIL(("exit " + std::to_string(rc) + ": " + out).c_str());
  CHECK_TEXT(out.find("ace run: ") != std::string::npos, out.c_str());
  CHECK_TEXT(out.find("summary (") != std::string::npos, out.c_str());
  CHECK_TEXT(out.find(" s | control") == std::string::npos, out.c_str());
}
