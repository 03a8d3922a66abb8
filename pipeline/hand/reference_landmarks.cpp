#include "pipeline/hand/reference_landmarks.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ace::hand {
namespace {

// Splits off the next comma-separated field of `line`.
std::string_view next_field(std::string_view& line) {
  const std::size_t comma = line.find(',');
  const std::string_view f = line.substr(0, comma);
  line = comma == std::string_view::npos ? std::string_view{} : line.substr(comma + 1);
  return f;
}

bool parse_float(std::string_view f, float& v) {
  if (f.empty()) return false;
  // std::from_chars for float is in libstdc++ 11+; it rejects leading '+' and spaces.
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && ptr == f.data() + f.size() && std::isfinite(v);
}

bool parse_int(std::string_view f, int& v) {
  if (f.empty()) return false;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && ptr == f.data() + f.size();
}

bool parse_points(std::string_view& line, HandPoints& pts) {
  for (Point3& p : pts) {
    if (!parse_float(next_field(line), p.x) || !parse_float(next_field(line), p.y) ||
        !parse_float(next_field(line), p.z)) {
      return false;
    }
  }
  return true;
}

}  // namespace

Status parse_reference_landmarks(std::string_view text, std::vector<ReferenceFrame>& out) {
  out.clear();
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const std::string where = "reference landmarks line " + std::to_string(line_no) + ": ";
    ReferenceFrame f;
    int hand = 0;
    if (!parse_int(next_field(line), f.frame) || f.frame != static_cast<int>(out.size())) {
      return Status::error(where + "expected frame number " + std::to_string(out.size()));
    }
    if (!parse_int(next_field(line), hand) || (hand != 0 && hand != 1)) {
      return Status::error(where + "the hand flag must be 0 or 1");
    }
    f.hand = hand == 1;
    if (f.hand) {
      const std::string_view label = next_field(line);
      if (label == "Left") {
        f.label = HandLabel::kLeft;
      } else if (label == "Right") {
        f.label = HandLabel::kRight;
      } else {
        return Status::error(where + "the label must be Left or Right");
      }
      if (!parse_float(next_field(line), f.label_score) || !parse_points(line, f.image) ||
          !parse_points(line, f.world)) {
        return Status::error(where + "expected a score and 2 x 63 finite numbers");
      }
    }
    if (!line.empty()) return Status::error(where + "unexpected extra fields");
    out.push_back(f);
  }
  return Status::ok();
}

Status load_reference_landmarks(const std::string& path, std::vector<ReferenceFrame>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::error("cannot open " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(parse_reference_landmarks(text.str(), out)).context(path);
}

}  // namespace ace::hand
