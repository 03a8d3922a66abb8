#include "hal/xarm/report.hpp"

#include "hal/xarm/wire.hpp"

namespace ace::xarm {

const char* report_error_name(ReportError e) noexcept {
  switch (e) {
    case ReportError::None:
      return "none";
    case ReportError::TooShort:
      return "too_short";
    case ReportError::LengthMismatch:
      return "length_mismatch";
  }
  return "unknown";
}

namespace {
constexpr std::size_t kStateAt = 4;
constexpr std::size_t kCountAt = 5;
constexpr std::size_t kJointsAt = 7;
constexpr std::size_t kPoseAt = 35;
constexpr std::size_t kTorqueAt = 59;
constexpr std::size_t kBrakeAt = 87;
constexpr std::size_t kEnableAt = 88;
constexpr std::size_t kErrorAt = 89;
constexpr std::size_t kWarningAt = 90;

template <std::size_t N>
void read_floats(const std::uint8_t* p, std::array<double, N>& out) {
  for (std::size_t i = 0; i < N; ++i) out[i] = read_f32_le(p + 4 * i);
}
template <std::size_t N>
void write_floats(std::uint8_t* p, const std::array<double, N>& in) {
  for (std::size_t i = 0; i < N; ++i) write_f32_le(p + 4 * i, static_cast<float>(in[i]));
}
}  // namespace

ReportError decode_report(std::span<const std::uint8_t> frame, ReportKind kind,
                          Report& out) noexcept {
  if (frame.size() < kRealReportSize) return ReportError::TooShort;
  const std::uint32_t length = read_u32_be(frame.data());
  if (length != frame.size()) return ReportError::LengthMismatch;
  if (kind == ReportKind::Normal && frame.size() < kNormalReportMinSize) {
    return ReportError::TooShort;
  }
  const std::uint8_t* p = frame.data();
  out.length = length;
  out.state = p[kStateAt] & 0x0F;
  out.mode = static_cast<std::uint8_t>(p[kStateAt] >> 4);
  out.command_count = read_u16_be(p + kCountAt);
  read_floats(p + kJointsAt, out.joints);
  read_floats(p + kPoseAt, out.tcp_pose);
  read_floats(p + kTorqueAt, out.torques);
  out.has_codes = kind == ReportKind::Normal;
  if (out.has_codes) {
    out.brake_bits = p[kBrakeAt];
    out.enable_bits = p[kEnableAt];
    out.error_code = p[kErrorAt];
    out.warning_code = p[kWarningAt];
  } else {
    out.brake_bits = out.enable_bits = out.error_code = out.warning_code = 0;
  }
  return ReportError::None;
}

std::size_t encode_real_report(const Report& r, std::span<std::uint8_t> out) noexcept {
  if (out.size() < kRealReportSize) return 0;
  std::uint8_t* p = out.data();
  write_u32_be(p, kRealReportSize);
  p[kStateAt] = static_cast<std::uint8_t>((r.mode << 4) | (r.state & 0x0F));
  write_u16_be(p + kCountAt, r.command_count);
  write_floats(p + kJointsAt, r.joints);
  write_floats(p + kPoseAt, r.tcp_pose);
  write_floats(p + kTorqueAt, r.torques);
  return kRealReportSize;
}

}  // namespace ace::xarm
