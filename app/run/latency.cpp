#include "app/run/latency.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace ace::app {

void LatencySeries::record(Nanos t, Nanos value) noexcept {
  if (!started_) {
    origin_ = t;
    started_ = true;
  }
  if (t < origin_) t = origin_;
  Nanos index = (t - origin_) / width_;
  while (index >= kPoints) {
    compact();
    index = (t - origin_) / width_;
  }
  Point& p = points_[static_cast<std::size_t>(index)];
  ++p.count;
  p.sum += value;
  if (value > p.max) p.max = value;
  if (index + 1 > used_) used_ = static_cast<int>(index + 1);
}

void LatencySeries::compact() noexcept {
  for (int i = 0; i < kPoints / 2; ++i) {
    const Point& a = points_[static_cast<std::size_t>(2 * i)];
    const Point& b = points_[static_cast<std::size_t>(2 * i + 1)];
    Point m;
    m.count = a.count + b.count;
    m.sum = a.sum + b.sum;
    m.max = a.max > b.max ? a.max : b.max;
    points_[static_cast<std::size_t>(i)] = m;
  }
  for (int i = kPoints / 2; i < kPoints; ++i) points_[static_cast<std::size_t>(i)] = Point{};
  used_ = (used_ + 1) / 2;
  width_ *= 2;
}

const char* latency_name(Latency l) noexcept {
  switch (l) {
    case Latency::exo_read:
      return "exo_read";
    case Latency::exo_fk:
      return "exo_fk";
    case Latency::mapping:
      return "mapping";
    case Latency::ik:
      return "ik";
    case Latency::command:
      return "command";
    case Latency::encoder_to_command:
      return "encoder_to_command";
    case Latency::hand_left:
      return "hand_left";
    case Latency::hand_right:
      return "hand_right";
    case Latency::camera_to_hand_command:
      return "camera_to_hand_command";
    case Latency::Count:
      break;
  }
  return "?";
}

namespace {

void summary_line(std::FILE* f, const char* name, const TimingStats& s) {
  std::fprintf(f, "summary %s %llu %lld %.0f %lld %lld %lld %lld %lld\n", name,
               static_cast<unsigned long long>(s.count()), static_cast<long long>(s.min()),
               s.mean(), static_cast<long long>(s.percentile(0.5)),
               static_cast<long long>(s.percentile(0.9)),
               static_cast<long long>(s.percentile(0.99)),
               static_cast<long long>(s.percentile(0.999)), static_cast<long long>(s.max()));
}

}  // namespace

Status LatencyTelemetry::write(const std::string& path, const std::string& header,
                               const Extra* extra, int extra_count) const {
  // The default file sits under build/ of the working directory, which a run from elsewhere
  // does not have yet.
  if (const std::filesystem::path parent = std::filesystem::path(path).parent_path();
      !parent.empty()) {
    std::error_code ignored;  // fopen below reports what failed
    std::filesystem::create_directories(parent, ignored);
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    return Status::error("latency telemetry: cannot write " + path + ": " + std::strerror(errno));
  }
  std::fprintf(f, "# ace-rt latency telemetry v1 (nanoseconds; docs/run.md)\n");
  std::fprintf(f, "# %s\n", header.c_str());
  std::fprintf(f, "# summary <name> <count> <min> <mean> <p50> <p90> <p99> <p99.9> <max>\n");
  std::fprintf(f, "# hist <name> <bucket_lower> <bucket_width> <count>\n");
  std::fprintf(f, "# series <name> <t_s> <count> <mean> <max>\n");
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    summary_line(f, latency_name(static_cast<Latency>(i)), channels_[i].stats());
  }
  for (int i = 0; i < extra_count; ++i) summary_line(f, extra[i].name, *extra[i].stats);
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const char* name = latency_name(static_cast<Latency>(i));
    for (int b = 0; b < TimingStats::kBuckets; ++b) {
      const std::uint64_t n = channels_[i].bucket(b);
      if (n == 0) continue;
      std::fprintf(
          f, "hist %s %lld %lld %llu\n", name, static_cast<long long>(TimingStats::bucket_lower(b)),
          static_cast<long long>(TimingStats::bucket_width(b)), static_cast<unsigned long long>(n));
    }
  }
  Nanos t0 = 0;
  bool have_t0 = false;
  for (const auto& c : channels_) {
    if (c.stats().count() == 0) continue;
    if (!have_t0 || c.series().origin() < t0) t0 = c.series().origin();
    have_t0 = true;
  }
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const LatencySeries& s = channels_[i].series();
    const char* name = latency_name(static_cast<Latency>(i));
    for (int p = 0; p < s.size(); ++p) {
      const auto& pt = s.point(p);
      if (pt.count == 0) continue;
      const double t = static_cast<double>(s.origin() - t0 + p * s.width()) * 1e-9;
      std::fprintf(f, "series %s %.4f %llu %.0f %lld\n", name, t,
                   static_cast<unsigned long long>(pt.count),
                   static_cast<double>(pt.sum) / static_cast<double>(pt.count),
                   static_cast<long long>(pt.max));
    }
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) {
    return Status::error("latency telemetry: writing " + path + " failed: " + std::strerror(errno));
  }
  return Status::ok();
}

}  // namespace ace::app
