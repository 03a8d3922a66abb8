#pragma once
// Encoder ticks (4096 per turn) to joint radians with a per-joint sign and offset, and the
// choice of turn: a servo powers up counting in whichever turn it is in, so the first reading is
// placed on the turn nearest a known pose, and later readings are unwrapped against the previous.

#include <cstdint>

namespace ace::dxl {

struct JointCalibration {
  int sign = 1;             // +1 or -1
  double offset_rad = 0.0;  // added after the sign
};

class JointUnwrapper {
 public:
  // Angle of `ticks` on the current turn.
  double angle(std::int32_t ticks, const JointCalibration& c) const;
  // Picks the turn so that angle(ticks) is nearest `reference_rad`; later updates continue from it.
  void place_near(std::int32_t ticks, const JointCalibration& c, double reference_rad);
  // Follows a new reading: a jump of more than half a turn is taken as a wrap of the counter.
  void update(std::int32_t ticks);
  std::int64_t turn_ticks() const { return turn_ticks_; }
  void reset() { turn_ticks_ = 0, have_previous_ = false; }

 private:
  std::int64_t turn_ticks_ = 0;  // multiple of 4096 added to the raw reading
  std::int64_t previous_ = 0;    // last unwrapped reading
  bool have_previous_ = false;
};

}  // namespace ace::dxl
