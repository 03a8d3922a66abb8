#include "pipeline/recorder/recorder.hpp"

#include <sys/statvfs.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "firmware_like/thread_plan.hpp"
#include "pipeline/recorder/h5_lock.hpp"

#if __has_include(<hdf5.h>)
#include "pipeline/recorder/h5_handle.hpp"
#else
namespace ace::recorder {
inline void silence_hdf5_errors() noexcept {}
}  // namespace ace::recorder
#endif

namespace ace::recorder {

namespace {

std::uint32_t enabled_streams(const EpisodeConfig& c) {
  std::uint32_t mask = 1u << stream_index(Stream::Control);
  if (c.exo_dim > 0) mask |= 1u << stream_index(Stream::Exo);
  if (c.record_hand) mask |= 1u << stream_index(Stream::Hand);
  for (std::size_t i = 0; i < c.cameras.size(); ++i) mask |= 1u << camera_stream(i);
  return mask;
}

// Refuses a start on a (nearly) full file system, with the reason.
Status check_free_space(const EpisodeConfig& config) {
  const std::filesystem::path path(config.path);
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  struct statvfs fs {};
  if (::statvfs(folder.c_str(), &fs) != 0) return Status::ok();  // create() names the problem
  const std::uint64_t free_bytes = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
  if (free_bytes >= config.min_free_bytes) return Status::ok();
  char text[96];
  std::snprintf(text, sizeof text, "%.1f MB free, at least %.1f MB needed",
                static_cast<double>(free_bytes) / 1e6,
                static_cast<double>(config.min_free_bytes) / 1e6);
  return Status::error("cannot start an episode in '" + folder.string() +
                       "': its file system is full (" + text + ")");
}

}  // namespace

Recorder::Recorder(RecorderOptions options)
    : options_(options),
      sink_(std::make_unique<RecordSink>()),
      image_scratch_(std::make_unique<ImageRecord>()) {
  if (options_.writer_thread) {
    writer_ = std::thread([this] {
      (void)rt::apply_thread_class(rt::ThreadClass::kRecorder, "rec_writer");
      writer_main();
    });
  }
}

Recorder::~Recorder() {
  quit_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  sink_->close();
  std::scoped_lock lock(mutex_, hdf5_mutex());
  // Leaving without stop(): the file keeps what was flushed and stays marked incomplete.
  if (file_) (void)file_->flush();
  file_.reset();
}

void Recorder::writer_main() {
  MonotonicClock clock;
  Nanos next = clock.now();
  while (!quit_.load(std::memory_order_acquire)) {
    service();
    next += options_.poll_period;
    const Nanos now = clock.now();
    if (next < now) next = now;
    clock.sleep_until(next);
  }
}

void Recorder::service() {
  std::scoped_lock lock(mutex_, hdf5_mutex());
  if (!file_) return;
  silence_hdf5_errors();  // on the thread that writes
  drain_locked(true);
  if (!file_) return;
  const Nanos now = monotonic_now();
  if (now - last_flush_ >= config_.flush_interval) {
    last_flush_ = now;
    if (Status s = file_->flush(); !s) return fail_locked(s);
    sync_written_locked();
  }
}

void Recorder::sync_written_locked() {
  if (!file_) return;
  const EpisodeFile::StoredRows& rows = file_->flushed_rows();
  RecordSink& s = *sink_;
  s.counters(stream_index(Stream::Control)).written.store(rows.control, std::memory_order_relaxed);
  s.counters(stream_index(Stream::Exo)).written.store(rows.exo, std::memory_order_relaxed);
  s.counters(stream_index(Stream::Hand)).written.store(rows.hand, std::memory_order_relaxed);
  for (std::size_t cam = 0; cam < kMaxCameras; ++cam) {
    s.counters(camera_stream(cam)).written.store(rows.images[cam], std::memory_order_relaxed);
  }
}

void Recorder::drain_locked(bool keep) {
  RecordSink& s = *sink_;
  // Bounded per pass so that stop() and the image streams get their turn.
  ControlRecord control;
  for (std::size_t n = 0; n < kControlRing && s.control_ring().try_pop(control); ++n) {
    if (!keep || !file_) continue;
    if (Status st = file_->add(control); !st) return fail_locked(st);
  }
  ExoRecord exo;
  for (std::size_t n = 0; n < kExoRing && s.exo_ring().try_pop(exo); ++n) {
    if (!keep || !file_) continue;
    if (Status st = file_->add(exo); !st) return fail_locked(st);
  }
  HandRecord hand;
  for (std::size_t n = 0; n < kHandRing && s.hand_ring().try_pop(hand); ++n) {
    if (!keep || !file_) continue;
    if (Status st = file_->add(hand); !st) return fail_locked(st);
  }
  for (std::size_t cam = 0; cam < kMaxCameras; ++cam) {
    RecordSink::ImageRing* ring = s.image_ring(cam);
    if (ring == nullptr) continue;
    for (std::size_t n = 0; n < kImageRing && ring->try_pop(*image_scratch_); ++n) {
      if (!keep || !file_) continue;
      if (Status st = file_->add_image(cam, *image_scratch_); !st) return fail_locked(st);
    }
  }
}

void Recorder::fail_locked(const Status& why) {
  {
    std::scoped_lock info(info_mutex_);
    failure_ = "recording stopped: " + why.message();
    last_path_ = config_.path;
  }
  sink_->mark_failed();
  if (file_) file_->abandon();
  file_.reset();
  active_.store(false, std::memory_order_release);
}

void Recorder::set_last_path(const std::string& path) {
  std::scoped_lock info(info_mutex_);
  last_path_ = path;
}

Status Recorder::start(const EpisodeConfig& config) {
  sink_->close();
  std::scoped_lock lock(mutex_, hdf5_mutex());
  if (file_) return Status::error("an episode is already recording to '" + config_.path + "'");
  drain_locked(false);  // leftovers of a failed episode
  if (Status s = check_free_space(config); !s) return s;
  const Nanos now = monotonic_now();
  std::unique_ptr<EpisodeFile> file;
  if (Status s = EpisodeFile::create(config, now, file); !s) return s;
  file_ = std::move(file);
  config_ = config;
  outcome_ = Outcome::Unknown;
  {
    std::scoped_lock info(info_mutex_);
    failure_.clear();
  }
  active_.store(true, std::memory_order_release);
  last_flush_ = now;
  sink_->clear_failed();
  sink_->open(enabled_streams(config));
  return Status::ok();
}

Status Recorder::stop() {
  sink_->close();
  std::scoped_lock lock(mutex_, hdf5_mutex());
  if (!file_) {
    if (std::string why = failure(); !why.empty()) return Status::error(why);
    return Status::error("no episode is recording");
  }
  // The rings hold at most one full pass each, and nothing new can arrive.
  drain_locked(true);
  if (!file_) return Status::error(failure());
  std::vector<EpisodeFile::StreamDrops> drops;
  drops.push_back({"control", sink_->counts(stream_index(Stream::Control)).dropped});
  if (config_.exo_dim > 0)
    drops.push_back({"exo", sink_->counts(stream_index(Stream::Exo)).dropped});
  if (config_.record_hand)
    drops.push_back({"hand", sink_->counts(stream_index(Stream::Hand)).dropped});
  for (std::size_t i = 0; i < config_.cameras.size(); ++i)
    drops.push_back({config_.cameras[i].name, sink_->counts(camera_stream(i)).dropped});
  Status s = file_->finish(outcome_, drops);
  if (!s) {
    fail_locked(s);
    return Status::error(failure());
  }
  sync_written_locked();
  file_.reset();
  active_.store(false, std::memory_order_release);
  set_last_path(config_.path);
  return Status::ok();
}

Status Recorder::discard() {
  sink_->close();
  std::scoped_lock lock(mutex_, hdf5_mutex());
  drain_locked(false);
  const bool had_file = file_ != nullptr;
  if (file_) file_->abandon();
  file_.reset();
  active_.store(false, std::memory_order_release);
  const std::string path = had_file ? config_.path : last_path();
  if (path.empty()) return Status::error("no episode to discard");
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec) return Status::error("cannot delete '" + path + "': " + ec.message());
  set_last_path({});
  return Status::ok();
}

Status Recorder::mark(Outcome outcome) {
  std::scoped_lock lock(mutex_, hdf5_mutex());
  if (file_) {
    outcome_ = outcome;
    return Status::ok();
  }
  const std::string path = last_path();
  if (path.empty()) return Status::error("no episode to mark");
  return set_outcome(path, outcome);
}

Status Recorder::flush_now() {
  std::scoped_lock lock(mutex_, hdf5_mutex());
  if (!file_) return Status::error("no episode is recording");
  drain_locked(true);
  if (!file_) return Status::error(failure());
  last_flush_ = monotonic_now();
  if (Status s = file_->flush(); !s) {
    fail_locked(s);
    return Status::error(failure());
  }
  return Status::ok();
}

std::string Recorder::failure() const {
  std::scoped_lock info(info_mutex_);
  return failure_;
}

std::string Recorder::last_path() const {
  std::scoped_lock info(info_mutex_);
  return last_path_;
}

}  // namespace ace::recorder
