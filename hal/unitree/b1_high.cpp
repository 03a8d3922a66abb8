#include "hal/unitree/b1_high.hpp"

#include <algorithm>
#include <cmath>

#include "hal/unitree/crc32.hpp"
#include "hal/unitree/wire.hpp"

namespace ace::unitree::b1 {

namespace {
using wire::get;
using wire::put;

float safe(float v, float lo, float hi) noexcept {
  return std::isfinite(v) ? std::clamp(v, lo, hi) : 0.0f;
}

void seal(std::span<std::uint8_t> buf) noexcept {
  const std::size_t words = buf.size() / 4 - 1;
  put<std::uint32_t>(buf, buf.size() - 4, crc32_le_words(buf, words));
}

bool crc_ok(std::span<const std::uint8_t> buf) noexcept {
  const std::size_t words = buf.size() / 4 - 1;
  return get<std::uint32_t>(buf, buf.size() - 4) == crc32_le_words(buf, words);
}

void header(std::span<std::uint8_t> buf) noexcept {
  std::fill(buf.begin(), buf.end(), std::uint8_t{0});
  buf[0] = 0xFE;
  buf[1] = 0xEF;
  buf[2] = kHighLevelFlag;
}

// HighCmd field offsets (packed).
constexpr std::size_t kCmdMode = 22, kCmdGait = 23, kCmdSpeedLevel = 24, kCmdFootRaise = 25,
                      kCmdBodyHeight = 29, kCmdEuler = 41, kCmdVelocity = 53, kCmdYawSpeed = 61,
                      kCmdBms = 81;
// HighState field offsets (packed).
constexpr std::size_t kStQuat = 22, kStGyro = 38, kStAccel = 50, kStRpy = 62, kStFootForce = 921,
                      kStMode = 937, kStProgress = 938, kStGait = 942, kStPosition = 947,
                      kStBodyHeight = 959, kStVelocity = 963, kStYawSpeed = 975;
}  // namespace

void encode_high_cmd(const HighCmd& c, std::span<std::uint8_t, kHighCmdLength> out) noexcept {
  header(out);
  out[kCmdMode] = static_cast<std::uint8_t>(c.mode);
  out[kCmdGait] = c.gait;
  out[kCmdSpeedLevel] = c.speed_level;
  put(out, kCmdFootRaise, safe(c.foot_raise, Limits::kFootRaiseMin, Limits::kFootRaiseMax));
  put(out, kCmdBodyHeight, safe(c.body_height, -Limits::kBodyHeight, Limits::kBodyHeight));
  put(out, kCmdEuler + 0, safe(c.euler[0], -Limits::kRollPitch, Limits::kRollPitch));
  put(out, kCmdEuler + 4, safe(c.euler[1], -Limits::kRollPitch, Limits::kRollPitch));
  put(out, kCmdEuler + 8, safe(c.euler[2], -Limits::kYaw, Limits::kYaw));
  put(out, kCmdVelocity + 0, safe(c.velocity[0], Limits::kForwardMin, Limits::kForwardMax));
  put(out, kCmdVelocity + 4, safe(c.velocity[1], -Limits::kSide, Limits::kSide));
  put(out, kCmdYawSpeed, safe(c.yaw_speed, -Limits::kYawSpeed, Limits::kYawSpeed));
  out[kCmdBms] = 0;  // never 0xA5 (battery off)
  seal(out);
}

void encode_high_state(const HighState& s, std::span<std::uint8_t, kHighStateLength> out) noexcept {
  header(out);
  for (std::size_t i = 0; i < 4; ++i) put(out, kStQuat + 4 * i, s.quaternion[i]);
  for (std::size_t i = 0; i < 3; ++i) {
    put(out, kStGyro + 4 * i, s.gyroscope[i]);
    put(out, kStAccel + 4 * i, s.accelerometer[i]);
    put(out, kStRpy + 4 * i, s.rpy[i]);
    put(out, kStPosition + 4 * i, s.position[i]);
    put(out, kStVelocity + 4 * i, s.velocity[i]);
  }
  for (std::size_t i = 0; i < 4; ++i) put(out, kStFootForce + 2 * i, s.foot_force[i]);
  out[kStMode] = static_cast<std::uint8_t>(s.mode);
  put(out, kStProgress, s.progress);
  out[kStGait] = s.gait;
  put(out, kStBodyHeight, s.body_height);
  put(out, kStYawSpeed, s.yaw_speed);
  seal(out);
}

DecodeResult decode_high_cmd(std::span<const std::uint8_t> in, HighCmd& c) noexcept {
  if (in.size() != kHighCmdLength) return DecodeResult::WrongLength;
  if (in[2] != kHighLevelFlag) return DecodeResult::WrongLevel;
  c.mode = static_cast<Mode>(in[kCmdMode]);
  c.gait = in[kCmdGait];
  c.speed_level = in[kCmdSpeedLevel];
  c.foot_raise = get<float>(in, kCmdFootRaise);
  c.body_height = get<float>(in, kCmdBodyHeight);
  for (std::size_t i = 0; i < 3; ++i) c.euler[i] = get<float>(in, kCmdEuler + 4 * i);
  for (std::size_t i = 0; i < 2; ++i) c.velocity[i] = get<float>(in, kCmdVelocity + 4 * i);
  c.yaw_speed = get<float>(in, kCmdYawSpeed);
  return crc_ok(in) ? DecodeResult::Ok : DecodeResult::CrcMismatch;
}

DecodeResult decode_high_state(std::span<const std::uint8_t> in, HighState& s) noexcept {
  if (in.size() != kHighStateLength) return DecodeResult::WrongLength;
  if (in[2] != kHighLevelFlag) return DecodeResult::WrongLevel;
  for (std::size_t i = 0; i < 4; ++i) s.quaternion[i] = get<float>(in, kStQuat + 4 * i);
  for (std::size_t i = 0; i < 3; ++i) {
    s.gyroscope[i] = get<float>(in, kStGyro + 4 * i);
    s.accelerometer[i] = get<float>(in, kStAccel + 4 * i);
    s.rpy[i] = get<float>(in, kStRpy + 4 * i);
    s.position[i] = get<float>(in, kStPosition + 4 * i);
    s.velocity[i] = get<float>(in, kStVelocity + 4 * i);
  }
  for (std::size_t i = 0; i < 4; ++i) s.foot_force[i] = get<std::int16_t>(in, kStFootForce + 2 * i);
  s.mode = static_cast<Mode>(in[kStMode]);
  s.progress = get<float>(in, kStProgress);
  s.gait = in[kStGait];
  s.body_height = get<float>(in, kStBodyHeight);
  s.yaw_speed = get<float>(in, kStYawSpeed);
  return crc_ok(in) ? DecodeResult::Ok : DecodeResult::CrcMismatch;
}

const char* to_string(DecodeResult r) noexcept {
  switch (r) {
    case DecodeResult::Ok:
      return "ok";
    case DecodeResult::WrongLength:
      return "wrong length";
    case DecodeResult::WrongLevel:
      return "not a high-level message";
    case DecodeResult::CrcMismatch:
      return "CRC mismatch";
  }
  return "?";
}

}  // namespace ace::unitree::b1
