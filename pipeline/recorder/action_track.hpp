#pragma once
// The recorded commands of an episode, read back for replay: /action (T x M) with the times of
// /timestamps/control. Read once, before anything moves, and checked: rows and stamps agree,
// time never goes backwards, every value is finite.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"

namespace ace::recorder {

struct ActionTrack {
  std::size_t width = 0;       // M
  std::vector<Nanos> stamps;   // T, CLOCK_MONOTONIC of the recording
  std::vector<double> values;  // T x M, row-major
  const double* row(std::size_t i) const noexcept { return values.data() + i * width; }
  std::size_t rows() const noexcept { return stamps.size(); }
  double duration_s() const noexcept {
    return stamps.empty() ? 0.0 : static_cast<double>(stamps.back() - stamps.front()) * 1e-9;
  }
};

Status read_action_track(const std::string& path, ActionTrack& out);

}  // namespace ace::recorder
