#pragma once
// Field-by-field parsing of the comma-separated landmark files (keypoint files, oracle
// references): strict numbers, no spaces, finite floating-point values only.

#include <charconv>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "pipeline/hand/hand_landmarks.hpp"

namespace ace::hand::csv {

// Splits off the next comma-separated field of `line`.
inline std::string_view next_field(std::string_view& line) {
  const std::size_t comma = line.find(',');
  const std::string_view f = line.substr(0, comma);
  line = comma == std::string_view::npos ? std::string_view{} : line.substr(comma + 1);
  return f;
}

// std::from_chars rejects leading '+' and spaces, which keeps the files canonical.
template <class T>
bool parse_number(std::string_view f, T& v) {
  if (f.empty()) return false;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || ptr != f.data() + f.size()) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(v);
  return true;
}

// 21 points as x,y,z triples.
inline bool parse_points(std::string_view& line, HandPoints& pts) {
  for (Point3& p : pts) {
    if (!parse_number(next_field(line), p.x) || !parse_number(next_field(line), p.y) ||
        !parse_number(next_field(line), p.z)) {
      return false;
    }
  }
  return true;
}

}  // namespace ace::hand::csv
