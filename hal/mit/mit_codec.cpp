#include "hal/mit/mit_codec.hpp"

#include <cmath>
#include <string>

namespace ace::mit {

namespace {
Status check(const char* name, Range r, bool gain) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || !(r.min < r.max)) {
    return Status::error(std::string("MIT range '") + name + "' needs finite min < max (got " +
                         std::to_string(r.min) + ", " + std::to_string(r.max) + ")");
  }
  if (gain && r.min < 0) {
    return Status::error(std::string("MIT range '") + name + "' must not go below 0");
  }
  return Status::ok();
}

double finite_or_zero(double x) noexcept {
  return std::isfinite(x) ? x : 0.0;
}
}  // namespace

Status MitRanges::validate() const {
  for (Status s : {check("position", position, false), check("velocity", velocity, false),
                   check("kp", kp, true), check("kd", kd, true), check("torque", torque, false)}) {
    if (!s) return s;
  }
  return Status::ok();
}

std::uint32_t to_uint(double x, Range r, int bits) noexcept {
  const double span = r.max - r.min;
  const double clamped = x < r.min ? r.min : (x > r.max ? r.max : x);
  const double full = static_cast<double>((1u << bits) - 1u);
  return static_cast<std::uint32_t>((clamped - r.min) * full / span);
}

double from_uint(std::uint32_t v, Range r, int bits) noexcept {
  const double full = static_cast<double>((1u << bits) - 1u);
  return static_cast<double>(v) * (r.max - r.min) / full + r.min;
}

Payload encode_command(const MitRanges& ranges, const Command& c) noexcept {
  const std::uint32_t p = to_uint(finite_or_zero(c.position), ranges.position, 16);
  const std::uint32_t v = to_uint(finite_or_zero(c.velocity), ranges.velocity, 12);
  const std::uint32_t kp = to_uint(finite_or_zero(c.kp), ranges.kp, 12);
  const std::uint32_t kd = to_uint(finite_or_zero(c.kd), ranges.kd, 12);
  const std::uint32_t t = to_uint(finite_or_zero(c.torque), ranges.torque, 12);
  return Payload{static_cast<std::uint8_t>(p >> 8),
                 static_cast<std::uint8_t>(p & 0xFF),
                 static_cast<std::uint8_t>(v >> 4),
                 static_cast<std::uint8_t>(((v & 0xF) << 4) | (kp >> 8)),
                 static_cast<std::uint8_t>(kp & 0xFF),
                 static_cast<std::uint8_t>(kd >> 4),
                 static_cast<std::uint8_t>(((kd & 0xF) << 4) | (t >> 8)),
                 static_cast<std::uint8_t>(t & 0xFF)};
}

bool decode_command(const MitRanges& ranges, std::span<const std::uint8_t> d,
                    Command& out) noexcept {
  if (d.size() < 8) return false;
  Special unused{};
  if (decode_special(d, unused)) return false;
  const std::uint32_t p = (std::uint32_t{d[0]} << 8) | d[1];
  const std::uint32_t v = (std::uint32_t{d[2]} << 4) | (d[3] >> 4);
  const std::uint32_t kp = ((std::uint32_t{d[3]} & 0xF) << 8) | d[4];
  const std::uint32_t kd = (std::uint32_t{d[5]} << 4) | (d[6] >> 4);
  const std::uint32_t t = ((std::uint32_t{d[6]} & 0xF) << 8) | d[7];
  out.position = from_uint(p, ranges.position, 16);
  out.velocity = from_uint(v, ranges.velocity, 12);
  out.kp = from_uint(kp, ranges.kp, 12);
  out.kd = from_uint(kd, ranges.kd, 12);
  out.torque = from_uint(t, ranges.torque, 12);
  return true;
}

Payload encode_reply(const MitRanges& ranges, const Reply& r) noexcept {
  const std::uint32_t p = to_uint(finite_or_zero(r.position), ranges.position, 16);
  const std::uint32_t v = to_uint(finite_or_zero(r.velocity), ranges.velocity, 12);
  const std::uint32_t t = to_uint(finite_or_zero(r.torque), ranges.torque, 12);
  return Payload{r.motor_id,
                 static_cast<std::uint8_t>(p >> 8),
                 static_cast<std::uint8_t>(p & 0xFF),
                 static_cast<std::uint8_t>(v >> 4),
                 static_cast<std::uint8_t>(((v & 0xF) << 4) | (t >> 8)),
                 static_cast<std::uint8_t>(t & 0xFF),
                 0,
                 0};
}

bool decode_reply(const MitRanges& ranges, std::span<const std::uint8_t> d, Reply& out) noexcept {
  if (d.size() < 6) return false;
  out.motor_id = d[0];
  const std::uint32_t p = (std::uint32_t{d[1]} << 8) | d[2];
  const std::uint32_t v = (std::uint32_t{d[3]} << 4) | (d[4] >> 4);
  const std::uint32_t t = ((std::uint32_t{d[4]} & 0xF) << 8) | d[5];
  out.position = from_uint(p, ranges.position, 16);
  out.velocity = from_uint(v, ranges.velocity, 12);
  out.torque = from_uint(t, ranges.torque, 12);
  return true;
}

Payload encode_special(Special s) noexcept {
  Payload p;
  p.fill(0xFF);
  p[7] = static_cast<std::uint8_t>(s);
  return p;
}

bool decode_special(std::span<const std::uint8_t> d, Special& out) noexcept {
  if (d.size() != 8) return false;
  for (int i = 0; i < 7; ++i) {
    if (d[static_cast<std::size_t>(i)] != 0xFF) return false;
  }
  if (d[7] < 0xFC || d[7] > 0xFE) return false;
  out = static_cast<Special>(d[7]);
  return true;
}

}  // namespace ace::mit
