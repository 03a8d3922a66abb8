// `ace episode export --format lerobot EPISODES... --out DIR`: a LeRobot v3.0 dataset from
// ace-rt episodes (pipeline/lerobot/lerobot_export.hpp, docs/recording.md).

#include <cstdio>
#include <string>

#include "app/cli/cli.hpp"
#include "pipeline/lerobot/lerobot_export.hpp"
#include "pipeline/recorder/metadata_text.hpp"

namespace ace::cmd {

namespace {

constexpr cli::Option kExportOptions[] = {
    {"format", "FORMAT", "dataset format: lerobot (LeRobot v3.0)", "lerobot"},
    {"out", "DIR", "dataset root; an existing LeRobot v3.0 dataset there is appended to", nullptr},
    {"fps", "HZ",
     "dataset rate: rows at t0 + k/fps, each with the newest control row and camera frame at or "
     "before it",
     "30"},
    {"task", "TEXT", "task of every exported episode (default: each episode's task attribute)",
     nullptr},
    {"codec", "CODEC",
     "camera videos: av1 (libsvtav1) or h264 (libx264); default av1 when ffmpeg has it", nullptr},
    {"node", "PATH", "the node program that runs the Parquet writer", "node"},
};

constexpr const char* kUsage =
    "ace episode export --format lerobot <episode.hdf5>... --out <dir> [options]";

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "ace episode export: %s\n", message.c_str());
  return code;
}

}  // namespace

int episode_export(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kExportOptions); !s) return fail(s.message(), 2);
  if (args.help_requested()) {
    cli::print_help(kUsage,
                    "Writes complete episodes (seal interrupted ones first) as a LeRobot v3.0 "
                    "dataset: data and metadata Parquet through node (scripts/lerobot), camera "
                    "MP4s through ffmpeg, stats.json; appends to an existing dataset.",
                    kExportOptions);
    return 0;
  }
  if (args.get("format") != "lerobot")
    return fail("unknown --format '" + args.get("format") + "' (only lerobot)", 2);
  if (!args.has("out")) return fail("--out DIR is required", 2);
  if (args.positional().empty()) return fail("no episode files given", 2);
  lerobot::ExportOptions o;
  o.episodes = args.positional();
  o.out = args.get("out");
  long fps = 30;
  if (Status s = args.get_int("fps", fps); !s) return fail(s.message(), 2);
  o.fps = static_cast<int>(fps);
  o.task = args.get("task");
  if (Status s = recorder::check_metadata_text(o.task, "--task"); !s) return fail(s.message(), 2);
  o.codec = args.get("codec");
  if (!o.codec.empty() && o.codec != "av1" && o.codec != "h264")
    return fail("--codec must be av1 or h264", 2);
  o.node = args.get("node");
  lerobot::ExportSummary summary;
  if (Status s = lerobot::export_lerobot(o, summary); !s) return fail(s.message(), 1);
  std::printf("exported %zu episodes, %zu frames at %d fps%s%s to %s\n", summary.episodes,
              summary.frames, o.fps, summary.codec.empty() ? "" : ", videos ",
              summary.codec.c_str(), o.out.c_str());
  return 0;
}

}  // namespace ace::cmd
