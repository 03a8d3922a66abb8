// footprint: resident memory of `ace run`, measured from outside the process the way a board's
// operator sees it. The variant's own binary (<variant>/bin/ace, beside this bench's folder)
// runs as a child; rss_mb is its VmRSS once it has printed its start line (models loaded,
// buffers allocated, loops running), peak_rss_mb its maximum resident set over the whole run
// (wait4's ru_maxrss). Two runs:
//   sim      the simulated rig (default config), 20 s (ACE_BENCH_QUICK=1: 5 s)
//   cameras  two camera trackers (--video and --video-left on the reference video, full models)
//            and recording (--record, JPEG frames), 20 s (quick: 8 s)
// and the installed size of the variant's package (<variant>/deb/*.deb, `make deb`), when built.
// Goal: peak_rss_mb <= 1024, so the product fits a 2 GB board with room to spare. The ARM64
// variant names its rows arm64.<run>.<metric>. The cameras run's figures are also the plain
// rss_mb and peak_rss_mb rows (the goal's).
//
// Under qemu-aarch64 (the cross variant's `make bench`) the child is started through
// $ACE_EMU (the emulator command the cross Makefile exports, since the emulated bench cannot
// exec an ARM64 binary itself); its resident set is the emulator's, which holds the guest's
// memory plus the translated code cache: an upper bound of what the board uses.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test/bench/ace_run_child.hpp"
#include "test/bench/bench_json.hpp"

namespace {

// The ARM64 variant's rows carry the architecture, so that both builds' figures can sit in one
// results file: "arm64.sim.peak_rss_mb" beside "sim.peak_rss_mb".
#if defined(__aarch64__)
constexpr const char* kArch = "arm64.";
#else
constexpr const char* kArch = "";
#endif

constexpr const char* kVideo = "test/data/reference/media/human_hand_video.mp4";

double vm_rss_mb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  }
  return -1;
}

struct Footprint {
  double rss_mb = -1;
  double peak_rss_mb = -1;
  int exit_code = -1;
};

// Runs `[emu...] ace ARGS`, samples VmRSS when the start line ("ace run: ... running") appears.
Footprint measure(const std::vector<std::string>& args) {
  Footprint fp;
  std::vector<std::string> argv;
  if (const char* emu = std::getenv("ACE_EMU"); emu != nullptr && *emu != '\0') {
    std::istringstream words(emu);
    for (std::string w; words >> w;) argv.push_back(w);
  }
  argv.push_back(ace::bench::own_ace());
  argv.insert(argv.end(), args.begin(), args.end());
  int out[2];
  if (pipe(out) != 0) return fp;
  const pid_t pid = fork();
  if (pid < 0) return fp;
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    execvp(cargv[0], cargv.data());
    _exit(127);
  }
  close(out[1]);
  std::FILE* child_out = fdopen(out[0], "r");
  char line[1024];
  while (std::fgets(line, sizeof line, child_out) != nullptr) {
    if (fp.rss_mb < 0 && std::strstr(line, "ace run: ") != nullptr &&
        std::strstr(line, "running") != nullptr) {
      fp.rss_mb = vm_rss_mb(pid);
    }
  }
  std::fclose(child_out);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) == pid) {
    fp.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    fp.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return fp;
}

bool report(const char* run, const Footprint& fp) {
  if (fp.exit_code != 0 || fp.rss_mb < 0) {
    std::fprintf(stderr, "footprint: the %s run failed (exit %d)\n", run, fp.exit_code);
    return false;
  }
  ace::bench::emit("footprint", kArch + std::string(run) + ".rss_mb", fp.rss_mb, "MiB");
  ace::bench::emit("footprint", kArch + std::string(run) + ".peak_rss_mb", fp.peak_rss_mb, "MiB");
  // The whole product (two trackers and recording) is the figure the goal speaks of.
  if (std::string(run) == "cameras") {
    ace::bench::emit("footprint", kArch + std::string("rss_mb"), fp.rss_mb, "MiB");
    ace::bench::emit("footprint", kArch + std::string("peak_rss_mb"), fp.peak_rss_mb, "MiB");
  }
  if (fp.peak_rss_mb > 1024)
    std::fprintf(stderr, "footprint: %s peak %.0f MiB is over the 1024 MiB goal\n", run,
                 fp.peak_rss_mb);
  return true;
}

void report_package_size() {
  const std::filesystem::path deb_dir =
      std::filesystem::path(ace::bench::own_ace()).parent_path().parent_path() / "deb";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(deb_dir, ec)) {
    if (entry.path().extension() != ".deb") continue;
    const std::string command = "dpkg-deb -f '" + entry.path().string() + "' Installed-Size";
    std::FILE* p = popen(command.c_str(), "r");
    if (p == nullptr) return;
    char buf[64] = {};
    const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
    pclose(p);
    if (!got) return;
    ace::bench::emit("footprint", kArch + std::string("package.installed_mb"),
                     std::strtod(buf, nullptr) / 1024.0, "MiB");
    ace::bench::emit("footprint", kArch + std::string("package.deb_mb"),
                     static_cast<double>(entry.file_size()) / (1024.0 * 1024.0), "MiB");
    return;
  }
  std::printf("footprint: no package in %s (make deb), installed size not measured\n",
              deb_dir.c_str());
}

}  // namespace

int main() {
  const char* quick = std::getenv("ACE_BENCH_QUICK");
  const bool is_quick = quick != nullptr && *quick == '1';
  const std::string sim_seconds = is_quick ? "5" : "20";
  const std::string cam_seconds = is_quick ? "8" : "20";
  if (ace::bench::own_ace().empty() || !std::filesystem::exists(ace::bench::own_ace())) {
    std::fprintf(stderr, "footprint: no ace binary beside the bench (make the variant first)\n");
    return 1;
  }
  bool ok = report("sim", measure({"run", "--duration", sim_seconds, "--quiet", "--no-keys",
                                   "--telemetry", "build/bench/footprint_latency.txt"}));
  if (std::filesystem::exists(kVideo)) {
    const std::string rec = "build/bench/footprint-episodes";
    std::error_code ec;
    std::filesystem::remove_all(rec, ec);
    ok = report("cameras",
                measure({"run", "--duration", cam_seconds, "--quiet", "--no-keys", "--no-gesture",
                         "--video", kVideo, "--video-left", kVideo, "--record", rec, "--telemetry",
                         "build/bench/footprint_latency.txt"})) &&
         ok;
    std::filesystem::remove_all(rec, ec);
  } else {
    std::fprintf(stderr, "footprint: %s not found, the camera run is not measured\n", kVideo);
    ok = false;
  }
  report_package_size();
  return ok ? 0 : 1;
}
